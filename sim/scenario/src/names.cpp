// Name tables of the scenario schema. Fault codes come from the firmware's own enum so that a
// renumbering there cannot leave the scenario files meaning something else.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "haptos/app/servo_config.hpp"
#include "haptos/safety/fault_codes.hpp"
#include "haptos/scenario/parse.hpp"

namespace haptos::scenario {
namespace {

using safety::FaultCode;

constexpr std::array<std::pair<FaultKind, const char*>, kFaultKinds> kFaultKindNames{{
    {FaultKind::kLostFrames, "lost_frames"},
    {FaultKind::kLateFrame, "late_frame"},
    {FaultKind::kCorruptFrame, "corrupt_frame"},
    {FaultKind::kEncoderGlitch, "encoder_glitch"},
    {FaultKind::kFtSpike, "ft_spike"},
    {FaultKind::kFtOverload, "ft_overload"},
    {FaultKind::kDeadmanRelease, "deadman_release"},
    {FaultKind::kFirmwareStall, "firmware_stall"},
    {FaultKind::kAmpFault, "amp_fault"},
}};

constexpr std::array<std::pair<ControlKind, const char*>, 7> kControlNames{{
    {ControlKind::kArm, "arm"},
    {ControlKind::kDisarm, "disarm"},
    {ControlKind::kReset, "reset"},
    {ControlKind::kSelectTool, "select_tool"},
    {ControlKind::kSetParam, "set_param"},
    {ControlKind::kSafeStop, "safe_stop"},
    {ControlKind::kPing, "ping"},
}};

constexpr std::array<std::pair<FaultCode, const char*>, safety::kFaultCodeLast> kFaultCodeNames{{
    {FaultCode::kConfigMismatch, "config_mismatch"},
    {FaultCode::kCycleJitter, "cycle_jitter"},
    {FaultCode::kCycleOverrun, "cycle_overrun"},
    {FaultCode::kCommWatchdog, "comm_watchdog"},
    {FaultCode::kSequenceGap, "sequence_gap"},
    {FaultCode::kFtOverloadForce, "ft_overload_force"},
    {FaultCode::kFtOverloadTorque, "ft_overload_torque"},
    {FaultCode::kFtSensorFault, "ft_sensor_fault"},
    {FaultCode::kJointHardLimit, "joint_hard_limit"},
    {FaultCode::kJointVelocity, "joint_velocity"},
    {FaultCode::kSingularity, "singularity"},
    {FaultCode::kWorkspace, "workspace"},
    {FaultCode::kEncoderJump, "encoder_jump"},
    {FaultCode::kFxOverflow, "fx_overflow"},
    {FaultCode::kBoardFault, "board_fault"},
    {FaultCode::kBoardWatchdog, "board_watchdog"},
    {FaultCode::kEstop, "estop"},
    {FaultCode::kDeviceOverload, "device_overload"},
}};


template <class Table>
const char* name_of(const Table& table, decltype(table[0].first) key) noexcept {
  for (const auto& [k, name] : table) {
    if (k == key) {
      return name;
    }
  }
  return "?";
}

template <class Table>
auto key_of(const Table& table, std::string_view name) noexcept
    -> std::optional<std::remove_cvref_t<decltype(table[0].first)>> {
  for (const auto& [k, n] : table) {
    if (name == n) {
      return k;
    }
  }
  return std::nullopt;
}

}  // namespace

const char* fault_kind_name(FaultKind kind) noexcept { return name_of(kFaultKindNames, kind); }
std::optional<FaultKind> fault_kind_from_name(std::string_view name) noexcept {
  return key_of(kFaultKindNames, name);
}
const char* control_name(ControlKind kind) noexcept { return name_of(kControlNames, kind); }
std::optional<ControlKind> control_from_name(std::string_view name) noexcept {
  return key_of(kControlNames, name);
}

std::optional<std::uint16_t> fault_code_from_name(std::string_view name) noexcept {
  const auto code = key_of(kFaultCodeNames, name);
  if (!code) {
    return std::nullopt;
  }
  return static_cast<std::uint16_t>(*code);
}

const char* fault_code_name(std::uint16_t code) noexcept {
  if (code == 0) {
    return "none";
  }
  return name_of(kFaultCodeNames, static_cast<FaultCode>(code));
}

// The firmware's own tool table (servo_config.hpp): one list of names and ids for both.
std::string tool_names() {
  const runtime::ToolTable& tools = app::tool_table();
  std::string out;
  for (std::size_t i = 0; i < tools.count; ++i) {
    out += (i == 0 ? "" : ", ") + std::string(tools.entries[i].name);
  }
  return out;
}

std::optional<std::uint16_t> tool_id_from_name(std::string_view name) noexcept {
  const runtime::ToolTable& tools = app::tool_table();
  for (std::size_t i = 0; i < tools.count; ++i) {
    if (name == tools.entries[i].name) {
      return tools.entries[i].id;
    }
  }
  return std::nullopt;
}

}  // namespace haptos::scenario
