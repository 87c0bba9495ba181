// The Lamé curve of the shift pattern's walls (seed 000 §4.3, eq. 4.23-4.29), fixed point.
//
//   L(a, b):  |X/a|^n + |Y/b|^n = 1,   X = x - x0, Y = y - y0,   n even, 2 <= n <= 40   (4.23)
//
// n = 12 is the thesis's choice ("to allow stable operation", §4.3); larger n is a sharper corner.
// Everything here goes through the curve's gauge
//
//   ρ(P) = (|X/a|^n + |Y/b|^n)^(1/n)        (homogeneous of degree 1 in (X, Y))
//
// so that ρ < 1 is the penetration test of eq. 4.24 (the point is inside L) and ρ = 1 is the curve.
// The level sets of ρ are the curve scaled about its origin: the level curve through P has at P the
// slope m = dy/dx = -(b/a)^n (X/Y)^(n-1) (eq. 4.26), which depends on X/Y only, so the point of L
// with the same slope has the same ratio X/Y (eq. 4.27-4.28): it is P's radial image on L,
//
//   P_d = (x0, y0) + (X, Y) / ρ(P)                                                        (4.29)
//
// which is continuous everywhere except at the origin, across the straight parts and the rounded
// corners alike: one constraint, nothing switches at the corners A, B, C, D of Fig. 4.4. The
// common normal of L at P_d and of the level curve at P is the gradient direction
//   n ∝ (sgn X b (|X|/(aM))^(n-1), sgn Y a (|Y|/(bM))^(n-1)),   M = max(|X|/a, |Y|/b)
// (∇ρ^n scaled by a b / (n M^(n-1)), so one component is a or b and nothing overflows), and the
// signed depth along it is s = (P_d - P)·n: s > 0 inside L, s < 0 outside, s = 0 on it.
//
// Formats: coordinates Q28 m (±8 m, 3.7e-9 m); the gauge Q20 (±2048, 9.5e-7): coordinates are
// clamped to ±kCoordLimit_m around the origin and a, b are at least kHalfSizeMin_m, so
// |X|/a <= 1000 and ρ <= 1000·2^(1/2) < 2048. The ratios (|X|/a) / M, (|Y|/b) / M come from the
// exact products |X| b, |Y| a (30 bits however near the origin P is), Q30 like the unit vectors.
// The root w^(1/n), w in [1, 2], is five Newton steps from above in Q28 (quadratic convergence from
// 1 + (w - 1)/n, which Bernoulli's inequality puts above the root).
#pragma once

#include <cstdint>

#include "haptos/fx/q.hpp"
#include "haptos/fx/vec.hpp"

namespace haptos::tools::shift {

// Pattern coordinates on the torus surface, m: ±8 m, 3.7e-9 m.
using QLen = fx::Q<28>;
// Normalised coordinates |X|/a and the gauge ρ: ±2048, 9.5e-7.
using QGauge = fx::Q<20>;
// Ratios in [0, 1] and unit-vector components.
using QUnit = fx::Q<30>;

inline constexpr std::int32_t kLameExponentMin = 2;
inline constexpr std::int32_t kLameExponentMax = 40;
inline constexpr std::int32_t kLameExponentDefault = 12;  // seed 000 §4.3
inline constexpr double kCoordLimit_m = 1.0;    // relative coordinates are clamped to this
inline constexpr double kHalfSizeMin_m = 1e-3;  // smallest half size a, b
inline constexpr double kHalfSizeMax_m = 1.0;

struct LameCurve {
  QLen x0_m{};
  QLen y0_m{};
  QLen a_m{};
  QLen b_m{};
  std::int32_t n = kLameExponentDefault;
};

// n even and in [kLameExponentMin, kLameExponentMax], a and b in [kHalfSizeMin_m, kHalfSizeMax_m],
// |x0|, |y0| <= kCoordLimit_m.
[[nodiscard]] bool lame_valid(const LameCurve& c) noexcept;

struct LameProjection {
  QGauge rho{};          // the gauge ρ(P): < 1 inside L (eq. 4.24)
  fx::Vec<2, QLen> p_d_m{};  // the push-back point of equal slope, on L (eq. 4.29)
  fx::Vec<2, QUnit> n{};     // unit normal of L at P_d (outward, away from the origin)
  QLen depth_m{};        // s = (P_d - P)·n: > 0 inside L, < 0 outside
  bool valid = false;    // false at the origin, where no direction exists (P_d = P, n = 0)
};

// The penetration test and push-back of P = (x, y) against L (a valid curve).
[[nodiscard]] LameProjection lame_project(const LameCurve& c, QLen x_m, QLen y_m) noexcept;

// x^k for x in [0, 1] (Q30) or [1, 2.9] (Q28), 0 <= k <= 63, by binary exponentiation (six
// squarings at most); exposed for the tests.
[[nodiscard]] QUnit pow_unit(QUnit x, std::int32_t k) noexcept;
[[nodiscard]] QLen pow_q28(QLen x, std::int32_t k) noexcept;

// w^(1/n) for w in [1, 2] and a valid n, Q28.
[[nodiscard]] QLen root_n(QLen w, std::int32_t n) noexcept;

}  // namespace haptos::tools::shift
