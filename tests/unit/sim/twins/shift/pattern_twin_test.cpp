// The fixed-point shift pattern (firmware/tools/shift) against its double twin (sim/twins/shift),
// and the twin's own geometry: the push-back point lies on the curve with the same slope, and the
// normal depth agrees with the Euclidean distance for shallow penetrations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "haptos/tools/shift/feel.hpp"
#include "haptos/tools/shift/lame.hpp"
#include "haptos/tools/shift/pattern.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"

namespace fw = haptos::tools::shift;
namespace tw = haptos::twins::shift;
namespace fx = haptos::fx;

namespace {

constexpr int kSamples = 100000;
constexpr unsigned kSeed = 20261213U;
// The pattern's neighbourhood the random points cover: every wall and 20 mm beyond.
constexpr double kSpanX_m = 0.09;
constexpr double kSpanY_m = 0.09;

fw::Vec2Len to_fx(const tw::Vec2& p) {
  return fw::Vec2Len{{fw::QLen::from_double(p.x()), fw::QLen::from_double(p.y())}};
}
fw::Vec2Vel vel_to_fx(const tw::Vec2& v) {
  return fw::Vec2Vel{{fw::QVel::from_double(v.x()), fw::QVel::from_double(v.y())}};
}
tw::Vec2 to_d(const fw::Vec2Force& f) { return tw::Vec2(f.e[0].to_double(), f.e[1].to_double()); }

// The double value of a coordinate as the firmware receives it (Q28): both sides see one input.
double q28(double v) { return fw::QLen::from_double(v).to_double(); }
tw::Vec2 q28(const tw::Vec2& p) { return tw::Vec2(q28(p.x()), q28(p.y())); }

fw::LameCurve curve_fx(const tw::LameCurve& c) {
  return fw::LameCurve{fw::QLen::from_double(c.x0_m), fw::QLen::from_double(c.y0_m),
                       fw::QLen::from_double(c.a_m), fw::QLen::from_double(c.b_m), c.n};
}

}  // namespace

// Push-back (eq. 4.29): ρ(P_d) = 1 and the curve's slope at P_d equals the level curve's at P
// (eq. 4.26-4.28), for every even n and points inside and outside. Tolerances: double rounding
// through pow(·, n) of arguments near 1: 1e-12 on ρ, 1e-9 relative on the slope.
TEST(ShiftTwin, PushBackPointIsOnTheCurveWithTheSameSlope) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> coord(-0.08, 0.08);
  for (int n = fw::kLameExponentMin; n <= fw::kLameExponentMax; n += 2) {
    const tw::LameCurve c{0.004, -0.01, 0.03, 0.05, n};
    for (int k = 0; k < 1000; ++k) {
      const tw::Vec2 p(coord(rng), coord(rng));
      const tw::LameProjection pr = tw::lame_project(c, p);
      ASSERT_TRUE(pr.valid);
      EXPECT_NEAR(tw::lame_project(c, pr.p_d_m).rho, 1.0, 1e-12) << "n " << n;
      const double m_p = tw::lame_slope(c, p);
      const double m_d = tw::lame_slope(c, pr.p_d_m);
      if (std::isfinite(m_p) && std::fabs(m_p) < 1e6) {
        EXPECT_NEAR(m_d, m_p, 1e-9 * (1.0 + std::fabs(m_p))) << "n " << n;
      }
      // The normal is perpendicular to the slope's tangent (1, m).
      if (std::isfinite(m_d)) {
        EXPECT_NEAR(pr.n.dot(tw::Vec2(1.0, m_d).normalized()), 0.0, 1e-9);
      }
    }
  }
}

// For a shallow penetration the depth along the common normal is the distance to the curve to
// second order: |s - dist| <= κ s² with the corner's curvature; bounded here by 5 % of s for
// s <= 1 mm at the default n = 12 (curvature radius >= 2.6 mm at the corners of a 30 x 50 mm curve).
TEST(ShiftTwin, NormalDepthMatchesDistanceForShallowPenetration) {
  std::mt19937 rng(kSeed + 1U);
  std::uniform_real_distribution<double> t(0.0, 6.283185307179586);
  std::uniform_real_distribution<double> depth(1e-5, 1e-3);
  const tw::LameCurve c{0.0, 0.0, 0.03, 0.05, 12};
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const tw::Vec2 on = tw::lame_point(c, t(rng));
    const tw::LameProjection at = tw::lame_project(c, on);
    const double s = depth(rng);
    const tw::Vec2 p = on - s * at.n;  // inside by s along the normal
    const tw::LameProjection pr = tw::lame_project(c, p);
    const double dist = tw::lame_distance(c, p);
    worst = std::max(worst, std::fabs(pr.depth_m - dist) / s);
    EXPECT_NEAR(pr.depth_m, dist, 0.05 * s);
  }
  std::printf("normal depth vs distance: worst relative difference %.3g\n", worst);
}

