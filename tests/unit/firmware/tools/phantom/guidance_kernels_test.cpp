// The PHANToM guidance kernels' firmware-only properties (no twin): eq. 16–17's tangent
// projection and force loop (force_position.hpp), the handicap score (handicap.hpp), and the
// teacher's pen (stroke_path.hpp). Against the double twin: tests/unit/sim/twins/phantom.
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/runtime/estimator.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/force_position.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/handicap.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"

namespace haptos::tools::phantom {
namespace {

using safety::QFraction;
constexpr double kDt_s = 0.001;
// J_φ of the seed plane at the circle's centre (q = IK of (l1, h, y0 − l2)): (0, l1 c2 + l2 s3,
// l2 s3) ≈ (0, 0.19, 0.05) m/rad; any tangent J of that size will do.
const fx::Vec<3, QJac> kJ{{QJac::from_double(0.0), QJac::from_double(0.19),
                           QJac::from_double(0.05)}};

double dot(const fx::Vec<3, QJac>& J, const JointArray<QTorque>& t) {
  double s = 0.0;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) s += J[j].to_double() * t[j].to_double();
  return s;
}

TEST(PhantomGuidanceKernels, TangentProjectionCannotPressOnTheSurface) {
  const JointArray<QTorque> tau{QTorque::from_double(0.3), QTorque::from_double(-0.7),
                                QTorque::from_double(0.4)};
  const JointArray<QTorque> t = tangent_projection(kJ, tau);
  // J_φ Q τ = 0: the residual is the rounding of the ratio (Q19 N, 1.9e-6 N) times |J|² and of
  // each product (Q19 N·m): below 1e-5 N·m²/rad.
  EXPECT_NEAR(dot(kJ, t), 0.0, 1e-5);
  // Idempotent (Q² = Q) to the same rounding, and a pure normal torque J_φᵀ f vanishes.
  const JointArray<QTorque> tt = tangent_projection(kJ, t);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) EXPECT_NEAR(tt[j].to_double(), t[j].to_double(), 1e-5);
  JointArray<QTorque> normal{};
  for (std::size_t j = 0; j < kPhantomJoints; ++j) normal[j] = fx::mul<QTorque>(kJ[j], QForce::from_double(2.0));
  const JointArray<QTorque> tn = tangent_projection(kJ, normal);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) EXPECT_NEAR(tn[j].to_double(), 0.0, 1e-5);
}

TEST(PhantomGuidanceKernels, ForceLoopPushesALightPressInAndClampsItsIntegral) {
  const ForceGains g{QForceGain::from_double(kGuidanceForceP),
                     QForceGain::from_double(kGuidanceForceI_per_s)};
  const QFraction dt = QFraction::from_double(kDt_s);
  QImpulse dF{};
  const JointArray<QTorque> none{};
  // The trainee presses 0.4 N where the teacher pressed 1.0 N: f_n < 0 (into the object, λ > 0
  // pushes out), −K_λ · 0.6 N at once plus one step of the integral.
  ForcePositionTorque fp = force_position_torque(kJ, none, QForce::from_double(0.4),
                                                 QForce::from_double(1.0), g, dt, dF);
  ASSERT_TRUE(fp.ok);
  EXPECT_NEAR(fp.f_n_N.to_double(),
              -kGuidanceForceP * 0.6 - kGuidanceForceI_per_s * 0.6 * kDt_s, 1e-5);
  EXPECT_NEAR(fp.tau_f_Nm[1].to_double(), kJ[1].to_double() * fp.f_n_N.to_double(), 1e-5);
  // Held for 2 s the integral stops at the clamp (anti-windup).
  for (int i = 0; i < 2000; ++i) {
    fp = force_position_torque(kJ, none, QForce::from_double(0.4), QForce::from_double(1.0), g,
                               dt, dF);
  }
  EXPECT_NEAR(dF.to_double(), -kForceIntegralMax_N_s, 1e-6);
  // Pressing as the teacher does, the proportional part is zero.
  QImpulse zero{};
  fp = force_position_torque(kJ, none, QForce::from_double(1.0), QForce::from_double(1.0), g, dt,
                             zero);
  EXPECT_EQ(fp.f_n_N.raw, 0);
  // No normal (J_φ = 0): nothing.
  fp = force_position_torque(fx::Vec<3, QJac>{}, none, QForce::zero(), QForce::from_double(1.0), g,
                             dt, zero);
  EXPECT_FALSE(fp.ok);
}

