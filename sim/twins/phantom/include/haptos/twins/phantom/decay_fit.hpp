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
  double coulomb_offset = 0.0;     // x_c: the constant friction's offset F_c / k, x's unit
};

// The damped period from the zero crossings (linear interpolation between samples); ζ and the
// friction offset from the successive half-cycle extrema A_n, over the leading half cycles whose
// extremum is at least kDecayFloor of the first one; ω_n = ω_d / √(1 − ζ²).
// The decay is m x'' + b x' + k x = 0 plus the friction the device's compensation leaves, a
// constant force F_c against the motion (Coulomb). Within one half cycle that force is constant,
// so x swings viscously about the offset x_c = F_c / k on the side it comes from, and the extrema
// obey A_{n+1} + x_c = r (A_n − x_c) exactly, r = exp(−π ζ / √(1 − ζ²)): a straight line
// A_{n+1} = r A_n − (1 + r) x_c, fitted by least squares over the pairs (A_n, A_{n+1}). Its slope
// is the object's viscous decay alone; a ratio of endpoints (session 5) read the constant
// decrement as damping where it is not small against A_n (ζ +20 % in decay_fit_test's case).
// The floor, a quarter of the first swing: in HIL the decay stays viscous (ratios 0.721–0.732
// against r = 0.729) down to a swing of about 1 mm; below it joint 3's speed at the zero crossing
// collapses (0.39 → 0.008 rad/s in one half cycle in phantom-dynamic-object-4khz-10mm, session 6)
// — the plant's stiction holds joint 3, whose torque on this plane is small, while joint 2 swings
// on — and single half cycles lose or gain energy (ratios 0.651, 0.823 at 4 kHz, 0.655 at 1 kHz),
// which is the device's friction, not the object. The scenarios' first swings are 3.7–6.8 mm,
// so a quarter stays above that millimetre; session 5's tenth reached 0.37 mm and read ζ +8.4 %.
// All zero (half_cycles 0) with fewer than three crossings, two usable half cycles or a slope
// r <= 0: no oscillation to fit. With exactly two half cycles r = A_1 / A_0 and x_c = 0. t and x
// have the same length.
inline constexpr double kDecayFloor = 0.25;
[[nodiscard]] DecayFit fit_decay(const std::vector<double>& t_s, const std::vector<double>& x);

}  // namespace haptos::twins::phantom
