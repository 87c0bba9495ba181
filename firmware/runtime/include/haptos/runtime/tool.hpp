// Virtual tools: one small fixed signature and a static table. A tool is a free function from
// the estimated state (and its own parameters and state words) to joint torques; there is no
// base class. The supervisor runs after it and has the last word on the command.
//
// Parameters are wire integers in the unit each tool's parameter table states (ControlFrame
// kSetParam carries them); the tool converts them to its formats. Its state words are sent as
// TelemetryFrame::tool_state, meaning and units documented next to the tool.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"
#include "haptos/runtime/estimator.hpp"
#include "haptos/safety/formats.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::runtime {

using safety::QTorque;

inline constexpr std::size_t kMaxToolParams = 16;

// One tunable of a tool: the wire value range it accepts and its start value.
struct ToolParam {
  std::uint16_t id = 0;
  const char* name = "";
  wire::WireUnit unit = wire::WireUnit::none;
  std::int32_t min_value = 0;
  std::int32_t max_value = 0;
  std::int32_t default_value = 0;
};

// What a tool may read each cycle. With a robot model, servo_step has run forward_kinematics,
// jacobians and gravity_torque on `robot_data` at the estimated q and q̇ before the tool: a tool
// reads T_base_tool, J_base_tool, J_tool_tool and tau_gravity_Nm there, and may run further
// kernels of the robot library on it (its other fields are scratch for this cycle).
struct ToolInput {
  std::uint64_t cycle = 0;
  const EstimatorData* state = nullptr;  // never null inside a tool step
  wire::FtStatus ft_status = wire::FtStatus::kAbsent;
  const robot::RobotModel* robot = nullptr;  // null: the tool has no robot (idle works without)
  robot::RobotData* robot_data = nullptr;    // non-null exactly when robot is
  std::uint32_t rate_Hz = 0;                 // the servo rate, 1 / T
  // The supervisor passes torque this cycle (armed or active). While it is false whatever the tool
  // commands is discarded: a tool with its own dynamics (a virtual object the hand moves) follows
  // the measured handle instead of integrating forces nobody feels.
  bool torque_on = false;
  // The supervisor's repelling fields this cycle at the estimated state (soft joint limits and
  // singularities, safety::field_torque, before the arming ramp and the saturation). The
  // supervisor adds them to the tool's command after the tool: a tool must not add them itself,
  // but a law that predicts the arm's motion (the coupling's eq. 3.34) counts them as a known
  // external torque on the arm. Zero without a supervisor field active.
  JointArray<QTorque> tau_field_Nm{};
};

// Bytes of private, persistent state per tool (a virtual mechanism's own state, filters): zeroed on
// every selection like the state words, never sent. tool_memory<T> views it as the tool's struct.
inline constexpr std::size_t kToolMemoryBytes = 8192;

// What a tool owns: its parameter values (index = position in its table) and its state words.
struct ToolState {
  std::array<std::int32_t, kMaxToolParams> params{};
  std::array<std::int32_t, wire::kToolStateWords> words{};
  alignas(8) std::array<unsigned char, kToolMemoryBytes> memory{};
};

// The tool's private state as its own struct T: a trivially copyable aggregate (default member
// initialisers are fine — fixed-point members have them) or a trivially constructible type, whose
// all-zero bytes mean "just selected" (the tool initialises itself when it sees that, e.g. from a
// zero `initialized` flag; the initialisers do not run). Such types are implicit-lifetime, and an
// array of unsigned char provides storage for them, so viewing the block as T is defined.
template <class T>
[[nodiscard]] T& tool_memory(ToolState& state) noexcept {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T> &&
                    (std::is_aggregate_v<T> || std::is_trivially_default_constructible_v<T>),
                "tool memory holds plain data (a trivially copyable aggregate)");
  static_assert(sizeof(T) <= kToolMemoryBytes, "tool state exceeds kToolMemoryBytes");
  static_assert(alignof(T) <= 8, "tool state alignment exceeds the block's");
  // Through void*: the block is 8-byte aligned, which -Wcast-align cannot see in a cast from
  // unsigned char* (it warns on Cortex-M for any T aligned above 1).
  void* storage = state.memory.data();
  return *std::launder(static_cast<T*>(storage));
}

// The one signature every tool implements. tau_Nm arrives zeroed; the tool fills n_joints entries.
using ToolStepFn = void (*)(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm);

// A tool's check of a whole parameter set (values already within their ranges) at the servo rate:
// relations between parameters, such as a wall's passivity bound. Null: every in-range set is fine.
using ToolParamsCheckFn = bool (*)(const std::array<std::int32_t, kMaxToolParams>& params,
                                   std::uint32_t rate_Hz);

struct ToolEntry {
  std::uint16_t id = 0;
  const char* name = "";
  ToolStepFn step = nullptr;
  const ToolParam* params = nullptr;  // n_params entries, or null for none
  std::size_t n_params = 0;
  ToolParamsCheckFn params_ok = nullptr;
};

struct ToolTable {
  const ToolEntry* entries = nullptr;
  std::size_t count = 0;
};

// The table index of tool `id`, or `count` when the table has no such tool.
[[nodiscard]] std::size_t find_tool(const ToolTable& table, std::uint16_t id) noexcept;

// Parameters back to the defaults of `entry` and state words to zero: on every selection.
void reset_tool_state(const ToolEntry& entry, ToolState& state) noexcept;

// Sets parameter `param_id` of `entry` when it exists, the value is in range and the tool's
// params_ok accepts the resulting set at `rate_Hz`; otherwise nothing changes.
[[nodiscard]] bool set_tool_param(const ToolEntry& entry, ToolState& state, std::uint16_t param_id,
                                  std::int32_t value, std::uint32_t rate_Hz) noexcept;

}  // namespace haptos::runtime
