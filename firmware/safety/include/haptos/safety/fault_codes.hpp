// Fault codes of the safety supervisor and the named bitset that latches them.
//
// A code is the bit index plus one, so 0 means "no fault" on the wire (TelemetryFrame
// last_fault_code, EventFrame code) and bit (code - 1) of FaultBits is its latch. Codes are part of
// the telemetry contract: append new ones, never renumber.
#pragma once

#include <cstdint>

namespace haptos::safety {

enum class FaultCode : std::uint16_t {
  kNone = 0,
  kConfigMismatch = 1,      // the board reports another joint count than the model
  kCycleJitter = 2,         // sample period off nominal by more than the limit (seed 000 §6.4)
  kCycleOverrun = 3,        // servo_step took longer than its budget
  kCommWatchdog = 4,        // no fresh SensorFrame for too many cycles
  kSequenceGap = 5,         // SensorFrames lost between two cycles
  kFtOverloadForce = 6,     // a force channel beyond the sensor's range, or the sensor saturated
  kFtOverloadTorque = 7,    // a moment channel beyond the sensor's range
  kFtSensorFault = 8,       // the sensor reports an error
  kJointHardLimit = 9,      // a joint beyond its hard position limit
  kJointVelocity = 10,      // a joint faster than its limit
  kSingularity = 11,        // inside the hard singularity margin
  kWorkspace = 12,          // the tool outside the workspace box
  kEncoderJump = 13,        // a position step no motor can make in one cycle
  kFxOverflow = 14,         // a fixed-point flag in the command path (fx::sticky())
  kBoardFault = 15,         // the board reports amp / encoder / temperature / power / comm fault
  kBoardWatchdog = 16,      // the board's own watchdog expired and cut the amplifiers
  kEstop = 17,              // emergency stop pressed
  kDeviceOverload = 18,     // the tool asked a joint for more than the device's force allows
};
inline constexpr std::uint16_t kFaultCodeLast = 18;

// Informational event codes (not faults) share the event frame's code space above the faults.
enum class InfoCode : std::uint16_t {
  kStateChange = 100,     // values: previous state, next state
  kDeadmanReleased = 101, // torque zeroed, supervisor back to idle
  kFaultsReset = 102,     // values: bits cleared, bits still latched
  kResetRefused = 103,    // values: reason (ResetRefusal)
  kPing = 104,            // values: the ping token
  kInkwellDocked = 105,   // the stylus went back into its inkwell: torque zeroed, back to idle
};

// Why a reset request was refused (value of kResetRefused).
enum class ResetRefusal : std::int32_t {
  kDeadmanHeld = 1,  // the operator must let go of the handle's switch first
};

// The latched faults: bit (code - 1) per FaultCode.
struct FaultBits {
  std::uint32_t bits = 0;

  [[nodiscard]] static constexpr std::uint32_t bit(FaultCode code) noexcept {
    return std::uint32_t{1} << (static_cast<std::uint32_t>(code) - 1U);
  }
  [[nodiscard]] constexpr bool test(FaultCode code) const noexcept {
    return (bits & bit(code)) != 0U;
  }
  constexpr void set(FaultCode code) noexcept { bits |= bit(code); }
  [[nodiscard]] constexpr bool any() const noexcept { return bits != 0U; }
  bool operator==(const FaultBits&) const = default;
};
static_assert(kFaultCodeLast <= 32, "every fault code needs a bit of FaultBits");

// Short name for the event frame's text (<= 31 characters).
constexpr const char* fault_name(FaultCode code) noexcept {
  switch (code) {
    case FaultCode::kNone: return "none";
    case FaultCode::kConfigMismatch: return "joint count mismatch";
    case FaultCode::kCycleJitter: return "cycle period jitter";
    case FaultCode::kCycleOverrun: return "cycle overrun";
    case FaultCode::kCommWatchdog: return "sensor frames stale";
    case FaultCode::kSequenceGap: return "sensor frames lost";
    case FaultCode::kFtOverloadForce: return "F/T force overload";
    case FaultCode::kFtOverloadTorque: return "F/T torque overload";
    case FaultCode::kFtSensorFault: return "F/T sensor fault";
    case FaultCode::kJointHardLimit: return "joint hard limit";
    case FaultCode::kJointVelocity: return "joint over speed";
    case FaultCode::kSingularity: return "singularity margin";
    case FaultCode::kWorkspace: return "outside workspace";
    case FaultCode::kEncoderJump: return "encoder jump";
    case FaultCode::kFxOverflow: return "fixed-point overflow";
    case FaultCode::kBoardFault: return "board fault";
    case FaultCode::kBoardWatchdog: return "board watchdog expired";
    case FaultCode::kEstop: return "emergency stop";
    case FaultCode::kDeviceOverload: return "device force overload";
  }
  return "unknown fault";
}

}  // namespace haptos::safety
