// A 6-joint PUMA-like servo model at 1 kHz and a scripted board for time-stepped scenarios
// through servo_step: each cycle the rig makes a SensorFrame from the joint angles it holds
// (through the encoder quantisation), steps the servo and keeps the command.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "haptos/runtime/idle_tool.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::runtime::testing {

inline constexpr std::uint32_t kPeriod_ns = 1'000'000;  // 1 kHz
inline constexpr std::uint32_t kRate_Hz = 1'000;
inline constexpr std::size_t kJoints = 6;
// PUMA 560: 250- and 200-line encoders x4 (ref trc.md), Corke's gear ratios (ref trc.md, RTB).
inline constexpr double kCountsPerMotorRev[kJoints] = {1000, 1000, 1000, 1000, 1000, 500};
inline constexpr double kGear[kJoints] = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686};
inline constexpr std::size_t kWristJoint = 4;  // q5

// Limits of the scenarios (round numbers in the range of a PUMA; the checks, not the values, are
// under test).
inline constexpr double kSoftLimit_rad = 2.5;
inline constexpr double kHardLimit_rad = 2.8;
inline constexpr double kSoftStiffness_Nm_per_rad = 50.0;
inline constexpr double kSoftDamping_Nm_s_per_rad = 2.0;
inline constexpr double kSpeedMax_rad_per_s = 4.0;
inline constexpr double kTorqueMax_Nm = 50.0;
inline constexpr double kTorqueRateMax_Nm_per_s = 1000.0;  // 1 N·m per cycle
inline constexpr double kEncoderStepMax_rad = 0.02;          // 20 rad/s for one cycle
inline constexpr std::uint32_t kJitterMax_ns = 200'000;
inline constexpr std::uint32_t kComputeMax_ns = 800'000;
inline constexpr std::uint32_t kStaleMax = 2;
inline constexpr std::uint32_t kLostMax = 1;
inline constexpr std::uint32_t kArmRamp_ns = 100'000'000;  // 100 cycles
inline constexpr std::uint32_t kArmRampCycles = kArmRamp_ns / kPeriod_ns;
inline constexpr double kSingularitySoft_rad = 0.2;
inline constexpr double kSingularityHard_rad = 0.05;
inline constexpr double kSingularityGain_Nm_per_rad = 20.0;
inline constexpr std::uint32_t kVelocityCutoff_mHz = 20'000;  // 20 Hz
inline constexpr std::uint32_t kFtTau_ns = 10'000'000;        // 10 ms

// Test tools: a constant torque on every joint, and one whose arithmetic overflows.
inline constexpr std::uint16_t kConstantToolId = 2;
inline constexpr std::uint16_t kParamTorque = 1;  // µN·m on every joint
inline constexpr std::uint16_t kParamOverflow = 2;  // non-zero: the tool's sum saturates
inline constexpr std::int32_t kParamTorqueMax_uNm = 100'000'000;

// The constant tool's private state (tool_memory) and its telemetry words.
struct ConstantToolMemory {
  std::uint32_t cycles_since_selected = 0;
};
inline constexpr std::size_t kWordCycles = 0;    // cycles stepped since the tool was selected
inline constexpr std::size_t kWordTorqueOn = 1;  // ToolInput::torque_on of this cycle
inline constexpr std::size_t kWordWristField = 2;  // ToolInput::tau_field_Nm of the wrist, µN·m

void constant_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept;

inline constexpr ToolParam kConstantToolParams[] = {
    {kParamTorque, "torque", wire::WireUnit::uNm, -kParamTorqueMax_uNm, kParamTorqueMax_uNm, 0},
    {kParamOverflow, "overflow", wire::WireUnit::none, 0, 1, 0},
};
inline constexpr ToolEntry kTestTools[] = {
    kIdleTool,
    {kConstantToolId, "constant", &constant_tool_step, kConstantToolParams, 2},
};

ServoModel make_model();

// One encoder count of joint j, rad.
double count_rad(std::size_t j);

struct Rig {
  ServoModel model = make_model();
  ServoData data{};
  wire::SensorFrame frame{};
  wire::CommandFrame cmd{};
  std::vector<double> q_rad = std::vector<double>(kJoints, 0.0);
  std::uint64_t t_ns = 1'000'000'000;
  std::uint32_t seq = 0;
  std::uint64_t cycle = 0;  // cycle index of the next step
  bool deadman = true;

  Rig();
  // The frame of the next cycle from q_rad and the switches (seq and time advance).
  void make_frame();
  // make_frame(), then `edit` may change it, then one servo step.
  template <class Edit>
  const wire::CommandFrame& step_with(Edit edit) {
    make_frame();
    edit(frame);
    return step_frame();
  }
  const wire::CommandFrame& step();
  // servo_step on `frame` as it is.
  const wire::CommandFrame& step_frame();
  void control(wire::ControlCommand command, std::uint32_t fault_mask = 0);
  void select_tool(std::uint16_t id);
  void set_param(std::uint16_t id, std::int32_t value);
  // Arm and run the ramp until the supervisor is active.
  void arm_to_active();
  std::vector<wire::EventFrame> events();
  safety::SafetyState state() const { return data.supervisor.state; }
};

bool torque_off(const wire::CommandFrame& cmd);

}  // namespace haptos::runtime::testing