// The fixed-point Lamé projection against the twin over 1e5 random points (both on the same Q28
// inputs), every even n. Bounds from the formats: ρ is M in Q20 times the root: 2 LSB of Q20
// relative, 2e-6; P_d through Q30 ratios (30 bits) and the Q28 root times a, b <= 0.1 m, a few
// Q28 LSB: 2e-8 m, the depth as much again plus the normal's error times |P_d - P| <= 0.1 m:
// 5e-8 m; the normal, Q30 ratios raised to n - 1 <= 39 (a relative error of 39 LSB) and
// normalised: 5e-7. Measured (printed): 9.5e-7, 4.1e-9 m, 8.8e-8, 1.0e-8 m.
TEST(ShiftTwin, FixedPointLameMatchesTwin) {
  std::mt19937 rng(kSeed + 2U);
  std::uniform_real_distribution<double> coord(-0.09, 0.09);
  double worst_rho = 0.0;
  double worst_pd = 0.0;
  double worst_n = 0.0;
  double worst_depth = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const int n = 2 * (1 + k % 20);
    const tw::LameCurve c{0.0, q28(0.075), q28(0.03), q28(0.06), n};
    const tw::Vec2 p = q28(tw::Vec2(coord(rng), coord(rng)));
    const tw::LameProjection d = tw::lame_project(c, p);
    const fw::LameProjection f = fw::lame_project(curve_fx(c), fw::QLen::from_double(p.x()),
                                                  fw::QLen::from_double(p.y()));
    ASSERT_EQ(f.valid, d.valid);
    worst_rho = std::max(worst_rho, std::fabs(f.rho.to_double() - d.rho) / std::max(1.0, d.rho));
    worst_pd = std::max(worst_pd, (tw::Vec2(f.p_d_m.e[0].to_double(), f.p_d_m.e[1].to_double()) -
                                   d.p_d_m).norm());
    worst_n = std::max(worst_n,
                       (tw::Vec2(f.n.e[0].to_double(), f.n.e[1].to_double()) - d.n).norm());
    worst_depth = std::max(worst_depth, std::fabs(f.depth_m.to_double() - d.depth_m));
  }
  std::printf("lame fixed vs twin: rho %.3g (rel), P_d %.3g m, n %.3g, depth %.3g m\n", worst_rho,
              worst_pd, worst_n, worst_depth);
  EXPECT_LE(worst_rho, 2e-6);
  EXPECT_LE(worst_pd, 2e-8);
  EXPECT_LE(worst_n, 5e-7);
  EXPECT_LE(worst_depth, 5e-8);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

