// The shift pattern in double precision (pattern_twin.hpp): the firmware's formulas without the
// fixed-point formats, plus exact distances for the tests and checks.
#include "haptos/twins/shift/pattern_twin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace haptos::twins::shift {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Samples per branch of a quadrant for lame_distance, and golden-section steps after them.
constexpr int kDistanceSamples = 2048;
constexpr int kGoldenSteps = 60;
constexpr double kGoldenRatio = 0.6180339887498949;
// The firmware's caps of the wall law (pattern.cpp).
constexpr double kDepthMax_m = 0.1;
constexpr double kDepthRateMax_m_per_s = 8.0;

// The quadrant branch through parameter s in [0, 1]: along x (y as a function of x) or along y.
Vec2 branch_point(const LameCurve& c, bool along_x, double s) {
  const double f = std::pow(std::max(0.0, 1.0 - std::pow(s, c.n)), 1.0 / c.n);
  return along_x ? Vec2(c.a_m * s, c.b_m * f) : Vec2(c.a_m * f, c.b_m * s);
}

WallContact contact_of(const LameCurve& c, bool outer, const WallParams& wall, const Vec2& p,
                       const Vec2& v) {
  WallContact k;
  const LameProjection pr = lame_project(c, p);
  if (!pr.valid) {
    return k;
  }
  const double delta = outer ? -pr.depth_m : pr.depth_m;
  if (delta <= 0.0) {
    return k;
  }
  k.active = true;
  k.depth_m = delta;
  k.n_push = outer ? Vec2(-pr.n) : pr.n;
  const double into = std::clamp(-v.dot(k.n_push), -kDepthRateMax_m_per_s, kDepthRateMax_m_per_s);
  k.force_N = std::clamp(wall.stiffness_N_per_m * std::min(delta, kDepthMax_m) +
                             wall.damping_N_s_per_m * into,
                         0.0, wall.force_max_N);
  return k;
}

}  // namespace

LameProjection lame_project(const LameCurve& c, const Vec2& p_m) {
  LameProjection out;
  const double X = p_m.x() - c.x0_m;
  const double Y = p_m.y() - c.y0_m;
  const double u = std::fabs(X) / c.a_m;
  const double v = std::fabs(Y) / c.b_m;
  const double m = std::max(u, v);
  if (m == 0.0) {
    out.p_d_m = Vec2(c.x0_m, c.y0_m);
    return out;
  }
  const double ru = u / m;
  const double rv = v / m;
  out.rho = m * std::pow(std::pow(ru, c.n) + std::pow(rv, c.n), 1.0 / c.n);
  out.p_d_m = Vec2(c.x0_m + X / out.rho, c.y0_m + Y / out.rho);
  const Vec2 g(std::copysign(c.b_m * std::pow(ru, c.n - 1), X),
               std::copysign(c.a_m * std::pow(rv, c.n - 1), Y));
  out.n = g.normalized();
  out.depth_m = (out.p_d_m - p_m).dot(out.n);
  out.valid = true;
  return out;
}

Vec2 lame_point(const LameCurve& c, double t) {
  const double ct = std::cos(t);
  const double st = std::sin(t);
  const double e = 2.0 / c.n;
  return Vec2(c.x0_m + c.a_m * std::copysign(std::pow(std::fabs(ct), e), ct),
              c.y0_m + c.b_m * std::copysign(std::pow(std::fabs(st), e), st));
}

double lame_slope(const LameCurve& c, const Vec2& p_m) {
  const double X = p_m.x() - c.x0_m;
  const double Y = p_m.y() - c.y0_m;
  if (Y == 0.0) {
    return std::copysign(std::numeric_limits<double>::infinity(), -X);
  }
  const double ratio = (X / c.a_m) / (Y / c.b_m);
  return -(c.b_m / c.a_m) * std::pow(ratio, c.n - 1);  // n - 1 odd: the sign of X Y survives
}

