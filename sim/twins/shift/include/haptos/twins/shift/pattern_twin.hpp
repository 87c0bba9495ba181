// The double-precision twin of the shift pattern (firmware/tools/shift: lame.hpp, pattern.hpp,
// feel.hpp): the same formulas in double, and what the firmware does not need but the tests and
// the sim board's checks do: the Euclidean distance of a point to a Lamé curve and to the allowed
// region. Every formula and its source is documented next to the fixed-point original.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

namespace haptos::twins::shift {

using Vec2 = Eigen::Vector2d;

struct LameCurve {
  double x0_m = 0.0;
  double y0_m = 0.0;
  double a_m = 0.0;
  double b_m = 0.0;
  int n = 12;
};

struct LameProjection {
  double rho = 0.0;     // gauge (|X/a|^n + |Y/b|^n)^(1/n): < 1 inside (eq. 4.24)
  Vec2 p_d_m = Vec2::Zero();  // equal-slope push-back point (eq. 4.29)
  Vec2 n = Vec2::Zero();      // unit normal there, outward
  double depth_m = 0.0;       // (P_d - P)·n: > 0 inside
  bool valid = false;
};

[[nodiscard]] LameProjection lame_project(const LameCurve& c, const Vec2& p_m);

// The curve's point at parameter t in [0, 2π): (x0 + a sgn(cos t)|cos t|^(2/n), y0 + b ...).
[[nodiscard]] Vec2 lame_point(const LameCurve& c, double t);
// The slope dy/dx of the level curve through P (eq. 4.26); ±inf where it is vertical.
[[nodiscard]] double lame_slope(const LameCurve& c, const Vec2& p_m);
// The Euclidean distance from P to the curve (dense sampling of the parameter refined by golden
// section around the best sample: below 1e-9 m for the pattern's sizes).
[[nodiscard]] double lame_distance(const LameCurve& c, const Vec2& p_m);

struct PatternGeometry {
  double gate_x_m = 0.0;
  double gate_half_width_m = 0.0;
  double gate_length_m = 0.0;
  double bar_half_width_m = 0.0;
  int n = 12;
};
enum class PatternPreset : int { kWide = 0, kNarrow = 1 };
[[nodiscard]] PatternGeometry pattern_preset(PatternPreset preset, int n = 12);

inline constexpr std::size_t kPatternCurves = 3;
inline constexpr std::size_t kCurveOuter = 0;
using PatternCurves = std::array<LameCurve, kPatternCurves>;
[[nodiscard]] PatternCurves pattern_curves(const PatternGeometry& g);

struct WallParams {
  double stiffness_N_per_m = 0.0;
  double damping_N_s_per_m = 0.0;
  double force_max_N = 0.0;
};
struct DetentParams {
  double depth_m = 0.0;
  double force_N = 0.0;
};
struct WallContact {
  double depth_m = 0.0;
  Vec2 n_push = Vec2::Zero();
  double force_N = 0.0;
  bool active = false;
};
struct WallForces {
  std::array<WallContact, kPatternCurves> contact{};
  Vec2 force_N = Vec2::Zero();
  double penetration_m = 0.0;
};

[[nodiscard]] WallForces pattern_walls(const PatternCurves& curves, const WallParams& wall,
                                       const Vec2& p_m, const Vec2& v_m_per_s);
[[nodiscard]] bool pattern_inside(const PatternCurves& curves, const Vec2& p_m);
// 0 inside the region, else the largest Euclidean distance to a curve whose side P violates
// (the distance to the region itself where one wall is violated; an upper bound on it near the
// corners where two are, which is the conservative side for a "never more than 2 mm out" check).
[[nodiscard]] double distance_outside(const PatternCurves& curves, const Vec2& p_m);
[[nodiscard]] int pattern_gear(const PatternGeometry& g, const DetentParams& d, const Vec2& p_m);
// The gear point of gear 1..4 (centre of the gate, y = ±(h - d/2)).
[[nodiscard]] Vec2 gear_point(const PatternGeometry& g, const DetentParams& d, int gear);

struct DetentForce {
  Vec2 force_N = Vec2::Zero();
  double toward_neutral_N = 0.0;
};
[[nodiscard]] DetentForce detent_force(const PatternGeometry& g, const DetentParams& d,
                                       const Vec2& p_m);

struct AssistParams {
  double gain = 0.0;
  double force_max_N = 0.0;
  double force_on_N = 0.0;
};
[[nodiscard]] Vec2 assist_force(const AssistParams& a, const WallForces& walls, const Vec2& hand_N);

inline constexpr double kKnobFilter_Hz = 15.0;
inline constexpr double kMaxKnobAccel_m_per_s2 = 200.0;
struct KnobParams {
  double mass_kg = 0.0;
  double force_max_N = 0.0;
};
struct KnobState {
  bool initialized = false;
  Vec2 v_prev_m_per_s = Vec2::Zero();
  Vec2 a_filt_m_per_s2 = Vec2::Zero();
};
[[nodiscard]] Vec2 knob_force(const KnobParams& k, KnobState& state, const Vec2& v_m_per_s,
                              double rate_Hz);

}  // namespace haptos::twins::shift
