#include "haptos/viz/telemetry_names.hpp"

#include "haptos/safety/fault_codes.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/tools/wall_tool.hpp"
#include "haptos/viz/tool_scene.hpp"

namespace haptos::viz {
namespace {

using safety::SafetyState;

constexpr std::uint8_t kPhantomJoints = 3;
constexpr std::uint8_t kArmJoints = 6;

}  // namespace

std::string safety_state_name(std::uint8_t safety_state) {
  switch (static_cast<SafetyState>(safety_state)) {
    case SafetyState::kBoot: return "BOOT";
    case SafetyState::kIdle: return "IDLE";
    case SafetyState::kArmed: return "ARMED";
    case SafetyState::kActive: return "ACTIVE";
    case SafetyState::kFault: return "FAULT";
    case SafetyState::kSafeStop: return "SAFE STOP";
  }
  return "state " + std::to_string(safety_state);
}

bool safety_state_is_fault(std::uint8_t safety_state) {
  const auto s = static_cast<SafetyState>(safety_state);
  return s == SafetyState::kFault || s == SafetyState::kSafeStop;
}

bool safety_state_passes_torque(std::uint8_t safety_state) {
  return safety::torque_enabled(static_cast<SafetyState>(safety_state));
}

std::string fault_code_name(std::uint16_t code) {
  if (code > safety::kFaultCodeLast) return "fault " + std::to_string(code);
  return safety::fault_name(static_cast<safety::FaultCode>(code));
}

std::string tool_name(std::uint16_t tool_id) {
  switch (tool_id) {
    case kIdleToolId: return "idle";
    case kGravityToolId: return "gravity";
    case tools::kWallToolId: return "wall";
    default: {
      const std::string name = tool_entry_name(tool_id);
      return name.empty() ? "tool " + std::to_string(tool_id) : name;
    }
  }
}

std::optional<RobotKind> robot_kind_from_name(std::string_view name) {
  if (name == "puma560") return RobotKind::kPuma560;
  if (name == "ur5e") return RobotKind::kUr5e;
  if (name == "phantom10a") return RobotKind::kPhantom10a;
  return std::nullopt;
}

std::string_view robot_file_stem(RobotKind kind) {
  switch (kind) {
    case RobotKind::kPuma560: return "puma560";
    case RobotKind::kUr5e: return "ur5e";
    case RobotKind::kPhantom10a: return "phantom10a";
  }
  return "puma560";
}

std::optional<RobotKind> robot_kind_for_joints(std::uint8_t n_joints) {
  if (n_joints == kPhantomJoints) return RobotKind::kPhantom10a;
  if (n_joints == kArmJoints) return RobotKind::kPuma560;
  return std::nullopt;
}

std::string robot_display_name(std::string_view urdf_robot_name) {
  const std::optional<RobotKind> kind = robot_kind_from_name(urdf_robot_name);
  if (!kind) return std::string(urdf_robot_name);
  switch (*kind) {
    case RobotKind::kPuma560: return "PUMA 560";
    case RobotKind::kUr5e: return "UR5e";
    case RobotKind::kPhantom10a: return "PHANToM 1.0A";
  }
  return std::string(urdf_robot_name);
}

}  // namespace haptos::viz
