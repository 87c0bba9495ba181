// The fixed-point coupling law against its double twin (sim/twins/coupling) at random UR5e states
// (joint angles within the limits, speeds up to half the velocity limit, hand wrenches up to the
// OptoForce's 200 N / 10 N·m, random start offsets), one cycle each: e, u and the
// master's torque.
//
// Tolerances and where they come from:
// - e_p, e_o: the state words' resolution (1 µm, 1 µrad: 0.5e-6 of rounding) plus the FK's 4e-9 m
//   per joint (robot/forward_kinematics.hpp) and the quaternions' few LSB of Q30: 6e-7.
// - u: the damped pseudo-inverse solves (Γ̂ Γ̂ᵀ + ρ² I) y = b̂ by a Q30 Cholesky factor (fx/dls.hpp)
//   whose condition reaches (σ_max / ρ)² = (20 / 0.02)² = 1e6 on the UR5e, where the factor's
//   first-order bound N κ 2^-29 (fx/solve.hpp) is 1e-2 relative; Γ's own rounding (the 25 % wrist
//   3's 6.4e-5 kg·m² holds 1075 LSB of QInertia, 4.7e-4 relative) stays below it. Bounded at
//   regular poses (condition estimate below 1e3, the tool's working range) as 1 % of |u|max plus
//   5 mN (the measured worst is 0.15 %); τ1 = -J1ᵀ u + g: the same times the 1 m reach, plus
//   0.02 N·m (g's bound, issue 3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "coupling_rig.hpp"
#include "haptos/twins/coupling/coupling_twin.hpp"

namespace haptos::tools::testing {
namespace {

namespace tw = twins::coupling;

constexpr int kStates = 300;
constexpr std::uint64_t kSeed = 20261213;
constexpr double kSpeedFraction = 0.5;
constexpr double kForceMax_N = 200.0;  // OptoForce HEX-E nominal capacity (seed 002 Table 5.1)
constexpr double kMomentMax_Nm = 10.0;
constexpr double kElbowOffsetMax_rad = 0.3;
constexpr double kEpTol_m = 6e-7;
constexpr double kEoTol_rad = 6e-7;
constexpr double kCondRegular = 1000.0;
constexpr double kURelTol = 1e-2;
constexpr double kReach_m = 1.0;
constexpr double kUAbsTol_N = 5e-3;
constexpr double kTauTol_Nm = 0.02;

struct Case {
  model::JointVector q1;
  model::JointVector qd1;
  model::Vector6 h1;
  double elbow_offset_rad;
};

Case random_case(const model::RobotModelD& twin, std::mt19937_64& rng) {
  Case c{model::JointVector(6), model::JointVector(6), model::Vector6::Zero(), 0.0};
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int j = 0; j < 6; ++j) {
    const model::JointD& jd = twin.joints[static_cast<std::size_t>(j)];
    // Within the limits less the largest elbow offset, so the virtual arm starts inside its own.
    const double mid = 0.5 * (jd.q_max + jd.q_min);
    const double half = 0.5 * (jd.q_max - jd.q_min) - kElbowOffsetMax_rad;
    c.q1[j] = mid + half * unit(rng);
    c.qd1[j] = kSpeedFraction * jd.qd_max * unit(rng);
  }
  for (int r = 0; r < 3; ++r) {
    c.h1[r] = kForceMax_N * unit(rng);
    c.h1[3 + r] = kMomentMax_Nm * unit(rng);
  }
  c.elbow_offset_rad = kElbowOffsetMax_rad * unit(rng);
  return c;
}

TEST(CouplingTwin, OneCycleAtRandomStates) {
  const model::RobotModelD twin = model::load_robot(std::string(HAPTOS_MODELS_DIR) + "/ur5e.drive.toml");
  std::mt19937_64 rng(kSeed);
  double worst_ep = 0.0, worst_eo = 0.0, worst_u = 0.0, worst_tau = 0.0;
  int regular = 0;
  for (int k = 0; k < kStates; ++k) {
    const Case c = random_case(twin, rng);
    // The twin: anchored at a state offset from the real arm, then one cycle.
    tw::CouplingParams p;
    // The offset the tool gets: a whole mrad.
    p.elbow_offset_rad = std::round(c.elbow_offset_rad * 1e3) * 1e-3;
    tw::CouplingTwin t = tw::make_twin(twin, p);
    tw::anchor(t, c.q1, c.qd1);
    // Move the real arm a little from the anchor so that e is not zero.
    model::JointVector q1 = c.q1;
    for (int j = 0; j < 6; ++j) {
      q1[j] += 0.01 * std::sin(1.0 + j + k);
    }
    const tw::CycleD ref = tw::coupling_step(t, q1, c.qd1, c.h1, true);

    // The tool: anchored the same way (a torque-off cycle at the anchor state), then one cycle at
    // q1 with the same hand wrench, exact inputs (no wire rounding).
    CouplingRig rig(c.q1, [&c](runtime::ToolState& s) {
      s.params[kCouplingElbowAt] = static_cast<std::int32_t>(std::lround(c.elbow_offset_rad * 1e3));
    });
    static_cast<void>(rig.tool_cycle(c.q1, c.qd1, model::Vector6::Zero(), false, false));
    const auto tau = rig.tool_cycle(q1, c.qd1, c.h1, true, false);
    // The twin's offset is the rounded one the tool got (a whole mrad).
    ASSERT_NEAR(c.elbow_offset_rad, rig.tool->params[kCouplingElbowAt] * 1e-3, 5e-4);

    const model::Vector6 e = rig.error();
    worst_ep = std::max(worst_ep, (e.head<3>() - ref.e.head<3>()).cwiseAbs().maxCoeff());
    worst_eo = std::max(worst_eo, (e.tail<3>() - ref.e.tail<3>()).cwiseAbs().maxCoeff());
    const double cond = rig.tool->words[kCouplingStateCond];
    if (cond < kCondRegular) {
      ++regular;
      const model::Vector6 u = rig.u();
      const double du = (u - ref.solution.u).cwiseAbs().maxCoeff();
      worst_u = std::max(worst_u, du / (ref.solution.u.cwiseAbs().maxCoeff() + 1.0));
      EXPECT_LE(du, kURelTol * ref.solution.u.cwiseAbs().maxCoeff() + kUAbsTol_N) << "state " << k;
      for (int j = 0; j < 6; ++j) {
        const double dt = std::fabs(tau[static_cast<std::size_t>(j)].to_double() - ref.tau1_Nm[j]);
        worst_tau = std::max(worst_tau, dt);
        EXPECT_LE(dt, kTauTol_Nm + kURelTol * kReach_m * ref.solution.u.cwiseAbs().maxCoeff())
            << "state " << k;
      }
    }
    EXPECT_LE((e.head<3>() - ref.e.head<3>()).cwiseAbs().maxCoeff(), kEpTol_m) << "state " << k;
    EXPECT_LE((e.tail<3>() - ref.e.tail<3>()).cwiseAbs().maxCoeff(), kEoTol_rad) << "state " << k;
  }
  std::printf("worst e_p %.3g m, e_o %.3g rad, u %.3g (relative), tau %.3g N·m (%d regular of %d)\n",
              worst_ep, worst_eo, worst_u, worst_tau, regular, kStates);
  EXPECT_GT(regular, kStates / 2);
}

}  // namespace
}  // namespace haptos::tools::testing
