// The H shift pattern in the torus's (θ1, θ2) (seed 000 §4.3, Fig. 4.4 and 4.6, §7.3), fixed point.
//
// Coordinates: the pattern lives on the torus surface in arc-length coordinates about its centre
// (θ1c, θ2c): x = ρ1 (θ1 - θ1c), y = L2 (θ2 - θ2c), m, with ρ1 = L1 + L2 cos θ2c (the tool maps them;
// pattern functions see only x, y). x runs across the gates along the neutral bar, y along a gate.
//
//            gear 1        gear 3            y
//          |  |    |    |  |  |               ^
//          |  |  A +----+ B|  |               |
//          |  +-------------  |  neutral bar  +--> x
//          |  +----------- -  |
//          |  |  D +----+ C|  |
//          |  |    |    |  |  |
//            gear 2        gear 4
//
// The allowed region (two gates of half width w at x = ±g, length h from the neutral line, joined by
// a neutral bar of half width w_b) is the inside of one Lamé curve and the outside of two:
//   outer  O: origin (0, 0),               a = g + w, b = h          (inside:  the gate ends, sides)
//   blocks U, D: origin (0, ±(w_b + h)),   a = g - w, b = h          (outside: the solid between the
//                                                                      gates, corners A, B / C, D)
// A block reaches past O's top (w_b + 2h > h), so its far corners lie outside the region and only
// the corners at the bar are felt. Each curve is one continuous constraint (lame.hpp); the wall
// force is the sum of the three, continuous too:
//   per curve  δ = max(±s, 0) (s the signed depth along the common normal, + for blocks,
//              - for O),  δ̇ = -v·n_push,  F = clamp(K δ + D δ̇, 0, F_max) n_push
// with n_push = n for a block and -n for O: the spring and damper act along the normal the
// equal-slope push-back point shares with the curve (eq. 4.26-4.29), never pulling. The tangential
// part of P_d - P is left out: it would push the knob along the wall toward or away from the
// corner, which no mechanical wall does.
//
// Gears: a gate's gear point sits at y_g = ±(h - d/2) (d the detent depth); the gear is engaged
// (1 = left up, 2 = left down, 3 = right up, 4 = right down; 0 neutral) once the knob is past the
// detent's crest, |y_g| - |y| < d, on that side of x = 0.
//
// Formats: lengths Q28 m (lame.hpp), velocities robot::QVel Q23 m/s (±256 m/s), forces
// robot::QForce Q19 N (±4096 N), gains Q16.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/fx/q.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/tools/shift/lame.hpp"

namespace haptos::tools::shift {

using robot::QForce;
using robot::QVel;
using QGain = fx::Q<12>;  // N/m, N·s/m: ±524288, 2.4e-4 (walls up to 100 kN/m for the sweep)
using Vec2Len = fx::Vec<2, QLen>;
using Vec2Vel = fx::Vec<2, QVel>;
using Vec2Force = fx::Vec<2, QForce>;
using Vec2Unit = fx::Vec<2, QUnit>;

struct PatternGeometry {
  QLen gate_x_m{};             // g: the gates' centre lines at x = ±g
  QLen gate_half_width_m{};    // w
  QLen gate_length_m{};        // h: neutral line to a gate end
  QLen bar_half_width_m{};     // w_b
  std::int32_t n = kLameExponentDefault;
};

enum class PatternPreset : std::int32_t { kWide = 0, kNarrow = 1 };

// The presets (seed 000 Fig. 7.26 wide, Fig. 7.28 narrow; the figures give no dimensions, so the
// sizes are ours: a knob throw like a car's, 2 x 60 mm, on the reachable torus patch).
//   wide:   g = 45 mm, w = 15 mm, h = 60 mm, w_b = 15 mm  (a 30 mm slot)
//   narrow: g = 35 mm, w =  5 mm, h = 50 mm, w_b =  5 mm  (a 10 mm slot)
[[nodiscard]] PatternGeometry pattern_preset(PatternPreset preset,
                                             std::int32_t n = kLameExponentDefault) noexcept;

struct WallParams {
  QGain stiffness_N_per_m{};
  QGain damping_N_s_per_m{};
  QForce force_max_N{};
};

struct DetentParams {
  QLen depth_m{};    // d: the well's width; the resisting bump is as wide again
  QForce force_N{};  // F_d: the peak force of the well and of the bump
};

inline constexpr std::size_t kPatternCurves = 3;  // O, U, D
inline constexpr std::size_t kCurveOuter = 0;
inline constexpr std::size_t kCurveUpper = 1;
inline constexpr std::size_t kCurveLower = 2;

struct PatternCurves {
  std::array<LameCurve, kPatternCurves> curve{};
};

// The three curves; false (curves unspecified) when the geometry is not a valid H:
// g > w + 1 mm, h > w_b + 1 mm, every half size in lame.hpp's range, n valid.
[[nodiscard]] bool pattern_curves(const PatternGeometry& g, PatternCurves& out) noexcept;

// The detent fits the gate: the bump's far side, |y_g| - 2d, stays beyond the bar, and d >= 1 mm.
[[nodiscard]] bool detent_valid(const PatternGeometry& g, const DetentParams& d) noexcept;

struct WallContact {
  QLen depth_m{};       // δ >= 0
  Vec2Unit n_push{};    // the direction the wall pushes (into the region)
  QForce force_N{};     // >= 0, along n_push
  bool active = false;  // δ > 0
};

struct WallForces {
  std::array<WallContact, kPatternCurves> contact{};
  Vec2Force force_N{};  // the sum
  QLen penetration_m{};  // the deepest δ
};

// The walls at P = (x, y) moving at v.
[[nodiscard]] WallForces pattern_walls(const PatternCurves& curves, const WallParams& wall,
                                       const Vec2Len& p_m, const Vec2Vel& v_m_per_s) noexcept;

// True inside the allowed region (inside O, outside U and D; on a curve counts as inside).
[[nodiscard]] bool pattern_inside(const PatternCurves& curves, const Vec2Len& p_m) noexcept;

// The gear at P (0 neutral, 1..4).
[[nodiscard]] std::int32_t pattern_gear(const PatternGeometry& g, const DetentParams& d,
                                        const Vec2Len& p_m) noexcept;

}  // namespace haptos::tools::shift
