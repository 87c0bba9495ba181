// The safety supervisor: an explicit state machine (in the manner of PX4's failsafe) that runs
// after the virtual tool every cycle, unconditionally, and writes the command's torque, mode,
// amplifier and brake fields itself — it has the last word.
//
//   boot ──first fresh frame, joint count matches──▶ idle (amps off, brakes on)
//   idle ──Arm request, dead-man held, nothing latched──▶ armed (amps on, brakes released,
//                                                         torque ramps 0 → 1 over arm_ramp_ns)
//   armed ──ramp complete──▶ active
//   armed, active ──dead-man released or Disarm──▶ idle (torque zero in that same cycle)
//   armed, active ──stylus docked in its inkwell (limits.inkwell_idles)──▶ idle (the same)
//   any ──a check trips──▶ fault (latched; torque zero, amps off in that same cycle)
//   any ──SafeStop request──▶ safe-stop (torque zero, amps off, brakes on)
//   fault, safe-stop ──Reset request with the dead-man released, all latched bits cleared──▶ idle
//
// Requests arrive between cycles (the runtime's handle_control) and are acted on in the next
// step, against that cycle's inputs. Formats: see formats.hpp.
#pragma once

#include <cstddef>
#include <cstdint>

#include "haptos/fx/vec.hpp"
#include "haptos/safety/event_log.hpp"
#include "haptos/safety/fault_codes.hpp"
#include "haptos/safety/formats.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/safety/singularity.hpp"
#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::safety {

enum class SafetyState : std::uint8_t {
  kBoot = 0,
  kIdle = 1,
  kArmed = 2,
  kActive = 3,
  kFault = 4,
  kSafeStop = 5,
};

// The states in which the supervisor passes the tool's torque (ramped in while armed).
[[nodiscard]] constexpr bool torque_enabled(SafetyState state) noexcept {
  return state == SafetyState::kArmed || state == SafetyState::kActive;
}

enum class Request : std::uint8_t { kNone, kArm, kDisarm, kSafeStop, kReset };

// What the supervisor sees of one cycle.
struct SupervisorInput {
  std::uint64_t cycle = 0;
  bool fresh = false;           // a SensorFrame not seen before arrived this cycle
  std::uint32_t lost_frames = 0;  // SensorFrames skipped since the last fresh one (seq gap)
  std::uint32_t period_ns = 0;  // board time between this sample and the last fresh one; 0: none
  std::uint32_t compute_ns = 0; // compute time of the previous servo_step; 0: not measured
  std::uint32_t din = 0;        // SensorFrame::din
  std::uint32_t board_status = 0;
  wire::BoardWatchdog watchdog = wire::BoardWatchdog::kDisarmed;
  wire::FtStatus ft_status = wire::FtStatus::kAbsent;
  std::size_t n_joints = 0;     // as the board reports it
  JointArray<QJointPos> q_rad{};
  JointArray<QJointVel> qd_rad_per_s{};
  JointArray<QJointPos> q_step_rad{};  // q - q at the last fresh sample (encoder plausibility)
  fx::Vec<3, QForceN> force_sensor_N{};     // unfiltered: the gauges see the raw load
  fx::Vec<3, QMomentNm> torque_sensor_Nm{};
  SingularityInput singularity{};  // the caller's measures (singularity.hpp)
  bool workspace_checked = false;
  fx::Vec<3, QPos> p_base_tool_m{};
};

struct SupervisorData {
  SafetyState state = SafetyState::kBoot;
  FaultBits latched{};
  FaultCode last_fault = FaultCode::kNone;
  Request pending = Request::kNone;
  std::uint32_t reset_mask = 0;       // with Request::kReset
  std::uint32_t stale_cycles = 0;     // consecutive cycles without a fresh frame
  std::uint32_t overload_cycles = 0;  // consecutive cycles with a tool command past its overload
  std::uint64_t armed_at_cycle = 0;
  std::uint32_t armed_elapsed_ns = 0; // time since arming, for the ramp
  QFraction ramp{};                   // torque scale, 0 .. 1
  JointArray<QTorque> tau_last_Nm{};  // last command sent (rate limiting)
  EventLog log{};
};

// Queues a request for the next step (the latest one wins).
void supervisor_request(SupervisorData& data, Request request, std::uint32_t reset_mask = 0) noexcept;

// One cycle: checks, state transitions, and the command's torque, mode, amp and brake fields.
// tau_tool_Nm is the virtual tool's command; cmd.n_joints is set from the limits.
void supervisor_step(const SafetyLimits& limits, SupervisorData& data, const SupervisorInput& in,
                     const JointArray<QTorque>& tau_tool_Nm, wire::CommandFrame& cmd) noexcept;

}  // namespace haptos::safety
