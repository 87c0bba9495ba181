// The virtual arm's held substep dynamics (virtual_arm.hpp: B2 and C2 q̇2 evaluated once per
// 500 Hz period and held over its two 1 ms ZOH steps, tools::SubstepDynamics::kHeld) against the
// exact ZOH of eq. 4.2 (renewed at each substep), in the double twin, over a closed-loop run: the
// fixed-point tool drives the double plant through the hand's -y and +x moves of §6.1 (0.15 m in
// 2 s, minimum jerk, 0.5 s holds), and two twins, one held and one renewed, take the same real-arm
// states and hand wrenches each cycle and integrate their own virtual arms.
// Tolerances and where they come from:
// - held twin against the exact one: the hold changes the second substep's q̈2 by B2's and
//   C2 q̇2's relative change over 1 ms, |q̇| h |∂B/∂q| / |B|, about 1e-3 at the moves' 0.3 rad/s
//   peak joint speed (|∂B/∂q| / |B| of order 1 on the UR5e), i.e. a q̈2 perturbation of 1e-3 |q̈2|
//   that the constraint loop (eq. 3.28, ω 10.5 rad/s) answers in e and u with the same fraction of
//   their dynamic part; bounded at 1 % of the exact run's peak |e_p| and |u_f|, plus the state
//   words' resolution (1 µm, 1 mN);
// - the fixed-point tool's virtual arm against the held twin's: both close on the same real arm,
//   but the tool takes q1 at the wire's 1 µrad and the hand's wrench at 1 mN / 1 µN·m in the
//   sensing frame, the twin exactly, and each virtual arm integrates its own law's inputs between
//   corrections: a regression bound at 20 % of the exact run's peak |e_p| (measured: 12 %).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "coupling_rig.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/twins/coupling/coupling_twin.hpp"

namespace haptos::tools::testing {
namespace {

namespace tw = twins::coupling;

constexpr double kMove_m = 0.15;
constexpr double kMove_s = 2.0;
constexpr double kHold_s = 0.5;
constexpr double kRelTol = 1e-2;
constexpr double kEAbsTol_m = 1e-6;
constexpr double kUAbsTol_N = 1e-3;
constexpr double kToolVsTwinRel = 0.2;
constexpr double kMinPeakE_m = 1e-4;  // the moves must load the constraint

double min_jerk(double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); }

TEST(CouplingSubsteps, HeldDynamicsAgainstTheExactZoh) {
  const model::JointVector q0 =
      (model::JointVector(6) << 0.0, -1.9, 1.4, -1.07, -0.785, 0.0).finished();
  CouplingRig rig(q0, [](runtime::ToolState& s) { s.params[kCouplingWallAt] = 0; });
  tw::CouplingParams held_p;
  held_p.wall_stiffness_N_per_m = 0.0;
  held_p.rate_Hz = kRate_Hz;
  tw::CouplingParams exact_p = held_p;
  exact_p.renew_substep_dynamics = true;
  tw::CouplingTwin held = tw::make_twin(rig.twin, held_p);
  tw::CouplingTwin exact = tw::make_twin(rig.twin, exact_p);
  tw::anchor(held, rig.state.q_rad, rig.state.qd_rad_per_s);
  tw::anchor(exact, rig.state.q_rad, rig.state.qd_rad_per_s);

  const std::vector<Eigen::Vector3d> dirs = {{0.0, -1.0, 0.0}, {1.0, 0.0, 0.0}};
  model::PoseD T_ref = plant::handle_pose(rig.state);
  double peak_e = 0.0, peak_u = 0.0, worst_de = 0.0, worst_du = 0.0, worst_tool = 0.0;
  model::RobotDataD d = model::make_data(rig.twin);
  for (const Eigen::Vector3d& dir : dirs) {
    const model::PoseD T0 = T_ref;
    const int n_move = static_cast<int>(kMove_s * kRate_Hz);
    const int n_all = n_move + static_cast<int>(kHold_s * kRate_Hz);
    for (int k = 0; k < n_all; ++k) {
      Reference ref;
      ref.T = T0;
      ref.T.p = T0.p + dir * kMove_m * min_jerk(std::min(1.0, static_cast<double>(k + 1) / n_move));
      T_ref = ref.T;
      const model::JointVector q1 = rig.state.q_rad;
      const model::JointVector qd1 = rig.state.qd_rad_per_s;
      const model::Vector6 h1 = rig.hand_wrench(ref);
      const tw::CycleD a = tw::coupling_step(held, q1, qd1, h1, true);
      const tw::CycleD b = tw::coupling_step(exact, q1, qd1, h1, true);
      rig.cycle(ref, true);
      peak_e = std::max(peak_e, b.e.head<3>().cwiseAbs().maxCoeff());
      peak_u = std::max(peak_u, b.solution.u.head<3>().cwiseAbs().maxCoeff());
      worst_de = std::max(worst_de, (a.e.head<3>() - b.e.head<3>()).cwiseAbs().maxCoeff());
      worst_du = std::max(worst_du,
                          (a.solution.u.head<3>() - b.solution.u.head<3>()).cwiseAbs().maxCoeff());
      model::forward_kinematics(rig.twin, d, held.q2);
      worst_tool = std::max(worst_tool, (rig.virtual_pose().p - d.T_base_tool.p).cwiseAbs().maxCoeff());
    }
  }
  std::printf("exact twin: peak |e_p| %.3g m, |u_f| %.3g N; held - exact: e_p %.3g m (%.3g of peak), "
              "u_f %.3g N (%.3g); tool - held twin: virtual tool point %.3g m\n",
              peak_e, peak_u, worst_de, worst_de / peak_e, worst_du, worst_du / peak_u, worst_tool);
  EXPECT_GT(peak_e, kMinPeakE_m);
  EXPECT_LE(worst_de, kRelTol * peak_e + kEAbsTol_m);
  EXPECT_LE(worst_du, kRelTol * peak_u + kUAbsTol_N);
  EXPECT_LE(worst_tool, kToolVsTwinRel * peak_e);
  EXPECT_EQ(rig.flagged_cycles, 0);
}

}  // namespace
}  // namespace haptos::tools::testing
