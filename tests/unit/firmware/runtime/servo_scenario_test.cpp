// Time-stepped scenarios of the supervisor's normal life through servo_step: boot, arming with
// the torque ramp, dead-man release, torque-rate limiting and saturation, the soft-limit and
// singularity fields, tool selection, parameters, telemetry decimation and events.
#include <gtest/gtest.h>

#include <cstdlib>

#include "haptos/safety/fault_codes.hpp"
#include "servo_rig.hpp"

namespace haptos::runtime::testing {
namespace {

using safety::SafetyState;

constexpr std::int32_t kTool_uNm = 2'000'000;
// One rounding of the Q19 torque (1.9 µN·m LSB) and one of the ramp product: 2 µN·m.
constexpr std::int32_t kTorqueRounding_uNm = 2;
constexpr std::int32_t kRateStep_uNm = 1'000'000;  // 1000 N·m/s at 1 kHz
constexpr std::int32_t kTorqueMax_uNm = 50'000'000;
// Cycles for a 2 N·m field to pass the rate limit (kRateStep_uNm per cycle) after the ramp.
constexpr int kFieldSettleCycles = 5;

TEST(ServoScenario, BootsIntoIdleWithAmpsOff) {
  Rig rig;
  EXPECT_EQ(rig.state(), SafetyState::kBoot);
  EXPECT_TRUE(torque_off(rig.step()));
  EXPECT_EQ(rig.state(), SafetyState::kIdle);
  EXPECT_EQ(rig.cmd.n_joints, kJoints);
  EXPECT_EQ(rig.cmd.sensor_seq, rig.frame.seq);
}

TEST(ServoScenario, ArmingRampsTheToolTorqueInLinearlyThenGoesActive) {
  Rig rig;
  rig.select_tool(kConstantToolId);
  rig.set_param(kParamTorque, kTool_uNm);
  rig.step();
  rig.control(wire::ControlCommand::kArm);
  for (std::uint32_t k = 1; k <= kArmRampCycles; ++k) {
    rig.step();
    EXPECT_EQ(rig.cmd.mode, wire::CommandMode::kTorque);
    EXPECT_EQ(rig.cmd.amp_enable_mask, (1U << kJoints) - 1U);
    EXPECT_EQ(rig.cmd.brake_release_mask, (1U << kJoints) - 1U);
    const std::int64_t expected = std::int64_t{kTool_uNm} * k / kArmRampCycles;
    for (std::size_t j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(rig.cmd.tau_uNm[j], expected, kTorqueRounding_uNm) << "cycle " << k;
    }
    EXPECT_EQ(rig.state(), k < kArmRampCycles ? SafetyState::kArmed : SafetyState::kActive);
  }
  rig.step();
  EXPECT_NEAR(rig.cmd.tau_uNm[0], kTool_uNm, kTorqueRounding_uNm);
}

TEST(ServoScenario, ToolMemoryPersistsUntilReselectionAndTorqueOnFollowsTheSupervisor) {
  Rig rig;
  rig.select_tool(kConstantToolId);
  rig.step();
  rig.step();
  EXPECT_EQ(rig.data.tool.words[kWordCycles], 2);
  EXPECT_EQ(rig.data.tool.words[kWordTorqueOn], 0);  // idle: the torque is discarded
  rig.control(wire::ControlCommand::kArm);
  rig.step();  // the arm request is handled in this cycle; the tool ran before it
  rig.step();
  EXPECT_EQ(rig.state(), SafetyState::kArmed);
  EXPECT_EQ(rig.data.tool.words[kWordTorqueOn], 1);
  EXPECT_EQ(rig.data.tool.words[kWordCycles], 4);
  rig.control(wire::ControlCommand::kDisarm);
  rig.step();
  rig.step();
  EXPECT_EQ(rig.data.tool.words[kWordTorqueOn], 0);
  rig.select_tool(kConstantToolId);  // re-selection zeroes the memory
  rig.step();
  EXPECT_EQ(rig.data.tool.words[kWordCycles], 1);
}

TEST(ServoScenario, ArmIsRefusedWithoutTheDeadman) {
  Rig rig;
  rig.deadman = false;
  rig.step();
  rig.control(wire::ControlCommand::kArm);
  EXPECT_TRUE(torque_off(rig.step()));
  EXPECT_EQ(rig.state(), SafetyState::kIdle);
}

TEST(ServoScenario, DeadmanReleaseZeroesTheTorqueInTheSameCycle) {
  Rig rig;
  rig.select_tool(kConstantToolId);
  rig.set_param(kParamTorque, kTool_uNm);
  rig.arm_to_active();
  ASSERT_FALSE(torque_off(rig.step()));
  rig.events();
  rig.deadman = false;
  EXPECT_TRUE(torque_off(rig.step()));
  EXPECT_EQ(rig.state(), SafetyState::kIdle);
  bool reported = false;
  for (const wire::EventFrame& e : rig.events()) {
    reported = reported ||
               e.code == static_cast<std::uint16_t>(safety::InfoCode::kDeadmanReleased);
  }
  EXPECT_TRUE(reported);
  // Holding it again does not bring the torque back: arming is explicit.
  rig.deadman = true;
  EXPECT_TRUE(torque_off(rig.step()));
}

TEST(ServoScenario, TorqueStepsAreRateLimitedAndSaturated) {
  Rig rig;
  rig.select_tool(kConstantToolId);
  rig.arm_to_active();
  // A step to 80 N·m: rises by 1 N·m per cycle and stops at 50 N·m.
  rig.set_param(kParamTorque, 80'000'000);
  std::int32_t last = rig.cmd.tau_uNm[0];
  for (int k = 0; k < 60; ++k) {
    rig.step();
    const std::int32_t tau = rig.cmd.tau_uNm[0];
    EXPECT_LE(tau - last, kRateStep_uNm + kTorqueRounding_uNm);
    EXPECT_LE(tau, kTorqueMax_uNm);
    last = tau;
  }
  EXPECT_NEAR(last, kTorqueMax_uNm, kTorqueRounding_uNm);
  // And down: a step to -80 N·m falls at the same rate and saturates at -50 N·m.
  rig.set_param(kParamTorque, -80'000'000);
  rig.step();
  EXPECT_NEAR(rig.cmd.tau_uNm[0], kTorqueMax_uNm - kRateStep_uNm, kTorqueRounding_uNm);
  for (int k = 0; k < 120; ++k) {
    rig.step();
  }
  EXPECT_NEAR(rig.cmd.tau_uNm[0], -kTorqueMax_uNm, kTorqueRounding_uNm);
}

TEST(ServoScenario, SoftLimitFieldPushesBackIntoTheRange) {
  Rig rig;  // idle tool: any torque is the supervisor's field
  rig.q_rad[0] = kSoftLimit_rad + 0.1;
  rig.q_rad[1] = -kSoftLimit_rad - 0.1;
  rig.arm_to_active();
  for (int k = 0; k < 10; ++k) {
    rig.step();  // q at rest: the damper sees no speed
  }
  // k * 0.1 rad = 5 N·m, less the encoder's resolution (1e-4 rad: 5 mN·m).
  const double expected_uNm = kSoftStiffness_Nm_per_rad * 0.1 * 1e6;
  constexpr double kEncoderTorque_uNm = kSoftStiffness_Nm_per_rad * 1.1e-4 * 1e6;
  EXPECT_NEAR(rig.cmd.tau_uNm[0], -expected_uNm, kEncoderTorque_uNm);
  EXPECT_NEAR(rig.cmd.tau_uNm[1], expected_uNm, kEncoderTorque_uNm);
  EXPECT_EQ(rig.cmd.tau_uNm[2], 0);
}

TEST(ServoScenario, SingularityFieldPushesTheWristAway) {
  Rig rig;
  rig.q_rad[kWristJoint] = 0.1;  // inside the soft margin, outside the hard one
  rig.arm_to_active();
  rig.step();
  const double expected_uNm = kSingularityGain_Nm_per_rad * (kSingularitySoft_rad - 0.1) * 1e6;
  EXPECT_NEAR(rig.cmd.tau_uNm[kWristJoint], expected_uNm,
              kSingularityGain_Nm_per_rad * 1.1e-4 * 1e6);
  EXPECT_EQ(rig.state(), SafetyState::kActive);
}

TEST(ServoScenario, ToolsChangeOnlyWithTorqueOffAndParamsAreRangeChecked) {
  Rig rig;
  rig.arm_to_active();
  rig.select_tool(kConstantToolId);
  EXPECT_EQ(active_tool(rig.model, rig.data)->id, kIdleToolId);
  rig.deadman = false;
  rig.step();
  rig.select_tool(kConstantToolId);
  EXPECT_EQ(active_tool(rig.model, rig.data)->id, kConstantToolId);
  rig.select_tool(99);
  EXPECT_EQ(active_tool(rig.model, rig.data)->id, kConstantToolId);
  rig.set_param(kParamTorque, kParamTorqueMax_uNm + 1);
  EXPECT_EQ(rig.data.tool.params[0], 0);
  rig.set_param(kParamTorque, 1234);
  EXPECT_EQ(rig.data.tool.params[0], 1234);
  int rejected = 0;
  for (const wire::EventFrame& e : rig.events()) {
    rejected += e.code == static_cast<std::uint16_t>(RuntimeEvent::kToolRejected) ||
                e.code == static_cast<std::uint16_t>(RuntimeEvent::kParamRejected);
  }
  EXPECT_EQ(rejected, 3);
}

TEST(ServoScenario, TelemetryComesAtTheDecimationAndCarriesTheCommand) {
  Rig rig;
  constexpr std::uint32_t kDecimation = 10;
  rig.model.telemetry_decimation = kDecimation;
  rig.select_tool(kConstantToolId);
  rig.set_param(kParamTorque, kTool_uNm);
  std::vector<std::uint64_t> cycles;
  for (int k = 0; k < 50; ++k) {
    rig.step();
    wire::TelemetryFrame t;
    if (take_telemetry(rig.data, t)) {
      cycles.push_back(t.cycle);
      EXPECT_EQ(t.tau_cmd_uNm, rig.cmd.tau_uNm);
      EXPECT_EQ(t.tool_id, kConstantToolId);
      EXPECT_EQ(t.safety_state, static_cast<std::uint8_t>(rig.state()));
      EXPECT_TRUE(wire::fields_valid(t));
    }
  }
  EXPECT_EQ(cycles, (std::vector<std::uint64_t>{0, 10, 20, 30, 40}));
}

TEST(ServoScenario, PingIsAnswered) {
  Rig rig;
  wire::ControlFrame c;
  c.command = wire::ControlCommand::kPing;
  c.ping_token = 0xC0FFEE;
  handle_control(rig.model, rig.data, c);
  const auto events = rig.events();
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].code, static_cast<std::uint16_t>(safety::InfoCode::kPing));
  EXPECT_EQ(events[0].values[0], 0xC0FFEE);
}

