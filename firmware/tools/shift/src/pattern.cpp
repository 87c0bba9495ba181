// The H pattern's curves, walls and gears (pattern.hpp; seed 000 §4.3).
#include "haptos/tools/shift/pattern.hpp"

namespace haptos::tools::shift {

namespace {

// The smallest clearances of a valid H: the solid between the gates and the gate beyond the bar.
constexpr QLen kMinClearance = QLen::from_double(1e-3);
constexpr QLen kMinDetentDepth = QLen::from_double(1e-3);
// Caps that keep the wall law inside its formats far outside the region (the torus's and the wall
// tool's caps: 0.1 m, 8 m/s; the sum in Q16, ±32768 N, before the clamp to F_max).
using QForceWide = fx::Q<16>;
constexpr QLen kDepthMax = QLen::from_double(0.1);
constexpr QVel kDepthRateMax = QVel::from_double(8.0);

// The presets' sizes, converted at compile time (no floating point runs on the target).
constexpr PatternGeometry kWide{QLen::from_double(0.045), QLen::from_double(0.015),
                                QLen::from_double(0.060), QLen::from_double(0.015),
                                kLameExponentDefault};
constexpr PatternGeometry kNarrow{QLen::from_double(0.035), QLen::from_double(0.005),
                                  QLen::from_double(0.050), QLen::from_double(0.005),
                                  kLameExponentDefault};

[[nodiscard]] WallContact contact_of(const LameCurve& c, bool outer, const WallParams& wall,
                                     const Vec2Len& p_m, const Vec2Vel& v_m_per_s) noexcept {
  WallContact k;
  const LameProjection pr = lame_project(c, p_m.e[0], p_m.e[1]);
  if (!pr.valid) {
    return k;  // the origin of a block: unreachable through its walls, no defined push
  }
  const QLen delta = outer ? -pr.depth_m : pr.depth_m;
  if (delta.raw <= 0) {
    return k;
  }
  k.active = true;
  k.depth_m = delta;
  k.n_push = outer ? -pr.n : pr.n;
  const QVel into = fx::clamp(-fx::dot<QVel>(v_m_per_s, k.n_push), -kDepthRateMax, kDepthRateMax);
  const QForceWide spring = fx::mul<QForceWide>(wall.stiffness_N_per_m, fx::min(delta, kDepthMax));
  const QForceWide damper = fx::mul<QForceWide>(wall.damping_N_s_per_m, into);
  const QForceWide f = fx::clamp(spring + damper, QForceWide::zero(), fx::convert<QForceWide>(wall.force_max_N));
  k.force_N = fx::convert<QForce>(f);
  return k;
}

}  // namespace

PatternGeometry pattern_preset(PatternPreset preset, std::int32_t n) noexcept {
  PatternGeometry g = preset == PatternPreset::kNarrow ? kNarrow : kWide;
  g.n = n;
  return g;
}

bool pattern_curves(const PatternGeometry& g, PatternCurves& out) noexcept {
  if (g.gate_half_width_m.raw <= 0 || g.bar_half_width_m.raw <= 0 ||
      g.gate_x_m - g.gate_half_width_m < kMinClearance ||
      g.gate_length_m - g.bar_half_width_m < kMinClearance) {
    return false;
  }
  PatternCurves c;
  c.curve[kCurveOuter] = LameCurve{QLen::zero(), QLen::zero(), g.gate_x_m + g.gate_half_width_m,
                                   g.gate_length_m, g.n};
  const QLen block_y = g.bar_half_width_m + g.gate_length_m;
  const QLen block_a = g.gate_x_m - g.gate_half_width_m;
  c.curve[kCurveUpper] = LameCurve{QLen::zero(), block_y, block_a, g.gate_length_m, g.n};
  c.curve[kCurveLower] = LameCurve{QLen::zero(), -block_y, block_a, g.gate_length_m, g.n};
  for (const LameCurve& k : c.curve) {
    if (!lame_valid(k)) {
      return false;
    }
  }
  out = c;
  return true;
}

bool detent_valid(const PatternGeometry& g, const DetentParams& d) noexcept {
  if (d.depth_m < kMinDetentDepth || d.force_N.raw < 0) {
    return false;
  }
  // y_g - 2d = h - d/2 - 2d > w_b.
  const QLen far_side = g.gate_length_m - fx::ldexp(d.depth_m, -1) - fx::mul_int(d.depth_m, 2);
  return far_side > g.bar_half_width_m;
}

WallForces pattern_walls(const PatternCurves& curves, const WallParams& wall, const Vec2Len& p_m,
                         const Vec2Vel& v_m_per_s) noexcept {
  WallForces w;
  for (std::size_t i = 0; i < kPatternCurves; ++i) {
    const WallContact k = contact_of(curves.curve[i], i == kCurveOuter, wall, p_m, v_m_per_s);
    w.contact[i] = k;
    if (k.active) {
      w.force_N += fx::scale<QForce>(k.n_push, k.force_N);
      w.penetration_m = fx::max(w.penetration_m, k.depth_m);
    }
  }
  return w;
}

bool pattern_inside(const PatternCurves& curves, const Vec2Len& p_m) noexcept {
  for (std::size_t i = 0; i < kPatternCurves; ++i) {
    const LameProjection pr = lame_project(curves.curve[i], p_m.e[0], p_m.e[1]);
    const bool outer = i == kCurveOuter;
    if (!pr.valid) {
      if (!outer) {
        return false;  // a block's origin is inside the block
      }
      continue;
    }
    const QLen violation = outer ? -pr.depth_m : pr.depth_m;
    if (violation.raw > 0) {
      return false;
    }
  }
  return true;
}

std::int32_t pattern_gear(const PatternGeometry& g, const DetentParams& d,
                          const Vec2Len& p_m) noexcept {
  const QLen y_gear = g.gate_length_m - fx::ldexp(d.depth_m, -1);
  const QLen s = y_gear - fx::abs(p_m.e[1]);
  if (s >= d.depth_m) {
    return 0;
  }
  constexpr std::int32_t kLeftUp = 1;
  constexpr std::int32_t kLeftDown = 2;
  constexpr std::int32_t kRightUp = 3;
  constexpr std::int32_t kRightDown = 4;
  const bool up = p_m.e[1].raw > 0;
  if (p_m.e[0].raw < 0) {
    return up ? kLeftUp : kLeftDown;
  }
  return up ? kRightUp : kRightDown;
}

}  // namespace haptos::tools::shift
