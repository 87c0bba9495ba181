#include "haptos/selftest/servo_check.hpp"

#include "haptos/app/servo_config.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::selftest {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000;
constexpr std::uint64_t kStart_ns = kNsPerS;  // board time of the first frame

// The model and data are large (the robot's scratch, the event log): static, not on the stack.
runtime::ServoModel g_model;
runtime::ServoData g_data;

wire::SensorFrame frame(std::uint32_t cycle) {
  wire::SensorFrame f;
  f.seq = cycle + 1U;
  f.t_ns = kStart_ns + std::uint64_t{cycle} * (kNsPerS / kServoCheckRate_Hz);
  f.n_joints = static_cast<std::uint8_t>(kServoCheckJoints);
  f.valid = wire::kSensorValidPosition;
  f.din = wire::kDinDeadmanHeld;
  f.watchdog = wire::BoardWatchdog::kArmed;
  f.ft_status = wire::FtStatus::kOk;
  for (std::size_t j = 0; j < kServoCheckJoints; ++j) {
    f.q_urad[j] = kServoCheckPose_urad[j];
  }
  return f;
}

std::uint32_t magnitude(std::int64_t v) {
  return static_cast<std::uint32_t>(v < 0 ? -v : v);
}

CheckResult run_puma_gravity() {
  CheckResult result;
  result.name = "servo.puma560.gravity";
  result.bound_lsb = kServoCheckBound_uNm;
  const app::AppOptions options{app::RobotId::kPuma560, kServoCheckRate_Hz, 1,
                                tools::kGravityToolId};
  if (!app::build_servo_model(options, g_model)) {
    return result;
  }
  runtime::servo_init(g_model, g_data);
  wire::ControlFrame arm;
  arm.command = wire::ControlCommand::kArm;

  ErrorTracker tracker;
  std::uint32_t compared = 0;
  std::uint32_t elapsed = 0;
  wire::CommandFrame cmd;
  for (std::uint32_t cycle = 0; cycle < kServoCheckCycles; ++cycle) {
    const wire::SensorFrame f = frame(cycle);
    const std::uint32_t start = platform_cycles();
    runtime::servo_step(g_model, g_data, f, cmd);
    elapsed += platform_cycles() - start;
    if (cycle == 0U) {
      runtime::handle_control(g_model, g_data, arm);
    }
    if (cycle < kServoCheckCompareFrom) {
      continue;
    }
    const bool healthy = g_data.supervisor.state == safety::SafetyState::kActive &&
                         g_data.supervisor.latched.bits == 0U;
    if (!healthy) {
      ++tracker.status_mismatches;
    }
    for (std::size_t j = 0; j < kServoCheckJoints; ++j) {
      const std::uint32_t err =
          magnitude(std::int64_t{cmd.tau_uNm[j]} - kServoCheckExpected_uNm[j]);
      if (err > tracker.max_error_lsb) {
        tracker.max_error_lsb = err;
        tracker.worst_vector = compared;
      }
      ++compared;
    }
  }
  result.vectors = compared;
  result.max_error_lsb = tracker.max_error_lsb;
  result.worst_vector = tracker.worst_vector;
  result.status_mismatches = tracker.status_mismatches;
  result.cycles_per_call = elapsed / kServoCheckCycles;
  result.passed = compared > 0U && tracker.max_error_lsb <= kServoCheckBound_uNm &&
                  tracker.status_mismatches == 0U;
  return result;
}

}  // namespace

CheckResult run_servo_check(std::size_t index) noexcept {
  if (index == 0U) {
    return run_puma_gravity();
  }
  return CheckResult{};
}

}  // namespace haptos::selftest