double lame_distance(const LameCurve& c, const Vec2& p_m) {
  // By the curve's symmetry the nearest point lies in P's quadrant: work with |X|, |Y|.
  const Vec2 q(std::fabs(p_m.x() - c.x0_m), std::fabs(p_m.y() - c.y0_m));
  double best = std::numeric_limits<double>::infinity();
  bool best_along_x = true;
  double best_s = 0.0;
  for (const bool along_x : {true, false}) {
    for (int i = 0; i <= kDistanceSamples; ++i) {
      const double s = static_cast<double>(i) / kDistanceSamples;
      const double d = (branch_point(c, along_x, s) - q).norm();
      if (d < best) {
        best = d;
        best_along_x = along_x;
        best_s = s;
      }
    }
  }
  const double step = 1.0 / kDistanceSamples;
  double lo = std::max(0.0, best_s - step);
  double hi = std::min(1.0, best_s + step);
  for (int k = 0; k < kGoldenSteps; ++k) {
    const double m1 = hi - kGoldenRatio * (hi - lo);
    const double m2 = lo + kGoldenRatio * (hi - lo);
    if ((branch_point(c, best_along_x, m1) - q).norm() <
        (branch_point(c, best_along_x, m2) - q).norm()) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min(best, (branch_point(c, best_along_x, 0.5 * (lo + hi)) - q).norm());
}

PatternGeometry pattern_preset(PatternPreset preset, int n) {
  if (preset == PatternPreset::kNarrow) {
    return PatternGeometry{0.035, 0.005, 0.050, 0.005, n};
  }
  return PatternGeometry{0.045, 0.015, 0.060, 0.015, n};
}

PatternCurves pattern_curves(const PatternGeometry& g) {
  const double block_y = g.bar_half_width_m + g.gate_length_m;
  const double block_a = g.gate_x_m - g.gate_half_width_m;
  return PatternCurves{LameCurve{0.0, 0.0, g.gate_x_m + g.gate_half_width_m, g.gate_length_m, g.n},
                       LameCurve{0.0, block_y, block_a, g.gate_length_m, g.n},
                       LameCurve{0.0, -block_y, block_a, g.gate_length_m, g.n}};
}

WallForces pattern_walls(const PatternCurves& curves, const WallParams& wall, const Vec2& p_m,
                         const Vec2& v_m_per_s) {
  WallForces w;
  for (std::size_t i = 0; i < kPatternCurves; ++i) {
    w.contact[i] = contact_of(curves[i], i == kCurveOuter, wall, p_m, v_m_per_s);
    if (w.contact[i].active) {
      w.force_N += w.contact[i].force_N * w.contact[i].n_push;
      w.penetration_m = std::max(w.penetration_m, w.contact[i].depth_m);
    }
  }
  return w;
}

bool pattern_inside(const PatternCurves& curves, const Vec2& p_m) {
  for (std::size_t i = 0; i < kPatternCurves; ++i) {
    const LameProjection pr = lame_project(curves[i], p_m);
    const bool outer = i == kCurveOuter;
    if (!pr.valid) {
      if (!outer) {
        return false;
      }
      continue;
    }
    if ((outer ? pr.rho > 1.0 : pr.rho < 1.0)) {
      return false;
    }
  }
  return true;
}

double distance_outside(const PatternCurves& curves, const Vec2& p_m) {
  double d = 0.0;
  for (std::size_t i = 0; i < kPatternCurves; ++i) {
    const LameProjection pr = lame_project(curves[i], p_m);
    const bool outer = i == kCurveOuter;
    const bool violated = pr.valid ? (outer ? pr.rho > 1.0 : pr.rho < 1.0) : !outer;
    if (violated) {
      d = std::max(d, lame_distance(curves[i], p_m));
    }
  }
  return d;
}

int pattern_gear(const PatternGeometry& g, const DetentParams& d, const Vec2& p_m) {
  const double s = (g.gate_length_m - 0.5 * d.depth_m) - std::fabs(p_m.y());
  if (s >= d.depth_m) {
    return 0;
  }
  const bool up = p_m.y() > 0.0;
  if (p_m.x() < 0.0) {
    return up ? 1 : 2;
  }
  return up ? 3 : 4;
}

Vec2 gear_point(const PatternGeometry& g, const DetentParams& d, int gear) {
  const double y = g.gate_length_m - 0.5 * d.depth_m;
  const double x = gear <= 2 ? -g.gate_x_m : g.gate_x_m;
  return Vec2(x, (gear % 2) == 1 ? y : -y);
}

DetentForce detent_force(const PatternGeometry& g, const DetentParams& d, const Vec2& p_m) {
  DetentForce out;
  const double s = (g.gate_length_m - 0.5 * d.depth_m) - std::fabs(p_m.y());
  if (s < -d.depth_m || s > 2.0 * d.depth_m) {
    return out;
  }
  const double f = -d.force_N * std::sin(kPi * s / d.depth_m);
  const double weight = std::min(1.0, std::fabs(p_m.x()) / (g.gate_x_m - g.gate_half_width_m));
  out.toward_neutral_N = f * weight;
  out.force_N = Vec2(0.0, p_m.y() > 0.0 ? -out.toward_neutral_N : out.toward_neutral_N);
  return out;
}

Vec2 assist_force(const AssistParams& a, const WallForces& walls, const Vec2& hand_N) {
  Vec2 f = hand_N;
  for (const WallContact& k : walls.contact) {
    if (k.active) {
      const double along = f.dot(k.n_push);
      if (along < 0.0) {
        f -= along * k.n_push;
      }
    }
  }
  const double hand = hand_N.norm();
  const double allowed = f.norm();
  if (hand <= a.force_on_N || allowed == 0.0 || a.force_on_N <= 0.0) {
    return Vec2::Zero();
  }
  const double ramp = std::min(1.0, (hand - a.force_on_N) / a.force_on_N);
  const double magnitude = std::min(a.gain * allowed, a.force_max_N) * ramp;
  return magnitude * f / allowed;
}

Vec2 knob_force(const KnobParams& k, KnobState& state, const Vec2& v_m_per_s, double rate_Hz) {
  if (!state.initialized || rate_Hz <= 0.0) {
    state.initialized = true;
    state.v_prev_m_per_s = v_m_per_s;
    state.a_filt_m_per_s2 = Vec2::Zero();
    return Vec2::Zero();
  }
  const double wT = 2.0 * kPi * kKnobFilter_Hz / rate_Hz;
  const double alpha = wT / (1.0 + wT);
  const double dv_max = kMaxKnobAccel_m_per_s2 / rate_Hz;
  Vec2 out;
  for (int i = 0; i < 2; ++i) {
    const double dv = std::clamp(v_m_per_s[i] - state.v_prev_m_per_s[i], -dv_max, dv_max);
    state.a_filt_m_per_s2[i] += alpha * (dv * rate_Hz - state.a_filt_m_per_s2[i]);
    out[i] = std::clamp(-k.mass_kg * state.a_filt_m_per_s2[i], -k.force_max_N, k.force_max_N);
  }
  state.v_prev_m_per_s = v_m_per_s;
  return out;
}

}  // namespace haptos::twins::shift
