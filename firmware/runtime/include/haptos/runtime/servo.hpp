// The servo runtime core: one cycle is one call of servo_step over a constant model and mutable
// data (DESIGN §2): read SensorFrame → estimate → the robot's FK, Jacobians and g(q) (when the
// model has a robot) → active virtual tool → singularity measures and workspace point →
// safety supervisor → CommandFrame. The board driver (TRC, sim link) fills the SensorFrame and ships the CommandFrame;
// the image's main loop feeds ControlFrames to handle_control between cycles, reports the compute
// time of each cycle with record_compute_time, and sends what take_telemetry and drain_event give.
#pragma once

#include <cstddef>
#include <cstdint>

#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"
#include "haptos/runtime/estimator.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::runtime {

// No joint is the wrist singularity joint.
inline constexpr std::size_t kNoSingularityJoint = kMaxJoints;

// Which singularity measures servo_step computes (firmware/safety singularity.hpp), each checked
// against its SafetyLimits::singularity entry.
struct SingularityModel {
  // |q_j| of this joint (PUMA: joint 5, index 4), or none.
  std::size_t wrist_joint = kNoSingularityJoint;
  // The distance of q_j from its stretched-arm value (PUMA: joint 3, index 2), or none.
  std::size_t elbow_joint = kNoSingularityJoint;
  QJointPos elbow_stretched_rad{};
  // The wrist centre's in-plane distance from the joint-1 axis (needs the robot model): the origin
  // of link `wrist_centre_link` and the shoulder offset.
  bool shoulder = false;
  std::size_t wrist_centre_link = 0;
  safety::QPos shoulder_offset_m{};
};

// Runtime events, beside the supervisor's fault and info codes (fault_codes.hpp).
enum class RuntimeEvent : std::uint16_t {
  kToolSelected = 200,   // values: tool id
  kToolRejected = 201,   // values: tool id, reason (ToolRejection)
  kParamSet = 202,       // values: param id, value
  kParamRejected = 203,  // values: param id, value
};

enum class ToolRejection : std::int32_t {
  kUnknownTool = 1,
  kTorqueOn = 2,  // tools change only while the supervisor holds the torque off
};

struct ServoModel {
  // The robot's kinematics and dynamics: with it servo_step runs FK, the Jacobians and g(q) once
  // per cycle (ServoData::robot) for the tools and the workspace and shoulder checks; idle and
  // the joint-space checks work without.
  const robot::RobotModel* robot = nullptr;
  EstimatorModel estimator{};
  safety::SafetyLimits limits{};
  ToolTable tools{};
  std::uint16_t initial_tool_id = 0;
  SingularityModel singularities{};
  // One TelemetryFrame every this many cycles (1: every cycle).
  std::uint32_t telemetry_decimation = 1;
};

struct ServoData {
  std::uint64_t cycle = 0;
  EstimatorData estimator{};
  safety::SupervisorData supervisor{};
  std::size_t tool_index = 0;  // into model.tools
  ToolState tool{};
  robot::RobotData robot{};  // this cycle's kinematics and dynamics, when the model has a robot
  JointArray<QTorque> tau_tool_Nm{};
  std::uint32_t compute_ns_last = 0;
  std::uint32_t command_seq = 0;
  std::uint32_t wdog_kick = 0;
  std::uint64_t t_last_ns = 0;
  std::uint32_t telemetry_seq = 0;
  std::uint32_t telemetry_countdown = 0;
  bool telemetry_ready = false;
  wire::TelemetryFrame telemetry{};
  std::uint32_t event_seq = 0;
};

// Boot state: the initial tool selected with its defaults, the supervisor in boot.
void servo_init(const ServoModel& model, ServoData& data) noexcept;

// One servo cycle. Always writes a complete command: zero torque with amps off unless the
// supervisor is armed or active.
void servo_step(const ServoModel& model, ServoData& data, const wire::SensorFrame& sensor,
                wire::CommandFrame& cmd) noexcept;

// An operator command (already decoded and checked by the wire codec).
void handle_control(const ServoModel& model, ServoData& data,
                    const wire::ControlFrame& control) noexcept;

// The measured compute time of the last servo_step (checked against the overrun budget and sent
// in telemetry).
void record_compute_time(ServoData& data, std::uint32_t compute_ns) noexcept;

// The telemetry frame of the last cycle when one is due; false otherwise.
[[nodiscard]] bool take_telemetry(ServoData& data, wire::TelemetryFrame& out) noexcept;

// The oldest logged event as a wire EventFrame; false when none is left.
[[nodiscard]] bool drain_event(ServoData& data, wire::EventFrame& out) noexcept;

// The active tool, or null when the table is empty.
[[nodiscard]] const ToolEntry* active_tool(const ServoModel& model, const ServoData& data) noexcept;

}  // namespace haptos::runtime