TEST(ServoScenario, SafeStopCutsTorqueAndNeedsAReset) {
  Rig rig;
  rig.select_tool(kConstantToolId);
  rig.set_param(kParamTorque, kTool_uNm);
  rig.arm_to_active();
  rig.control(wire::ControlCommand::kSafeStop);
  EXPECT_TRUE(torque_off(rig.step()));
  EXPECT_EQ(rig.state(), SafetyState::kSafeStop);
  rig.control(wire::ControlCommand::kArm);
  EXPECT_TRUE(torque_off(rig.step()));
  rig.deadman = false;
  rig.control(wire::ControlCommand::kResetFaults, ~0U);
  rig.step();
  EXPECT_EQ(rig.state(), SafetyState::kIdle);
}

// servo_step hands the tool the supervisor's field of this cycle (ToolInput::tau_field_Nm), and
// the supervisor adds it once: with the tool commanding nothing, the wrist's command is that
// field, 20 N·m/rad x (0.2 - 0.1) rad = 2 N·m pushing q5 away from 0.
TEST(ServoScenario, TheToolIsToldTheFieldTheSupervisorAddsOnce) {
  Rig rig;
  rig.q_rad[kWristJoint] = 0.1;  // inside the wrist field's soft band, outside its hard one
  rig.select_tool(kConstantToolId);
  rig.arm_to_active();
  for (int k = 0; k < kFieldSettleCycles; ++k) {
    rig.step();  // past the rate limit's climb
  }
  const wire::CommandFrame& cmd = rig.step();
  const std::int32_t told_uNm = rig.data.tool.words[kWordWristField];
  constexpr double kField_Nm = kSingularityGain_Nm_per_rad * (kSingularitySoft_rad - 0.1);
  // q5 arrives as whole encoder counts: one count of q5 times the field's gain.
  const double tol_Nm = kSingularityGain_Nm_per_rad * count_rad(kWristJoint);
  EXPECT_NEAR(told_uNm * 1e-6, kField_Nm, tol_Nm);
  EXPECT_EQ(cmd.tau_uNm[kWristJoint], told_uNm);
}

}  // namespace
}  // namespace haptos::runtime::testing
