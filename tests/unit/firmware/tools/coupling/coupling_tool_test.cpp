// The coupling tool's firmware-side properties that need no double twin (they run on every
// platform): its parameter table, the substep count, the anchoring (e = 0 and u = 0 at rest with
// no hand: the command is the gravity compensation alone), the virtual wall's push-only law, the
// joint stops, and that the memory block is all it keeps.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"

namespace haptos::tools {
namespace {

constexpr std::uint32_t kRate_Hz = 500;
// A UR5e working pose (tool down, elbow bent 1.4 rad, wrist 2 at -45°).
constexpr double kPose_rad[6] = {0.0, -1.9, 1.4, -1.07, -0.785, 0.0};
// The rest cycle's u: the rounding of Â, b̂ and the solve (Q16 in, Q12 out) stays below 1 mN.
constexpr std::int32_t kRestForce_mN = 1;
// Gravity torque rounding: one QTorque LSB per term, far below 1e-4 N·m.
constexpr double kGravityTol_Nm = 1e-4;

struct UrState {
  runtime::EstimatorData est{};
  robot::RobotData rd{};
  std::unique_ptr<runtime::ToolState> tool = std::make_unique<runtime::ToolState>();
  const robot::RobotModel& m = robot::models::kUr5e;

  explicit UrState(double q3_offset_rad = 0.0) {
    runtime::reset_tool_state(kCouplingTool, *tool);
    for (std::size_t j = 0; j < 6; ++j) {
      est.q_rad[j] = robot::QJointPos::from_double(kPose_rad[j] + (j == 2 ? q3_offset_rad : 0.0));
      rd.q[j] = est.q_rad[j];
    }
    robot::forward_kinematics(m, rd);
    robot::jacobians(m, rd);
    robot::gravity_torque(m, rd);
  }
  runtime::JointArray<runtime::QTorque> step(bool torque_on) {
    runtime::ToolInput in;
    in.state = &est;
    in.ft_status = wire::FtStatus::kOk;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = torque_on;
    runtime::JointArray<runtime::QTorque> tau{};
    coupling_tool_step(in, *tool, tau);
    return tau;
  }
};

TEST(CouplingTool, TableAndDefaults) {
  EXPECT_EQ(kCouplingTool.id, 7);
  runtime::ToolState s;
  runtime::reset_tool_state(kCouplingTool, s);
  EXPECT_EQ(s.params[kCouplingMassScaleAt], 250);              // §5.3
  EXPECT_EQ(s.params[kCouplingKpAt], 110870);                  // §5.5
  EXPECT_EQ(s.params[kCouplingKdAt + 5], 16850);
  EXPECT_EQ(s.params[kCouplingWallAt], 6000);                  // §4.4
  for (std::size_t i = 0; i < kCouplingParams; ++i) {
    for (std::size_t k = i + 1; k < kCouplingParams; ++k) {
      EXPECT_NE(kCouplingToolParams[i].id, kCouplingToolParams[k].id);
    }
  }
  const coupling::CouplingGains g = coupling_gains(s.params);
  EXPECT_NEAR(g.kp_per_s2[3].to_double(), 110.87, 1e-4);
  EXPECT_NEAR(g.kd_per_s[0].to_double(), 16.85, 1e-4);
}

TEST(CouplingTool, SubstepsOfOneMillisecond) {
  EXPECT_EQ(coupling::virtual_substeps(500), 2U);  // the UR5e: two 1 ms steps (§5.3)
  EXPECT_EQ(coupling::virtual_substeps(1000), 1U);
  EXPECT_EQ(coupling::virtual_substeps(4000), 1U);
  EXPECT_EQ(coupling::virtual_substeps(250), 4U);
  EXPECT_EQ(coupling::virtual_substeps(1), coupling::kMaxVirtualSubsteps);
}

TEST(CouplingTool, AnchoredAtRestCommandsGravityOnly) {
  for (double offset : {0.0, -0.3}) {
    UrState s;
    s.tool->params[kCouplingElbowAt] = static_cast<std::int32_t>(offset * 1000.0);
    static_cast<void>(s.step(false));
    const auto tau = s.step(true);
    for (std::size_t r = 0; r < 6; ++r) {
      EXPECT_EQ(s.tool->words[kCouplingStateEp_um + r], 0) << r;  // e = 0 after anchoring (eq. 3.2)
    }
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_LE(std::abs(s.tool->words[kCouplingStateForce_mN + r]), kRestForce_mN);
    }
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(tau[j].to_double(), s.rd.tau_gravity_Nm[j].to_double(), kGravityTol_Nm) << j;
    }
    // The virtual arm sits at the real one's angles plus the elbow offset.
    EXPECT_NEAR(s.tool->words[kCouplingStateQ2_urad + 2] * 1e-6, kPose_rad[2] + offset, 1e-6);
  }
}

TEST(CouplingTool, WallPushesOnlyAndStopsPushBack) {
  robot::RobotData arm{};
  const robot::RobotModel& m = robot::models::kUr5e;
  coupling::VirtualArmConfig cfg;
  cfg.rate_Hz = kRate_Hz;
  // Base turned by π: the tool at x = +0.34 m, in front of the wall at 0.45 m.
  const double q[6] = {3.14159265358979, -1.9, 1.4, -1.07, -0.785, 0.0};
  for (std::size_t j = 0; j < 6; ++j) {
    arm.q[j] = robot::QJointPos::from_double(q[j]);
  }
  coupling::VirtualContact c;
  coupling::virtual_arm_prepare(m, cfg, arm, false, c);
  EXPECT_EQ(c.penetration_m.raw, 0);
  EXPECT_EQ(c.h_wall[0].raw, 0);
  // The shoulder lifted to -1.2 rad: the tool at x = 0.569 m, 0.119 m into the wall.
  arm.q[1] = robot::QJointPos::from_double(-1.2);
  coupling::virtual_arm_prepare(m, cfg, arm, false, c);
  ASSERT_GT(c.penetration_m.raw, 0);
  // k min(δ, 0.1 m) at rest (the law's input is capped at 0.1 m), along -x.
  const double depth = c.penetration_m.to_double() < 0.1 ? c.penetration_m.to_double() : 0.1;
  EXPECT_NEAR(c.h_wall[0].to_double(), -6000.0 * depth, 1e-3);
  EXPECT_EQ(c.h_wall[1].raw, 0);
  // A joint beyond its limit: pushed back, never pulled.
  arm.q[2] = m.joints[2].q_max + robot::QJointPos::from_double(0.01);
  arm.qd[2] = robot::QJointVel::from_double(1.0);
  coupling::virtual_arm_prepare(m, cfg, arm, false, c);
  EXPECT_TRUE(c.at_stop);
  EXPECT_LT(c.tau_stop[2].raw, 0);
  arm.qd[2] = robot::QJointVel::from_double(-10.0);  // leaving fast: the damper would pull; it does not
  coupling::virtual_arm_prepare(m, cfg, arm, false, c);
  EXPECT_EQ(c.tau_stop[2].raw, 0);
}

}  // namespace
}  // namespace haptos::tools
