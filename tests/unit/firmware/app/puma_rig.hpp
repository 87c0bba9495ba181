// A PUMA 560 driven through servo_step with the firmware's own servo model (servo_config) at
// 1 kHz: each cycle the rig sends the joint angles it holds as the TRC board does (q_urad,
// kSensorValidPosition, dead-man held), steps the servo and keeps the command. Moves are smooth
// (a fixed speed per joint, well inside the velocity and encoder-step limits), so a scenario
// trips only the check it is about.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>

#include "haptos/app/servo_config.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/safety/fault_codes.hpp"

namespace haptos::app::testing {

inline constexpr std::size_t kJoints = 6;
inline constexpr std::uint32_t kRate_Hz = 1000;
inline constexpr std::uint64_t kPeriod_ns = 1'000'000;
// The servo check's pose (firmware/selftest servo_check.hpp): inside every limit, away from the
// singularities, the tool at (0.84, 0.01, 0.96) m.
inline constexpr std::array<double, kJoints> kHomePose_rad = {0.2, 0.9, -2.7, 0.1, 0.7, 0.1};
// 0.5 rad/s: below the PUMA's 1.2 rad/s velocity limit, 0.5 mrad a cycle below its 4.8 mrad
// encoder-step limit.
inline constexpr double kMoveSpeed_rad_per_s = 0.5;
inline constexpr std::uint32_t kArmCycles = 600;  // the 0.5 s ramp and some

struct PumaRig {
  runtime::ServoModel model{};
  std::unique_ptr<runtime::ServoData> data = std::make_unique<runtime::ServoData>();
  std::array<double, kJoints> q_rad = kHomePose_rad;
  wire::CommandFrame cmd{};
  std::uint32_t seq = 0;
  std::uint64_t t_ns = 1'000'000'000;

  explicit PumaRig(std::uint16_t tool_id) {
    const AppOptions options{RobotId::kPuma560, kRate_Hz, 1, tool_id};
    EXPECT_TRUE(build_servo_model(options, model));
    runtime::servo_init(model, *data);
  }

  wire::SensorFrame frame() const {
    wire::SensorFrame f;
    f.seq = seq;
    f.t_ns = t_ns;
    f.n_joints = kJoints;
    f.valid = wire::kSensorValidPosition;
    f.din = wire::kDinDeadmanHeld;
    f.watchdog = wire::BoardWatchdog::kArmed;
    f.ft_status = wire::FtStatus::kOk;
    for (std::size_t j = 0; j < kJoints; ++j) {
      f.q_urad[j] = static_cast<std::int32_t>(std::lround(q_rad[j] * 1e6));
    }
    return f;
  }

  void step() {
    ++seq;
    t_ns += kPeriod_ns;
    runtime::servo_step(model, *data, frame(), cmd);
  }

  void control(wire::ControlCommand command) {
    wire::ControlFrame c;
    c.command = command;
    runtime::handle_control(model, *data, c);
  }

  // Boot, arm, and run through the ramp at the current pose.
  void arm() {
    step();
    control(wire::ControlCommand::kArm);
    for (std::uint32_t k = 0; k < kArmCycles; ++k) {
      step();
    }
    ASSERT_EQ(data->supervisor.state, safety::SafetyState::kActive);
  }

  // One cycle's move of joint j toward `target` at kMoveSpeed; true while not there yet.
  bool move_step(std::size_t j, double target) {
    const double step_rad = kMoveSpeed_rad_per_s / kRate_Hz;
    const double d = target - q_rad[j];
    q_rad[j] += std::fabs(d) < step_rad ? d : std::copysign(step_rad, d);
    step();
    return q_rad[j] != target;
  }

  [[nodiscard]] double tau_Nm(std::size_t j) const { return cmd.tau_uNm[j] * 1e-6; }
  [[nodiscard]] bool faulted() const {
    return data->supervisor.state == safety::SafetyState::kFault;
  }

  // The fault cycle's command: zero torque and amps off on every joint.
  void expect_zero_command() const {
    EXPECT_EQ(cmd.mode, wire::CommandMode::kZeroTorque);
    EXPECT_EQ(cmd.amp_enable_mask, 0U);
    for (std::size_t j = 0; j < kJoints; ++j) {
      EXPECT_EQ(cmd.tau_uNm[j], 0) << "joint " << j;
    }
  }

  // The first logged record of `code`; its values (or none when it was not logged).
  [[nodiscard]] bool find_event(safety::FaultCode code, safety::EventRecord& out) {
    safety::EventRecord r;
    bool found = false;
    while (safety::pop_event(data->supervisor.log, r)) {
      if (!found && r.code == static_cast<std::uint16_t>(code)) {
        out = r;
        found = true;
      }
    }
    return found;
  }
};

}  // namespace haptos::app::testing
