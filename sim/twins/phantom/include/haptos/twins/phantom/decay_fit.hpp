// Natural frequency and damping ratio of a sampled free decay x(t) about 0 — the measurement that
// checks a dynamic object (seed 001 eq. 10-12: m φ̈ + b φ̇ + k φ = 0 after a press and release)
// against its parameters, in the double twin's tests and the sim board's HIL checks alike.
#pragma once

#include <vector>

namespace haptos::twins::phantom {

struct DecayFit {
  double omega_n_rad_per_s = 0.0;  // undamped natural frequency
  double zeta = 0.0;               // damping ratio
  int half_cycles = 0;             // half periods between the first and last zero crossing
};

// The damped period from the zero crossings (linear interpolation between samples), ζ from the
// mean logarithmic decrement of successive half-cycle extrema (per half cycle δ = π ζ / √(1 − ζ²)),
// ω_n = ω_d / √(1 − ζ²). All zero (half_cycles 0) with fewer than three crossings: no oscillation
// to fit. t and x have the same length.
[[nodiscard]] DecayFit fit_decay(const std::vector<double>& t_s, const std::vector<double>& x);

}  // namespace haptos::twins::phantom
