// Surface collision (seed 002 §6.3) and physical limitation (§6.4) in closed loop at 500 Hz with the
// double UR5e plant as the real arm.
// - Wall: the hand pushes the handle toward +x with a constant 30 N (and holds y, z and the
//   orientation with its spring); the virtual arm meets the wall at x = 0.45 m (k = 6000 N/m) and
//   stops. Steady state: the virtual arm's penetration is F/k = 5 mm within 5 % (issue 8), the real
//   arm stops too (the master feels the wall: the constraint force on it balances the 30 N push
//   within 5 %).
// - Limitation: the virtual arm's elbow starts 0.4 rad closer to straight than the real one's; the
//   hand pulls the handle away from the shoulder with 30 N. The virtual arm reaches full extension
//   (its elbow within 0.05 rad of straight); the real arm, shifted by the start offset Δp, never
//   gets beyond the virtual arm's reach by more than 2 mm, and the constraint force on it balances
//   the pull within 10 % over the last 0.5 s (the master feels the virtual arm's limit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling_rig.hpp"

namespace haptos::tools::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPush_N = 30.0;
constexpr double kWallStiffness_N_per_m = 6000.0;
constexpr double kPenetrationTol = 0.05;  // issue 8: F/k within 5 %
constexpr double kForceBalanceTol = 0.05;
constexpr double kWallRun_s = 6.0;
// A hand that holds the handle steady while it pushes (ζ ≈ 0.8 on the arm's ~5 kg at 300 N/m).
constexpr double kWallHandDamping_N_s_per_m = 60.0;
constexpr double kAverage_s = 0.5;  // the steady state is averaged over the last half second
constexpr double kRestSpeed_m_per_s = 2e-3;
constexpr double kLimitRun_s = 4.0;
constexpr double kElbowOffset_rad = -0.4;
constexpr double kStretchedElbow_rad = 0.05;
constexpr double kLimitForceTol = 0.10;
// The free-space tracking bound (issue 8): the real arm stays within it of the virtual reach.
constexpr double kReachTol_m = 2e-3;

TEST(CouplingContact, VirtualWallStopsBothArmsAtFOverK) {
  // Base turned by π: the handle at (+0.34, +0.13, 0.60) m, 0.11 m in front of the wall.
  const model::JointVector q0 = (model::JointVector(6) << kPi, -1.9, 1.4, -1.07, -0.785, 0.0).finished();
  CouplingRig rig(q0, [](runtime::ToolState&) {});
  ASSERT_EQ(rig.tool->params[kCouplingWallAt], static_cast<int>(kWallStiffness_N_per_m));
  const model::PoseD T0 = plant::handle_pose(rig.state);
  rig.hand.f_const_N = Eigen::Vector3d(kPush_N, 0.0, 0.0);
  rig.hand.k_N_per_m = 300.0;
  rig.hand.b_N_s_per_m = kWallHandDamping_N_s_per_m;
  const int n = static_cast<int>(kWallRun_s * kRate_Hz);
  const int n_avg = static_cast<int>(kAverage_s * kRate_Hz);
  double pen_sum = 0.0, u_sum = 0.0, real_x_sum = 0.0, speed_max = 0.0, f_hand_sum = 0.0;
  for (int k = 0; k < n; ++k) {
    Reference ref{T0};
    ref.T.p.x() = plant::handle_pose(rig.state).p.x();  // the spring holds y, z only; x is pushed
    rig.cycle(ref, true);
    if (k >= n - n_avg) {
      pen_sum += rig.tool->words[kCouplingStatePenetration_um] * kMicro;
      u_sum += rig.u()[0];
      f_hand_sum += rig.wrench_base[0];
      real_x_sum += plant::handle_pose(rig.state).p.x();
      speed_max = std::max(speed_max, std::fabs(plant::handle_twist(rig.state)[0]));
    }
  }
  const double pen = pen_sum / n_avg;
  const double u_x = u_sum / n_avg;
  const double f_x = f_hand_sum / n_avg;
  const double expected = f_x / kWallStiffness_N_per_m;
  std::printf("wall: virtual penetration %.4f mm (F/k %.4f mm, %.2f %%), real arm x %.5f m, u_x %.3f N "
              "(hand %.3f N), speed %.2g m/s\n",
              pen * 1e3, expected * 1e3, 100.0 * (pen - expected) / expected, real_x_sum / n_avg,
              u_x, f_x, speed_max);
  EXPECT_EQ(rig.flagged_cycles, 0) << "the tool raised fixed-point flags (a supervisor fault)";
  EXPECT_NEAR(pen, expected, kPenetrationTol * expected);
  // The master feels the wall: u (the constraint force, -u on the real arm) balances the push.
  EXPECT_NEAR(u_x, f_x, kForceBalanceTol * f_x);
  EXPECT_LT(speed_max, kRestSpeed_m_per_s);
  // The real arm stands at the virtual one's position (e -> 0 at rest, §3.4).
  EXPECT_NEAR(real_x_sum / n_avg - 0.45, expected, kPenetrationTol * expected + 1e-4);
}

