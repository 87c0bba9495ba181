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
// ω_n = ω_d / √(1 − ζ²), over the leading half cycles whose extremum is at least kDecayFloor of
// the first one. Below that the friction the device's compensation leaves — a constant decrement
// per half cycle (Coulomb), not a constant ratio — is no longer small against the amplitude, and
// the swing stops within a half cycle or two: in phantom-dynamic-object (session 5) the last half
// cycles fell by 0.44 and 0.007 of their predecessors where the viscous decay gives 0.73, and
// with them in the mean, ζ read +98 % at 4 kHz. All zero (half_cycles 0) with fewer than three
// crossings or two usable half cycles: no oscillation to fit. t and x have the same length.
inline constexpr double kDecayFloor = 0.1;
[[nodiscard]] DecayFit fit_decay(const std::vector<double>& t_s, const std::vector<double>& x);

}  // namespace haptos::twins::phantom