TEST(PhantomGuidanceKernels, HandicapScoreStartsANoviceAndSettlesOnTheRecentError) {
  const QPos e_max = QPos::from_double(0.010);
  const QFraction alpha = runtime::lowpass_alpha_tau(1'000'000U, kHandicapWindow_ns);
  HandicapScore s;
  EXPECT_NEAR(handicap_update(s, QPos::from_double(0.004), e_max, alpha).to_double(), 1.0, 1e-3);
  // 5 windows of a trainee 4 mm off: H = 0.4 to e^-5 of the 0.6 start (0.4 %) plus rounding.
  QFraction H{};
  for (int i = 0; i < 10'000; ++i) H = handicap_update(s, QPos::from_double(0.004), e_max, alpha);
  EXPECT_NEAR(H.to_double(), 0.4, 0.6 * std::exp(-5.0) + 1e-4);
  // Monotone in the error and clamped to [0, 1].
  EXPECT_LT(handicap_of(QPos::from_double(0.002), e_max), handicap_of(QPos::from_double(0.003), e_max));
  EXPECT_EQ(handicap_of(QPos::from_double(0.020), e_max), QFraction::one());
  EXPECT_EQ(handicap_of(QPos::zero(), e_max), QFraction::zero());
  EXPECT_EQ(handicap_of(QPos::from_double(0.001), QPos::zero()), QFraction::one());
}

TEST(PhantomGuidanceKernels, StrokeRunsBetweenItsEndsWithAThickHeadAndAThinTail) {
  const PenPoint start = stroke_pen(fx::Q<30>::zero());
  const PenPoint end = stroke_pen(fx::Q<30>::from_double(0.5));
  const fx::Vec<3, QPos> c = circle_centre_m();
  // P0 and P3 about the centre, on the plane; 1e-7 m: a few Q30 weight roundings of 25 mm.
  EXPECT_NEAR(start.p_m[0].to_double() - c[0].to_double(), kStrokeP_m[0][0], 1e-7);
  EXPECT_NEAR(start.p_m[1].to_double() - c[1].to_double(), kStrokeP_m[0][1], 1e-7);
  EXPECT_NEAR(end.p_m[0].to_double() - c[0].to_double(), kStrokeP_m[3][0], 1e-7);
  EXPECT_NEAR(end.p_m[1].to_double() - c[1].to_double(), kStrokeP_m[3][1], 1e-7);
  EXPECT_EQ(start.p_m[2], c[2]);
  // Thin at both ends, thick a third of the way (s = 1/3 at τ = 0.4119, phase 0.206).
  EXPECT_NEAR(start.press_N.to_double(), kStrokeThin_N, 1e-5);
  EXPECT_NEAR(end.press_N.to_double(), kStrokeThin_N, 1e-5);
  double thickest = 0.0;
  for (int i = 0; i <= 500; ++i) {
    thickest = std::max(thickest, stroke_pen(fx::Q<30>::from_double(i / 1000.0)).press_N.to_double());
  }
  EXPECT_NEAR(thickest, kStrokeThick_N, 1e-3);
  // Back along the same curve: phase 1 − x is phase x.
  const PenPoint a = stroke_pen(fx::Q<30>::from_double(0.3));
  const PenPoint b = stroke_pen(fx::Q<30>::from_double(0.7));
  EXPECT_NEAR(a.p_m[0].to_double(), b.p_m[0].to_double(), 1e-7);
  EXPECT_NEAR(a.press_N.to_double(), b.press_N.to_double(), 1e-5);
  // Minimum jerk: half way at half time, rest at the ends.
  EXPECT_NEAR(min_jerk(fx::Q<30>::from_double(0.5)).to_double(), 0.5, 1e-8);
  EXPECT_EQ(min_jerk(fx::Q<30>::one()), fx::Q<30>::one());
}

TEST(PhantomGuidanceKernels, PressingCircleVariesOncePerTurn) {
  const QPos r = QPos::from_double(kCircleRadius_m);
  EXPECT_NEAR(circle_pen(r, fx::Q<30>::zero()).press_N.to_double(), kCirclePress_N, 1e-5);
  EXPECT_NEAR(circle_pen(r, fx::Q<30>::from_double(0.25)).press_N.to_double(),
              kCirclePress_N + kCirclePressAmp_N, 1e-5);
  EXPECT_NEAR(circle_pen(r, fx::Q<30>::from_double(0.75)).press_N.to_double(),
              kCirclePress_N - kCirclePressAmp_N, 1e-5);
}

}  // namespace
}  // namespace haptos::tools::phantom
