// Names the overlay and the plots print for the firmware's telemetry codes: the supervisor's
// state (firmware/safety supervisor.hpp), its fault codes (fault_codes.hpp), the tools (the
// servo_config.hpp table: idle 1, gravity 2, wall 3) and the robots by joint count.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace haptos::viz {

// "BOOT", "IDLE", "ARMED", "ACTIVE", "FAULT", "SAFE STOP"; "state N" for a code this build
// does not know (a newer firmware), never a failure.
std::string safety_state_name(std::uint8_t safety_state);
// True for the states in which the supervisor has cut the torque for a fault (FAULT, SAFE STOP).
bool safety_state_is_fault(std::uint8_t safety_state);
// True while the supervisor passes the tool's torque (ARMED, ACTIVE).
bool safety_state_passes_torque(std::uint8_t safety_state);
// "none", "F/T force overload", ...; "fault N" for an unknown code.
std::string fault_code_name(std::uint16_t code);
// "idle", "gravity", "wall" and the other tools' table names ("torus", "shift", ...; the
// firmware's CLI names); "tool N" for another id.
std::string tool_name(std::uint16_t tool_id);

// The robots of shared/models, by their file stem.
enum class RobotKind : std::uint8_t { kPuma560, kUr5e, kPhantom10a };
std::optional<RobotKind> robot_kind_from_name(std::string_view name);
std::string_view robot_file_stem(RobotKind kind);  // "puma560", "ur5e", "phantom10a"
// A robot for a telemetry stream that names none: 3 joints → the PHANToM, 6 → the PUMA 560 (the
// project's first rig; a UR5e stream needs --robot ur5e); nothing for other counts.
std::optional<RobotKind> robot_kind_for_joints(std::uint8_t n_joints);
// How a figure names the robot: "PUMA 560", "UR5e", "PHANToM 1.0A"; the URDF name otherwise.
std::string robot_display_name(std::string_view urdf_robot_name);

}  // namespace haptos::viz
