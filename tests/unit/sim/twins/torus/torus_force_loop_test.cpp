// The torus's tangential force loop (torus.hpp, force_gain_permille / force_max_mN): the fixed-point
// assist against its double twin, its properties, and the stability argument of torus.hpp checked
// on a sampled model of one tangent direction.
// Bounds and where they come from: the tangential components are Q30 unit vectors times Q19
// forces (<= 2 LSB each, 3.8e-6 N), which the gain multiplies (G = 20: 7.6e-5 N); the ratio
// |a| / |f_t| is Q24 (6e-8, times |f_t| <= 100 N: 6e-6 N): 1e-4 N in all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "haptos/tools/torus/torus.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/twins/torus/torus_twin.hpp"

namespace haptos::tools::torus {
namespace {

namespace tw = twins::torus;
constexpr double kAssistTol_N = 1e-4;
constexpr double kHandForceMax_N = 100.0;
constexpr double kThetaMax_rad = 1.2;

tw::TorusParamsD twin_params(const TorusParams& p) {
  tw::TorusParamsD d;
  d.geometry.L1_m = p.geometry.L1_m.to_double();
  d.geometry.L2_m = p.geometry.L2_m.to_double();
  d.geometry.C_m = Eigen::Vector3d(p.geometry.C_m[0].to_double(), p.geometry.C_m[1].to_double(),
                                   p.geometry.C_m[2].to_double());
  d.force_gain = p.force_gain.to_double();
  d.force_max_N = p.force_max_N.to_double();
  return d;
}

TEST(TorusForceLoop, DefaultsAreTheTablesAndTheTwinUsesTheSameDeadband) {
  const TorusParams p = torus_default_params();
  EXPECT_DOUBLE_EQ(p.force_gain.to_double(), kTorusForceGainDefault_permille * 1e-3);
  EXPECT_DOUBLE_EQ(p.force_max_N.to_double(), kTorusForceMaxDefault_mN * 1e-3);
  EXPECT_DOUBLE_EQ(kForceDeadband_N, tw::kForceDeadband_N);
}

// Over random points of the torus and hand forces up to 100 N: the firmware's assist is the
// twin's within kAssistTol_N; it lies in the tangent plane, along the hand's tangential force,
// with |a| = min(G (|f_t| - f_db), F_max) (twin), zero inside the deadband.
TEST(TorusForceLoop, AssistMatchesTheTwinAndIsAlongTheHandsTangentialForce) {
  const TorusParams p = torus_default_params();
  const tw::TorusParamsD pd = twin_params(p);
  std::mt19937_64 rng(51);
  std::uniform_real_distribution<double> uth(-kThetaMax_rad, kThetaMax_rad);
  std::uniform_real_distribution<double> uf(-kHandForceMax_N, kHandForceMax_N);
  std::uniform_real_distribution<double> usmall(-0.3, 0.3);
  double worst = 0.0;
  int capped = 0;
  int in_deadband = 0;
  for (int s = 0; s < 20000; ++s) {
    const Eigen::Vector2d th(uth(rng), uth(rng));
    // A quarter of the forces are small: the deadband's edge is crossed.
    const bool small = s % 4 == 0;
    const Eigen::Vector3d f = small ? Eigen::Vector3d(usmall(rng), usmall(rng), usmall(rng))
                                    : Eigen::Vector3d(uf(rng), uf(rng), uf(rng));
    const TorusPoint pt = torus_point(
        p.geometry, TorusAngles{QTheta::from_double(th[0]), QTheta::from_double(th[1])});
    const tw::TorusPointD ptd = tw::torus_point(pd.geometry, th);
    const Vec3<QForce> f_fx{{QForce::from_double(f.x()), QForce::from_double(f.y()),
                             QForce::from_double(f.z())}};
    const fx::Vec<2, QForce> a = torus_force_assist(p, pt, f_fx);
    const Eigen::Vector2d a_d = tw::torus_force_assist(pd, ptd, f);
    const Eigen::Vector2d a_fx(a[0].to_double(), a[1].to_double());
    worst = std::max(worst, (a_fx - a_d).norm());
    const Eigen::Vector2d f_t(ptd.t1.dot(f), ptd.t2.dot(f));
    if (f_t.norm() <= tw::kForceDeadband_N - kAssistTol_N) {
      EXPECT_EQ(a[0].raw, 0);
      EXPECT_EQ(a[1].raw, 0);
      ++in_deadband;
      continue;
    }
    if (a_d.norm() >= pd.force_max_N - kAssistTol_N) {
      ++capped;
    }
    // Along f_t: the cross product vanishes, the dot product is positive.
    EXPECT_NEAR(a_d.x() * f_t.y() - a_d.y() * f_t.x(), 0.0, 1e-9 * (1.0 + f_t.squaredNorm()));
    EXPECT_GE(a_d.dot(f_t), 0.0);
    const double expected = std::min(pd.force_gain * std::max(0.0, f_t.norm() - tw::kForceDeadband_N),
                                     pd.force_max_N);
    EXPECT_NEAR(a_d.norm(), expected, 1e-9 * (1.0 + expected));
  }
  EXPECT_LE(worst, kAssistTol_N);
  EXPECT_GT(capped, 100);
  EXPECT_GT(in_deadband, 100);
}

// Gain 0 (the shift tool's setting) adds nothing at any force.
TEST(TorusForceLoop, ZeroGainIsOff) {
  TorusParams p = torus_default_params();
  p.force_gain = QGain::zero();
  const TorusPoint pt = torus_point(p.geometry, TorusAngles{});
  const Vec3<QForce> f{{QForce::from_double(30.0), QForce::from_double(-20.0), QForce::from_double(5.0)}};
  const fx::Vec<2, QForce> a = torus_force_assist(p, pt, f);
  EXPECT_EQ(a[0].raw, 0);
  EXPECT_EQ(a[1].raw, 0);
}

// The stability argument of torus.hpp on one tangent direction, sampled as the firmware runs it:
// mass m (kg) moved by (hand + assist) with the assist G times the F/T-filtered hand force
// (first order, τ_f = 5 ms, estimator.hpp) computed from the previous period's sample and held
// for one period (zero-order hold), the plant in 10 substeps per period (sim/plant); the hand a
// spring-damper (300 N/m, 20 N·s/m, the HIL operator) to a reference that steps 20 mm. At the
// default G, for every handle mass from 0.5 kg, and at the table's maximum G from 2 kg, at 1 and
// 4 kHz, the error settles below 0.1 mm within 3 s with less than 20 % overshoot; and the bound
// is real: the maximum G with 0.5 kg diverges at 1 kHz.
struct StepResult {
  double final_error_m = 0.0;
  double overshoot_m = 0.0;
};

StepResult tangent_step(double m_kg, double gain, double rate_Hz) {
  constexpr double kHandK_N_per_m = 300.0;
  constexpr double kHandB_N_s_per_m = 20.0;
  constexpr double kFilterTau_s = 5e-3;
  constexpr double kStep_m = 0.02;
  constexpr double kDuration_s = 3.0;
  constexpr int kSubsteps = 10;  // the plant's 10 kHz substeps at 1 kHz (sim/plant)
  const double T = 1.0 / rate_Hz;
  const double alpha = 1.0 - std::exp(-T / kFilterTau_s);
  double x = 0.0;
  double v = 0.0;
  double f_filt = 0.0;
  double assist = 0.0;
  StepResult r;
  const int n = static_cast<int>(kDuration_s * rate_Hz);
  for (int k = 0; k < n; ++k) {
    const double f_hand = kHandK_N_per_m * (kStep_m - x) - kHandB_N_s_per_m * v;
    f_filt += alpha * (f_hand - f_filt);
    const double dt = T / kSubsteps;
    for (int i = 0; i < kSubsteps; ++i) {
      const double f = kHandK_N_per_m * (kStep_m - x) - kHandB_N_s_per_m * v;
      v += dt * (f + assist) / m_kg;
      x += dt * v;
    }
    assist = gain * f_filt;  // acts from the next period: the servo's one-period delay
    r.overshoot_m = std::max(r.overshoot_m, x - kStep_m);
  }
  r.final_error_m = std::fabs(x - kStep_m);
  return r;
}

TEST(TorusForceLoop, SampledTangentLoopIsStableOverThePumasHandleMasses) {
  constexpr double kSettled_m = 1e-4;
  constexpr double kOvershootMax_m = 0.2 * 0.02;
  constexpr double kLightest_kg = 0.5;
  const double g_default = kTorusForceGainDefault_permille * 1e-3;
  const double g_max = kTorusForceGainMax_permille * 1e-3;
  for (const double m : {kLightest_kg, 2.0, 5.0, 10.0}) {
    for (const double rate : {1000.0, 4000.0}) {
      const StepResult d = tangent_step(m, g_default, rate);
      EXPECT_LE(d.final_error_m, kSettled_m) << "m " << m << " kg, rate " << rate;
      EXPECT_LE(d.overshoot_m, kOvershootMax_m) << "m " << m << " kg, rate " << rate;
      if (m > kLightest_kg) {
        const StepResult x = tangent_step(m, g_max, rate);
        EXPECT_LE(x.final_error_m, kSettled_m) << "G max, m " << m << " kg, rate " << rate;
        EXPECT_LE(x.overshoot_m, kOvershootMax_m) << "G max, m " << m << " kg, rate " << rate;
      }
    }
  }
  EXPECT_FALSE(tangent_step(kLightest_kg, g_max, 1000.0).final_error_m <= kSettled_m);
}

}  // namespace
}  // namespace haptos::tools::torus
