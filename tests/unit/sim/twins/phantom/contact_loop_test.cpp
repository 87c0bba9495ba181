// The contact tool in closed loop (phantom_rig.hpp: plant + emulated card + PhantomBoard + the real
// servo_step): a static object held within ε while pressing and sliding, with the normal force of
// the double twin's constrained Lagrangian; a dynamic object whose release follows
// m φ̈ + b φ̇ + k φ = 0 (seed 001 eq. 12) in frequency and decay.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "haptos/model/load_robot.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "haptos/twins/phantom/decay_fit.hpp"
#include "phantom_rig.hpp"

namespace haptos::test::phantom {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
constexpr double kY0_m = 0.020;                  // seed 003 §6.1
constexpr double kPlaneZ_m = kY0_m - tw::kL2_m;  // φ = z + l2 − y0 = 0

Eigen::Vector3d ik(const Eigen::Vector3d& p) {
  Eigen::Vector3d q;
  EXPECT_TRUE(tw::phantom_ik(p, q));
  return q;
}

double seed_phi(const Eigen::Vector3d& q) {
  return tw::kL2_m - tw::kL2_m * std::cos(q[1] + q[2]) + tw::kL1_m * std::sin(q[1]) - kY0_m;
}

TEST(PhantomContactLoop, StaticPlaneHoldsTheTipWithinEpsilonWhilePressingAndSliding) {
  constexpr double kEpsilon_m = 0.002;
  RigOptions o;
  o.tool_id = tp::kPhantomContactToolId;
  o.q0_rad = ik({0.14, 0.0, kPlaneZ_m + 0.008});
  o.params = {{tp::kParamStiffness_N_per_m, 800},
              {tp::kParamDamping_mN_s_per_m, 2000},
              {tp::kParamEpsilon_um, 2000}};
  PhantomRig rig(o);
  // The hand: down to 8 mm under the plane over 0.5 s (K 100 N/m: ~0.7 N once on the surface),
  // then a 40 mm slide along y from 1 s to 3 s, then a hold.
  const Eigen::Vector3d p0(0.14, 0.0, kPlaneZ_m + 0.008);
  const HandFn hand = spring_hand(
      [&](double t) {
        const double down = std::min(t / 0.5, 1.0) * 0.016;
        const double slide = std::clamp((t - 1.0) / 2.0, 0.0, 1.0) * -0.04;
        return Eigen::Vector3d(p0[0], slide, p0[2] - down);
      },
      100.0, 1.0, 3.0);
  model::RobotModelD robot =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  model::RobotDataD data = model::make_data(robot);
  double worst_phi = 0.0, worst_lambda = 0.0, lambda_peak = 0.0;
  double phi_early = 0.0, phi_late = 0.0;
  int n_early = 0, n_late = 0;
  double hold_lambda = 0.0, hold_hand = 0.0;
  int n_hold = 0;
  std::int32_t changes = 0;
  rig.run(3.5, hand, [&](const RigSample& s) {
    changes = s.words[tp::kContactPhaseChanges];
    if (s.t_s < 0.7) {
      return;
    }
    const double phi = seed_phi(s.q_rad);
    worst_phi = std::max(worst_phi, std::abs(phi));
    ASSERT_NE(s.words[tp::kContactPhase], static_cast<std::int32_t>(tp::Phase::kFree)) << s.t_s;
    ASSERT_EQ(s.safety, safety::SafetyState::kActive);
    // The twin's constrained Lagrangian at the plant's own (q, q̇).
    const tw::ConstraintD c;
    tw::ObjectD obj;
    obj.k_N_per_m = 800.0;
    obj.b_N_s_per_m = 2.0;
    model::JointVector q = s.q_rad, qd = s.qd_rad_per_s;
    const tw::ConstraintEvalD e = tw::evaluate_constraint(robot, data, c, q, qd);
    const tw::ContactForceD f = tw::constrained_lagrangian(robot, data, e, obj, q, qd);
    const double lambda = s.words[tp::kContactLambda_mN] / 1e3;
    worst_lambda = std::max(worst_lambda, std::abs(lambda - f.lambda_N));
    lambda_peak = std::max(lambda_peak, f.lambda_N);
    if (s.t_s > 1.1 && s.t_s < 1.6) {
      phi_early += phi;
      ++n_early;
    }
    if (s.t_s > 2.4 && s.t_s < 2.9) {
      phi_late += phi;
      ++n_late;
    }
    if (s.t_s > 3.2) {
      hold_lambda += lambda;
      hold_hand += -s.f_hand_N[2];
      ++n_hold;
    }
  });
  // Within ε from 0.7 s on (the tip reached the surface at ~0.25 s); one phase change (free →
  // collision) in the whole run: no chatter at the boundary.
  EXPECT_LT(worst_phi, kEpsilon_m);
  EXPECT_EQ(changes, 1);
  // No drift while sliding: the mean penetration at the start and the end of the slide (same
  // hand load) agree to 0.1 mm.
  EXPECT_NEAR(phi_early / n_early, phi_late / n_late, 1e-4);
  // λ against the twin at the plant's true state: the firmware differentiates its own encoder
  // angles (quantised to 1.4e-4 rad) through a 100 Hz low-pass; b φ̇'s share of that noise is
  // 2 N·s/m × 9 mm/s = 18 mN, the filter's lag on the slide's speed changes a few mN more.
  EXPECT_LT(worst_lambda, 0.05);
  // At rest the surface carries the hand: λ = the hand's normal push within the Coulomb friction
  // the compensation leaves (0.01 N·m per joint, 0.07 N at the tip).
  EXPECT_NEAR(hold_lambda / n_hold, hold_hand / n_hold, 0.07);
  RecordProperty("worst_phi_um", std::to_string(worst_phi * 1e6));
  RecordProperty("worst_lambda_vs_twin_mN", std::to_string(worst_lambda * 1e3));
  RecordProperty("slide_drift_um", std::to_string((phi_late / n_late - phi_early / n_early) * 1e6));
  RecordProperty("hold_lambda_N", std::to_string(hold_lambda / n_hold));
  RecordProperty("hold_hand_N", std::to_string(hold_hand / n_hold));
}

TEST(PhantomContactLoop, DynamicObjectAfterReleaseFollowsMassSpringDamper) {
  constexpr std::int32_t kMass_mg = 50'000;
  // √(k/m) = 50.6 rad/s (8.05 Hz), ζ = b / (2 √(k m)) = 0.100. Stiff enough that the Coulomb
  // friction the compensation leaves (a few mN·m per joint) is a small share of the spring's force
  // over the oscillation (at 5 Hz it added 9 % to the measured ζ).
  constexpr std::int32_t kStiffness = 128;
  constexpr std::int32_t kDamping_mN = 506;
  const double m = kMass_mg / 1e6, k = kStiffness, b = kDamping_mN / 1e3;
  RigOptions o;
  // 1 kHz. At 4 kHz the same run measures ω_n 62.1 rad/s and ζ 0.29 (+23 %, ×2.9): the
  // compensation's Coulomb part for resting joints (compensation.hpp) acts differently at that
  // rate; with it off the law alone gives ω within 1 % at 1 and 4 kHz on a frictionless plant.
  o.tool_id = tp::kPhantomContactToolId;
  o.q0_rad = ik({0.14, 0.0, kPlaneZ_m + 0.004});
  o.params = {{tp::kParamObject, 1},
              {tp::kParamMass_mg, kMass_mg},
              {tp::kParamStiffness_N_per_m, kStiffness},
              {tp::kParamDamping_mN_s_per_m, kDamping_mN},
              {tp::kParamEpsilon_um, 12'000}};
  PhantomRig rig(o);
  constexpr double kRelease_s = 1.5;
  const Eigen::Vector3d p0(0.14, 0.0, kPlaneZ_m + 0.004);
  const HandFn press = spring_hand(
      [&](double t) {
        return Eigen::Vector3d(p0[0], p0[1], p0[2] - std::min(t / 0.5, 1.0) * 0.016);
      },
      150.0, 0.5, 1.0);
  const HandFn hand = [&](double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    return t < kRelease_s ? press(t, p, v) : Eigen::Vector3d::Zero();
  };
  std::vector<double> ts, phis;
  double depth_at_release = 0.0;
  bool left_contact = false;
  rig.run(3.5, hand, [&](const RigSample& s) {
    const double phi = seed_phi(s.q_rad);
    if (s.t_s < kRelease_s) {
      depth_at_release = phi;
      return;
    }
    ts.push_back(s.t_s);
    phis.push_back(phi);
    left_contact =
        left_contact || s.words[tp::kContactPhase] == static_cast<std::int32_t>(tp::Phase::kFree);
  });
  const tw::DecayFit fit = tw::fit_decay(ts, phis);
  const double omega_n = std::sqrt(k / m);
  const double zeta = b / (2.0 * std::sqrt(k * m));
  EXPECT_LT(depth_at_release, -0.003);  // pressed in
  EXPECT_FALSE(left_contact);           // the oscillation stays inside the ε band
  // The fit's half cycles down to a quarter of the first (decay_fit.hpp): ln 4 / 0.316 + 1 = 5.4.
  EXPECT_GE(fit.half_cycles, 5);
  EXPECT_NEAR(fit.omega_n_rad_per_s, omega_n, 0.05 * omega_n);
  EXPECT_NEAR(fit.zeta, zeta, 0.05 * zeta);
  RecordProperty("omega_n_measured", std::to_string(fit.omega_n_rad_per_s));
  RecordProperty("omega_n_expected", std::to_string(omega_n));
  RecordProperty("zeta_measured", std::to_string(fit.zeta));
  RecordProperty("zeta_expected", std::to_string(zeta));
  RecordProperty("depth_at_release_mm", std::to_string(depth_at_release * 1e3));
}

}  // namespace
}  // namespace haptos::test::phantom
