// Properties of the shift pattern's fixed-point kernels (firmware/tools/shift): the Lamé
// arithmetic, the push-back point, one continuous constraint around the corners, the region and
// its gears, the detent's resist-then-pull-in profile, the assist's bounds and the knob.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "haptos/fx/status.hpp"
#include "haptos/tools/shift/feel.hpp"
#include "haptos/tools/shift/lame.hpp"
#include "haptos/tools/shift/pattern.hpp"

namespace haptos::tools::shift {
namespace {

Vec2Len P(double x, double y) {
  return Vec2Len{{QLen::from_double(x), QLen::from_double(y)}};
}
double fnorm(const Vec2Force& f) { return std::hypot(f.e[0].to_double(), f.e[1].to_double()); }

const WallParams kWall{QGain::from_double(5000.0), QGain::from_double(20.0),
                       QForce::from_double(200.0)};
const DetentParams kDetent{QLen::from_double(0.008), QForce::from_double(4.0)};

PatternCurves curves_of(PatternPreset preset, std::int32_t n = kLameExponentDefault) {
  PatternCurves c;
  EXPECT_TRUE(pattern_curves(pattern_preset(preset, n), c));
  return c;
}

// w^(1/n) by Newton in Q28 against std::pow over w in [1, 2] and every even n: within 4 LSB of
// Q28 (1.5e-8), the rounding of five steps of a contracting iteration.
TEST(ShiftLame, RootMatchesPow) {
  fx::clear_sticky();
  for (std::int32_t n = kLameExponentMin; n <= kLameExponentMax; n += 2) {
    for (int k = 0; k <= 100; ++k) {
      const double w = 1.0 + k / 100.0;
      const QLen r = root_n(QLen::from_double(w), n);
      EXPECT_NEAR(r.to_double(), std::pow(w, 1.0 / n), 1.5e-8) << "n " << n << " w " << w;
    }
  }
  EXPECT_NEAR(pow_unit(QUnit::from_double(0.9), 39).to_double(), std::pow(0.9, 39), 1e-8);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

// Eq. 4.29's point is on the curve: its gauge is 1 within 2 LSB of Q20 plus the Q28 rounding of
// P_d divided by the half size (3.7e-9 / 0.01): 3e-6.
TEST(ShiftLame, PushBackPointIsOnTheCurve) {
  fx::clear_sticky();
  const LameCurve c{QLen::from_double(0.01), QLen::from_double(-0.02), QLen::from_double(0.03),
                    QLen::from_double(0.05), kLameExponentDefault};
  ASSERT_TRUE(lame_valid(c));
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      const LameProjection pr = lame_project(c, QLen::from_double(0.004 * i), QLen::from_double(0.005 * j));
      if (!pr.valid) {
        continue;
      }
      const LameProjection on = lame_project(c, pr.p_d_m.e[0], pr.p_d_m.e[1]);
      EXPECT_NEAR(on.rho.to_double(), 1.0, 3e-6);
      EXPECT_NEAR(on.depth_m.to_double(), 0.0, 2e-8);
      // Same slope: the normal at P_d is the normal at P.
      EXPECT_NEAR(on.n.e[0].to_double(), pr.n.e[0].to_double(), 1e-6);
      EXPECT_NEAR(on.n.e[1].to_double(), pr.n.e[1].to_double(), 1e-6);
      // Inside (ρ < 1) exactly when the depth is positive.
      if (std::fabs(pr.rho.to_double() - 1.0) > 1e-5) {
        EXPECT_EQ(pr.rho.to_double() < 1.0, pr.depth_m.raw > 0);
      }
    }
  }
  EXPECT_FALSE(fx::any(fx::sticky()));
}

TEST(ShiftLame, RejectsOddOrOutOfRangeExponentAndSizes) {
  LameCurve c{QLen::zero(), QLen::zero(), QLen::from_double(0.03), QLen::from_double(0.05), 12};
  EXPECT_TRUE(lame_valid(c));
  c.n = 11;
  EXPECT_FALSE(lame_valid(c));
  c.n = 42;
  EXPECT_FALSE(lame_valid(c));
  c.n = 0;
  EXPECT_FALSE(lame_valid(c));
  c.n = 2;
  c.a_m = QLen::from_double(0.0005);
  EXPECT_FALSE(lame_valid(c));
  PatternGeometry g = pattern_preset(PatternPreset::kWide);
  g.gate_half_width_m = g.gate_x_m;  // the gates would touch: no solid between them
  PatternCurves out;
  EXPECT_FALSE(pattern_curves(g, out));
}

// One continuous constraint: walking 1 mm inside the upper block's boundary (along its level
// curve through points 1 mm above its bottom edge) from the middle of the neutral bar's upper wall
// around corner B and up the gate's side wall, the wall force never jumps. Steps are at most
// 25 µm long (checked); a switch between two walls at the corner would change the force by about
// K·δ = 5 N in one step, while a continuous field changes by its Lipschitz constant times the
// step: K (1 + δ / r) with the corner's smallest curvature radius r (0.5 mm at n = 40 on this
// 30 x 60 mm block) -> 5000 · 3 · 25e-6 = 0.4 N. Bound 0.5 N for every even n.
TEST(ShiftPattern, WallForceIsContinuousAroundTheCorners) {
  fx::clear_sticky();
  for (std::int32_t n = kLameExponentMin; n <= kLameExponentMax; n += 2) {
    const PatternCurves c = curves_of(PatternPreset::kWide, n);
    const LameCurve& u = c.curve[kCurveUpper];
    const double a = u.a_m.to_double();
    const double b = u.b_m.to_double();
    const double y0 = u.y0_m.to_double();
    const double scale = 1.0 - 0.001 / b;
    constexpr int kSteps = 8000;
    constexpr double kQuarter = 1.5707963267948966;
    double prev_x = 0.0;
    double prev_y = 0.0;
    double prev_fx = 0.0;
    double prev_fy = 0.0;
    double worst_force = 0.0;
    double worst_step = 0.0;
    for (int k = 0; k <= kSteps; ++k) {
      // The ray at polar angle φ from the block's origin, scaled onto the level curve ρ = scale.
      const double phi = -kQuarter + kQuarter * k / kSteps;
      const double cx = std::cos(phi);
      const double cy = std::sin(phi);
      const double rho = std::pow(std::pow(std::fabs(cx) / a, n) + std::pow(std::fabs(cy) / b, n), 1.0 / n);
      const double x = scale * cx / rho;
      const double y = y0 + scale * cy / rho;
      if (y > y0 - 0.5 * b) {
        break;  // half way up the gate: beyond, the block's side runs on past the gate's end
      }
      const WallForces w = pattern_walls(c, kWall, P(x, y), Vec2Vel{});
      const double fx_N = w.force_N.e[0].to_double();
      const double fy_N = w.force_N.e[1].to_double();
      if (k > 0) {
        worst_force = std::max(worst_force, std::hypot(fx_N - prev_fx, fy_N - prev_fy));
        worst_step = std::max(worst_step, std::hypot(x - prev_x, y - prev_y));
      }
      prev_x = x;
      prev_y = y;
      prev_fx = fx_N;
      prev_fy = fy_N;
    }
    EXPECT_LE(worst_step, 25e-6) << "n " << n;
    EXPECT_LT(worst_force, 0.5) << "n " << n;
  }
  EXPECT_FALSE(fx::any(fx::sticky()));
}

// Inside the region no wall pushes; outside, the walls push back toward it; the gears' points and
// the neutral bar are inside, the solid between the gates is not.
TEST(ShiftPattern, RegionAndWalls) {
  fx::clear_sticky();
  for (const auto preset : {PatternPreset::kWide, PatternPreset::kNarrow}) {
    const PatternGeometry g = pattern_preset(preset);
    const PatternCurves c = curves_of(preset);
    const double gx = g.gate_x_m.to_double();
    const double h = g.gate_length_m.to_double();
    const double wb = g.bar_half_width_m.to_double();
    for (const Vec2Len& in : {P(0, 0), P(-gx, 0.9 * h), P(gx, -0.9 * h), P(0.5 * gx, 0.5 * wb)}) {
      EXPECT_TRUE(pattern_inside(c, in));
      EXPECT_EQ(fnorm(pattern_walls(c, kWall, in, Vec2Vel{}).force_N), 0.0);
    }
    // 1 mm into each wall: the upper block from the bar, the gate's outer side, a gate's end.
    struct Probe {
      Vec2Len p;
      double dir_x, dir_y;  // the way back into the region
    };
    const double w = g.gate_half_width_m.to_double();
    for (const Probe& pr : {Probe{P(0, wb + 0.001), 0, -1}, Probe{P(-gx - w - 0.001, 0), 1, 0},
                            Probe{P(gx - w - 0.001, 0.5 * h), 1, 0}}) {
      EXPECT_FALSE(pattern_inside(c, pr.p));
      const WallForces wf = pattern_walls(c, kWall, pr.p, Vec2Vel{});
      const double along = wf.force_N.e[0].to_double() * pr.dir_x + wf.force_N.e[1].to_double() * pr.dir_y;
      // K · 1 mm = 5 N along the way back, within 10 % (the Lamé wall is not exactly straight
      // where it is probed: the normal tilts by the curve's (x/a)^(n-1)).
      EXPECT_NEAR(along, 5.0, 0.5);
      EXPECT_NEAR(wf.penetration_m.to_double(), 0.001, 1e-4);
    }
    // A gate's end, where the outer curve is already rounding (the gate's centre line lies at
    // g / (g + w) of its half width): pushed back down, with |F| = K δ.
    const WallForces end = pattern_walls(c, kWall, P(gx, h + 0.001), Vec2Vel{});
    EXPECT_FALSE(pattern_inside(c, P(gx, h + 0.001)));
    EXPECT_LT(end.force_N.e[1].to_double(), 0.0);
    EXPECT_NEAR(fnorm(end.force_N), 5000.0 * end.penetration_m.to_double(), 1e-3);
    EXPECT_GT(end.penetration_m.to_double(), 0.001);
  }
  EXPECT_FALSE(fx::any(fx::sticky()));
}

TEST(ShiftPattern, GearDetection) {
  const PatternGeometry g = pattern_preset(PatternPreset::kWide);
  const double gx = g.gate_x_m.to_double();
  const double yg = g.gate_length_m.to_double() - 0.004;  // h - d/2
  EXPECT_EQ(pattern_gear(g, kDetent, P(-gx, yg)), 1);
  EXPECT_EQ(pattern_gear(g, kDetent, P(-gx, -yg)), 2);
  EXPECT_EQ(pattern_gear(g, kDetent, P(gx, yg)), 3);
  EXPECT_EQ(pattern_gear(g, kDetent, P(gx, -yg)), 4);
  EXPECT_EQ(pattern_gear(g, kDetent, P(0, 0)), 0);
  EXPECT_EQ(pattern_gear(g, kDetent, P(-gx, 0)), 0);
  // Engaged past the crest (s < d = 8 mm), not before.
  EXPECT_EQ(pattern_gear(g, kDetent, P(gx, yg - 0.0079)), 3);
  EXPECT_EQ(pattern_gear(g, kDetent, P(gx, yg - 0.0081)), 0);
  EXPECT_TRUE(detent_valid(g, kDetent));
  EXPECT_FALSE(detent_valid(g, DetentParams{QLen::from_double(0.03), QForce::from_double(4.0)}));
}

// Pushing a knob from the bar into gear 3: first resisted (force toward neutral > 0), then pulled
// in (< 0), zero at the crest and at both ends of the field; peak F_d within Q19 + sin's rounding.
TEST(ShiftFeel, DetentResistsThenPullsIn) {
  fx::clear_sticky();
  const PatternGeometry g = pattern_preset(PatternPreset::kWide);
  const double gx = g.gate_x_m.to_double();
  const double yg = g.gate_length_m.to_double() - 0.004;
  const double d = 0.008;
  auto f_at = [&](double s) { return detent_force(g, kDetent, P(gx, yg - s)).toward_neutral_N.to_double(); };
  EXPECT_NEAR(f_at(1.5 * d), 4.0, 1e-5);   // the bump's top: full resistance
  EXPECT_NEAR(f_at(0.5 * d), -4.0, 1e-5);  // the well: full pull-in
  EXPECT_NEAR(f_at(-0.5 * d), 4.0, 1e-5);  // past the gear point: back toward it
  EXPECT_NEAR(f_at(d), 0.0, 1e-5);
  EXPECT_NEAR(f_at(2.0 * d), 0.0, 1e-5);
  EXPECT_EQ(f_at(2.0 * d + 0.001), 0.0);
  EXPECT_EQ(f_at(0.0), 0.0);
  // In the lower gates toward neutral is +y.
  EXPECT_GT(detent_force(g, kDetent, P(gx, -(yg - 1.5 * d))).force_N.e[1].to_double(), 3.9);
  // Weighted to zero at the centre line between the gates.
  EXPECT_EQ(detent_force(g, kDetent, P(0, yg - 1.5 * d)).toward_neutral_N.raw, 0);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

TEST(ShiftFeel, AssistIsBoundedOffWhenReleasedAndNeverIntoAWall) {
  fx::clear_sticky();
  const AssistParams a{QUnit::from_double(0.1), QForce::from_double(2.0), QForce::from_double(1.0)};
  const WallForces none{};
  const Vec2Force released{{QForce::from_double(0.6), QForce::from_double(-0.7)}};  // 0.92 N
  EXPECT_EQ(fnorm(assist_force(a, none, released)), 0.0);
  const Vec2Force push{{QForce::from_double(8.0), QForce::zero()}};
  EXPECT_NEAR(assist_force(a, none, push).e[0].to_double(), 0.8, 1e-5);
  const Vec2Force hard{{QForce::from_double(60.0), QForce::zero()}};
  EXPECT_NEAR(fnorm(assist_force(a, none, hard)), 2.0, 1e-5);
  // Ramp: 1.5 N is halfway between F_on and 2 F_on.
  const Vec2Force soft{{QForce::from_double(1.5), QForce::zero()}};
  EXPECT_NEAR(assist_force(a, none, soft).e[0].to_double(), 0.075, 1e-5);
  // In contact with the neutral bar's upper wall (pushing -y), a hand pushing up and sideways is
  // assisted sideways only.
  const PatternCurves c = curves_of(PatternPreset::kWide);
  const WallForces w = pattern_walls(c, kWall, P(0, 0.0155), Vec2Vel{});
  const Vec2Force up_right{{QForce::from_double(5.0), QForce::from_double(5.0)}};
  const Vec2Force f = assist_force(a, w, up_right);
  EXPECT_GT(f.e[0].to_double(), 0.4);
  EXPECT_LE(f.e[1].to_double(), 1e-3);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

TEST(ShiftFeel, KnobOpposesAccelerationAndIsOffWithoutMass) {
  fx::clear_sticky();
  const KnobParams off{QMassKg::zero(), QForce::from_double(5.0)};
  const KnobParams on{QMassKg::from_double(0.5), QForce::from_double(5.0)};
  KnobState s_off{};
  KnobState s_on{};
  constexpr std::uint32_t kRate = 1000;
  Vec2Force last{};
  for (int i = 0; i < 200; ++i) {
    // 1 m/s² along x: after the filter's settling (15 Hz: 0.05 s), -m a = -0.5 N.
    const Vec2Vel v{{QVel::from_double(0.001 * i), QVel::zero()}};
    EXPECT_EQ(fnorm(knob_force(off, s_off, v, kRate)), 0.0);
    last = knob_force(on, s_on, v, kRate);
  }
  EXPECT_NEAR(last.e[0].to_double(), -0.5, 5e-3);
  EXPECT_EQ(last.e[1].raw, 0);
  EXPECT_FALSE(fx::any(fx::sticky()));
}

}  // namespace
}  // namespace haptos::tools::shift
