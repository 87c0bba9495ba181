// The PHANToM guidance kernels against their double twins (sim/twins/phantom/guidance_twin.hpp):
// the tangent projection and force loop of seed 003 eq. 16–17 on random normals and torques, the
// handicap score of 001 §IV, §VI over a run of errors, and the teacher's pens (pressing circle,
// calligraphy stroke) over their periods.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "haptos/runtime/estimator.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/force_position.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/handicap.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"
#include "haptos/twins/phantom/guidance_twin.hpp"

namespace haptos::tools::phantom {
namespace {

namespace tw = twins::phantom;
constexpr int kSamples = 500;
constexpr unsigned kSeed = 20261213;
constexpr double kDt_s = 0.001;

TEST(PhantomGuidanceTwin, ForcePositionMatchesTwin) {
  std::mt19937 rng(kSeed);
  // J_φ of the seed plane over the workspace: (0, l1 c2 + l2 s3, l2 s3), |J| <= 0.28 m/rad; any
  // direction is drawn. Torques within the device's ±1 N·m, forces within ±3 N.
  std::uniform_real_distribution<double> jac(-0.16, 0.16), torque(-1.0, 1.0), force(0.0, 3.0);
  const ForceGains g{QForceGain::from_double(kGuidanceForceP),
                     QForceGain::from_double(kGuidanceForceI_per_s)};
  double worst_p = 0.0, worst_f = 0.0, worst_fn = 0.0;
  QImpulse dF{};
  double dF_d = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::Vector3d Jd(jac(rng), jac(rng), jac(rng));
    if (Jd.norm() < 0.02) continue;  // far from any reachable state of the PHANToM on the plane
    const Eigen::Vector3d td(torque(rng), torque(rng), torque(rng));
    const double lambda = force(rng), lambda_d = force(rng);
    fx::Vec<3, QJac> J;
    JointArray<QTorque> t{};
    for (std::size_t j = 0; j < 3; ++j) {
      J[j] = QJac::from_double(Jd[static_cast<Eigen::Index>(j)]);
      t[j] = QTorque::from_double(td[static_cast<Eigen::Index>(j)]);
    }
    const ForcePositionTorque fp =
        force_position_torque(J, t, QForce::from_double(lambda), QForce::from_double(lambda_d), g,
                              safety::QFraction::from_double(kDt_s), dF);
    const tw::ForcePositionD fd =
        tw::force_position_torque(Jd, td, lambda, lambda_d, kGuidanceForceP,
                                  kGuidanceForceI_per_s, kDt_s, dF_d);
    ASSERT_TRUE(fp.ok);
    worst_fn = std::max(worst_fn, std::abs(fp.f_n_N.to_double() - fd.f_n_N));
    for (std::size_t j = 0; j < 3; ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      worst_p = std::max(worst_p, std::abs(fp.tau_p_Nm[j].to_double() - fd.tau_p_Nm[i]));
      worst_f = std::max(worst_f, std::abs(fp.tau_f_Nm[j].to_double() - fd.tau_f_Nm[i]));
    }
  }
  // The ratio (J_φ·τ)/|J_φ|² rounds to Q19 N (1e-6) but is divided by |J|² >= 4e-4 m²/rad²:
  // the Q24 numerator's LSB (6e-8) becomes 1.5e-4 N at the smallest normal, times |J| <= 0.28:
  // 4e-5 N·m. The force path: Q16 gains (1.5e-5) times forces <= 3 N and K_F = 40/s times the
  // Q24 integral's rounding per step (6e-8 N·s, accumulated over the run, clamped): 1e-4 N.
  EXPECT_LT(worst_p, 5e-5);
  EXPECT_LT(worst_fn, 1e-4);
  EXPECT_LT(worst_f, 5e-5);
  RecordProperty("worst_tau_p_Nm", std::to_string(worst_p));
  RecordProperty("worst_f_n_N", std::to_string(worst_fn));
}

TEST(PhantomGuidanceTwin, HandicapScoreMatchesTwinOverARun) {
  std::mt19937 rng(kSeed + 1);
  std::uniform_real_distribution<double> err(0.0, 0.02);
  const double e_max = 0.010;
  const safety::QFraction alpha = runtime::lowpass_alpha_tau(1'000'000U, kHandicapWindow_ns);
  HandicapScore s;
  double mean_d = e_max;
  double worst_H = 0.0;
  // 10 s of a trainee whose error wanders over 0..20 mm: the low-pass of one rounding per step
  // (Q28, 3.7e-9 m) settles at rounding / α ≈ 2000 × 3.7e-9 = 7.5e-6 m at worst, 7.5e-4 of e_max.
  for (int k = 0; k < 10'000; ++k) {
    const double e = err(rng);
    const double H = handicap_update(s, QPos::from_double(e), QPos::from_double(e_max), alpha)
                         .to_double();
    const double H_d = tw::handicap_update(mean_d, e, e_max, alpha.to_double());
    worst_H = std::max(worst_H, std::abs(H - H_d));
  }
  EXPECT_LT(worst_H, 1e-3);
  RecordProperty("worst_H", std::to_string(worst_H));
}

TEST(PhantomGuidanceTwin, PensMatchTwin) {
  double worst_p = 0.0, worst_f = 0.0;
  const QPos r = QPos::from_double(kCircleRadius_m);
  for (int k = 0; k < kSamples; ++k) {
    const double phase = k / static_cast<double>(kSamples);
    const fx::Q<30> ph = fx::Q<30>::from_double(phase);
    const PenPoint c = circle_pen(r, ph);
    const PenPoint s = stroke_pen(ph);
    const tw::PenPointD cd = tw::circle_pen(kCircleRadius_m, phase);
    const tw::PenPointD sd = tw::stroke_pen(phase);
    for (std::size_t a = 0; a < 3; ++a) {
      const auto i = static_cast<Eigen::Index>(a);
      worst_p = std::max({worst_p, std::abs(c.p_m[a].to_double() - cd.p_m[i]),
                          std::abs(s.p_m[a].to_double() - sd.p_m[i])});
    }
    worst_f = std::max({worst_f, std::abs(c.press_N.to_double() - cd.press_N),
                        std::abs(s.press_N.to_double() - sd.press_N)});
  }
  // Q30 weights and sines times 25 mm and Q28 positions: 1e-7 m; Q19 forces: 1e-5 N.
  EXPECT_LT(worst_p, 1e-7);
  EXPECT_LT(worst_f, 1e-5);
  RecordProperty("worst_pen_m", std::to_string(worst_p));
  RecordProperty("worst_press_N", std::to_string(worst_f));
}

}  // namespace
}  // namespace haptos::tools::phantom