// The walls, gear, detent and assist of both presets, fixed point against twin, 1e5 points and
// velocities. Forces: the wall force's spring K = 5000 N/m times the depth bound 5e-8 m, plus
// D = 20 N·s/m times |v| <= 0.5 m/s times the normal's 5e-7, times the force's direction error
// (normal 5e-7 times up to 200 N) and the Q19 roundings: 2e-3 N (measured 3.7e-4 N); the detent's
// F_d = 4 N times the phase's Q24 ratio (6e-8 · π) and sin's Q30, and the weight's Q30: 2e-5 N
// (measured 8.3e-6 N); the assist, Q30 direction times <= 2 N plus Q19 roundings: 2e-5 N.
TEST(ShiftTwin, FixedPointPatternMatchesTwin) {
  std::mt19937 rng(kSeed + 3U);
  std::uniform_real_distribution<double> x(-kSpanX_m, kSpanX_m);
  std::uniform_real_distribution<double> y(-kSpanY_m, kSpanY_m);
  std::uniform_real_distribution<double> vel(-0.35, 0.35);
  std::uniform_real_distribution<double> force(-15.0, 15.0);
  const tw::WallParams wall_d{5000.0, 20.0, 200.0};
  const fw::WallParams wall_f{fw::QGain::from_double(5000.0), fw::QGain::from_double(20.0),
                              fw::QForce::from_double(200.0)};
  const tw::DetentParams det_d{0.008, 4.0};
  const fw::DetentParams det_f{fw::QLen::from_double(0.008), fw::QForce::from_double(4.0)};
  const tw::AssistParams as_d{0.1, 2.0, 1.0};
  const fw::AssistParams as_f{fw::QUnit::from_double(0.1), fw::QForce::from_double(2.0),
                              fw::QForce::from_double(1.0)};
  double worst_wall = 0.0;
  double worst_detent = 0.0;
  double worst_assist = 0.0;
  int gear_mismatch = 0;
  int inside_mismatch = 0;
  for (const auto preset : {tw::PatternPreset::kWide, tw::PatternPreset::kNarrow}) {
    const tw::PatternGeometry gd = tw::pattern_preset(preset);
    const fw::PatternGeometry gf = fw::pattern_preset(static_cast<fw::PatternPreset>(preset));
    fw::PatternCurves cf;
    ASSERT_TRUE(fw::pattern_curves(gf, cf));
    ASSERT_TRUE(fw::detent_valid(gf, det_f));
    const tw::PatternCurves cd = tw::pattern_curves(gd);
    for (int k = 0; k < kSamples / 2; ++k) {
      const tw::Vec2 p = q28(tw::Vec2(x(rng), y(rng)));
      const tw::Vec2 v(vel(rng), vel(rng));
      const tw::Vec2 hand(force(rng), force(rng));
      const tw::WallForces wd = tw::pattern_walls(cd, wall_d, p, v);
      const fw::WallForces wf = fw::pattern_walls(cf, wall_f, to_fx(p), vel_to_fx(v));
      worst_wall = std::max(worst_wall, (to_d(wf.force_N) - wd.force_N).norm());
      worst_detent = std::max(
          worst_detent, (to_d(fw::detent_force(gf, det_f, to_fx(p)).force_N) -
                         tw::detent_force(gd, det_d, p).force_N).norm());
      const fw::Vec2Force hf{{fw::QForce::from_double(hand.x()), fw::QForce::from_double(hand.y())}};
      worst_assist = std::max(worst_assist, (to_d(fw::assist_force(as_f, wf, hf)) -
                                             tw::assist_force(as_d, wd, hand)).norm());
      gear_mismatch += fw::pattern_gear(gf, det_f, to_fx(p)) != tw::pattern_gear(gd, det_d, p);
      inside_mismatch += fw::pattern_inside(cf, to_fx(p)) != tw::pattern_inside(cd, p);
    }
  }
  std::printf("pattern fixed vs twin: wall %.3g N, detent %.3g N, assist %.3g N, gear %d, "
              "inside %d mismatches\n", worst_wall, worst_detent, worst_assist, gear_mismatch,
              inside_mismatch);
  EXPECT_LE(worst_wall, 2e-3);
  EXPECT_LE(worst_detent, 2e-5);
  EXPECT_LE(worst_assist, 2e-5);
  // A point within a rounding (1e-7 m) of a curve or a gear threshold may fall either way.
  EXPECT_LE(gear_mismatch, 2);
  EXPECT_LE(inside_mismatch, 2);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

// The knob filter, fixed point against twin, on a 3 Hz shift-like velocity at 1 and 4 kHz:
// forces within 5e-5 N: the velocity's Q23 input rounding (1.2e-7 m/s) differenced and times the
// rate and m = 0.5 kg is 2.4e-4 N per sample at 4 kHz before the filter, whose gain ωT/(1 + ωT)
// (0.023 at 4 kHz) brings it to 6e-6 N, plus Q17's 7.6e-6 m/s² times m per step, accumulated over
// the filter's time constant (measured 8.4e-6 N at 1 kHz, 1.7e-5 N at 4 kHz).
TEST(ShiftTwin, FixedPointKnobMatchesTwin) {
  for (const double rate : {1000.0, 4000.0}) {
    const tw::KnobParams kd{0.5, 5.0};
    const fw::KnobParams kf{fw::QMassKg::from_double(0.5), fw::QForce::from_double(5.0)};
    tw::KnobState sd;
    fw::KnobState sf{};
    double worst = 0.0;
    for (int i = 0; i < static_cast<int>(rate); ++i) {
      const double t = i / rate;
      const tw::Vec2 v(0.2 * std::sin(2.0 * 3.14159265358979 * 3.0 * t), 0.1);
      const tw::Vec2 fd = tw::knob_force(kd, sd, v, rate);
      const fw::Vec2Force ff = fw::knob_force(kf, sf, vel_to_fx(v), static_cast<std::uint32_t>(rate));
      worst = std::max(worst, (to_d(ff) - fd).norm());
    }
    std::printf("knob fixed vs twin at %.0f Hz: %.3g N\n", rate, worst);
    EXPECT_LE(worst, 5e-5);
  }
}