TEST(CouplingContact, RealArmHeldBackAtVirtualFullExtension) {
  const model::JointVector q0 = (model::JointVector(6) << 0.0, -1.9, 1.0, -0.67, -0.785, 0.0).finished();
  CouplingRig rig(q0, [](runtime::ToolState& s) {
    s.params[kCouplingWallAt] = 0;
    s.params[kCouplingElbowAt] = static_cast<std::int32_t>(std::lround(kElbowOffset_rad * 1e3));
  });
  const model::PoseD T0 = plant::handle_pose(rig.state);
  const Eigen::Vector3d dp = rig.virtual_pose().p - T0.p;  // Δp of the start poses
  // Away from the shoulder (joint 2's axis at the base, z = 0.1625 m), in the arm's vertical plane.
  const Eigen::Vector3d shoulder(0.0, T0.p.y(), 0.1625);
  const Eigen::Vector3d out = (T0.p - shoulder).normalized();
  rig.hand.f_const_N = kPush_N * out;
  rig.hand.k_N_per_m = 0.0;
  const int n = static_cast<int>(kLimitRun_s * kRate_Hz);
  const int n_avg = static_cast<int>(kAverage_s * kRate_Hz);
  double min_q2_elbow = 10.0, u_along = 0.0, reach_virtual = 0.0, reach_real_shifted = 0.0;
  for (int k = 0; k < n; ++k) {
    rig.cycle(Reference{T0}, true);
    min_q2_elbow = std::min(min_q2_elbow, std::fabs(rig.q2()[2]));
    reach_virtual = std::max(reach_virtual, (rig.virtual_pose().p - shoulder).norm());
    reach_real_shifted =
        std::max(reach_real_shifted, (plant::handle_pose(rig.state).p + dp - shoulder).norm());
    if (k >= n - n_avg) {
      u_along += rig.u().head<3>().dot(out) / n_avg;
    }
  }
  std::printf("limit: virtual elbow min %.4f rad, virtual reach %.4f m, real reach + dp %.4f m, "
              "u along the pull %.3f N (hand %.1f N)\n",
              min_q2_elbow, reach_virtual, reach_real_shifted, u_along, kPush_N);
  // The virtual arm reaches full extension, the real arm (shifted by Δp) never beyond its reach,
  // and the master feels the limit: the constraint force balances the pull.
  EXPECT_EQ(rig.flagged_cycles, 0) << "the tool raised fixed-point flags (a supervisor fault)";
  EXPECT_LT(min_q2_elbow, kStretchedElbow_rad);
  EXPECT_LE(reach_real_shifted, reach_virtual + kReachTol_m);
  EXPECT_NEAR(u_along, kPush_N, kLimitForceTol * kPush_N);
}

}  // namespace
}  // namespace haptos::tools::testing
