// The servo model per robot: everything servo_step needs for one robot at one rate — the
// generated robot model, the tool table, the supervisor's limits, the singularity measures and
// the estimator's filter constants — from a few options (the firmware process's flags, the
// self-test image's fixed choice). All limits are derived here from the robot's generated model
// (URDF joint and velocity limits, drive torque limits) and stated constants; nothing is parsed.
#pragma once

#include <cstdint>

#include "haptos/runtime/servo.hpp"
#include "haptos/runtime/tool.hpp"

namespace haptos::app {

enum class RobotId : std::uint8_t { kPuma560, kUr5e, kPhantom10a };

struct AppOptions {
  RobotId robot = RobotId::kPuma560;
  std::uint32_t rate_Hz = 1000;
  std::uint32_t telemetry_decimation = 1;
  std::uint16_t tool_id = 1;
};

// The servo rates the firmware runs (the brief's --rate range): the limits below scale with them.
inline constexpr std::uint32_t kRateMin_Hz = 1000;
inline constexpr std::uint32_t kRateMax_Hz = 4000;
// The UR5e's controller sends one RTDE package every 2 ms and owns the clock (issue 8): its servo
// model also runs at that 500 Hz, one cycle per package.
inline constexpr std::uint32_t kUr5eRateMin_Hz = 500;
[[nodiscard]] constexpr std::uint32_t rate_min_Hz(RobotId robot) noexcept {
  return robot == RobotId::kUr5e ? kUr5eRateMin_Hz : kRateMin_Hz;
}

// Fills `model` (pointing at static tables: tools, robot model, limits for that robot and rate).
// False, leaving `model` unspecified, for a rate outside [rate_min_Hz(robot), kRateMax_Hz], a telemetry
// decimation of 0, or a tool id the table does not have.
[[nodiscard]] bool build_servo_model(const AppOptions& options, runtime::ServoModel& model) noexcept;

// The firmware's tools: idle (1), gravity (2), wall (3).
[[nodiscard]] const runtime::ToolTable& tool_table() noexcept;

}  // namespace haptos::app
