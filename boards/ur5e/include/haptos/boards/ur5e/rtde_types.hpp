// RTDE (UR Real-Time Data Exchange, protocol v2) as tables: package types, data types, the
// controller's variable names and the limits this codec holds in fixed buffers.
// Facts: ../shared/ref/rtde.md §2 (header, types), §4 (data types), §6 (variable names).
// Firmware side: no heap, no exceptions; the wire's doubles stay IEEE-754 bit patterns here
// (ieee754.hpp turns them into integers at the boundary).
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::boards::ur5e {

// rtde.md §1: the controller listens on TCP 30004; §11: primary 30001, secondary 30002.
inline constexpr std::uint16_t kRtdePort = 30004;
inline constexpr std::uint16_t kPrimaryPort = 30001;
inline constexpr std::uint16_t kSecondaryPort = 30002;

// rtde.md §2: uint16 total size (header included) + uint8 type, big-endian.
inline constexpr std::size_t kHeader_B = 3;
// The largest package this codec builds or accepts: a setup request of the documented 2048-byte
// name list (rtde.md §1) plus its frequency and header fits with room to spare.
inline constexpr std::size_t kMaxPackage_B = 4096;
inline constexpr std::size_t kMaxNameList_B = 2048;  // rtde.md §1, SW10.10 manual
// Variables per recipe and characters per name this codec holds (the longest documented name,
// actual_robot_braking_energy_dissipated, has 38 characters).
inline constexpr std::size_t kMaxRecipeVariables = 32;
inline constexpr std::size_t kMaxName_B = 48;
// rtde.md §3.3: text message and source are each length-prefixed by a uint8.
inline constexpr std::size_t kMaxText_B = 255;
// Recipe ids are one byte; 0 marks an invalid input recipe (rtde.md §3.5).
inline constexpr std::size_t kMaxRecipes = 255;

inline constexpr std::uint16_t kProtocolVersion2 = 2;

// rtde.md §2: the package types are ASCII codes; a reply reuses its request's code.
enum class PackageType : std::uint8_t {
  kRequestProtocolVersion = 'V',
  kGetUrcontrolVersion = 'v',
  kTextMessage = 'M',
  kDataPackage = 'U',
  kSetupOutputs = 'O',
  kSetupInputs = 'I',
  kStart = 'S',
  kPause = 'P',
};
[[nodiscard]] bool is_package_type(std::uint8_t code) noexcept;

// rtde.md §4. kNotFound / kInUse occur only as reply tokens of a setup.
enum class VarType : std::uint8_t {
  kBool,
  kUint8,
  kUint32,
  kUint64,
  kInt32,
  kDouble,
  kVector3d,
  kVector6d,
  kVector6Int32,
  kVector6Uint32,
  kNotFound,
  kInUse,
};
inline constexpr std::size_t kVarTypeCount = 12;

// The reply token ("VECTOR6D", "NOT_FOUND", ...).
[[nodiscard]] const char* var_type_name(VarType type) noexcept;
// Bytes on the wire (0 for kNotFound / kInUse).
[[nodiscard]] std::size_t var_type_size_B(VarType type) noexcept;
// Elements of a vector type (1 for scalars).
[[nodiscard]] std::size_t var_type_elements(VarType type) noexcept;
// The type of a reply token of `length` characters; false for an unknown token.
[[nodiscard]] bool var_type_from_name(const char* token, std::size_t length,
                                      VarType& out) noexcept;
[[nodiscard]] constexpr bool var_type_is_data(VarType type) noexcept {
  return type != VarType::kNotFound && type != VarType::kInUse;
}

// The controller's variables (rtde.md §6.1 outputs, §6.2 inputs): the type of `name`, or
// kNotFound. Register families (output_int_register_0..47, ...) are matched by prefix + index.
[[nodiscard]] VarType output_variable_type(const char* name) noexcept;
[[nodiscard]] VarType input_variable_type(const char* name) noexcept;

// rtde.md §3.3 message levels.
enum class MessageLevel : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
inline constexpr std::uint8_t kMessageLevelLast = 3;

// rtde.md §6.1 enumerations (URCL ur/datatypes.h).
enum class RobotMode : std::int32_t {
  kNoController = -1,
  kDisconnected = 0,
  kConfirmSafety = 1,
  kBooting = 2,
  kPowerOff = 3,
  kPowerOn = 4,
  kIdle = 5,
  kBackdrive = 6,
  kRunning = 7,
  kUpdatingFirmware = 8,
};
enum class SafetyMode : std::int32_t {
  kNormal = 1,
  kReduced = 2,
  kProtectiveStop = 3,
  kRecovery = 4,
  kSafeguardStop = 5,
  kSystemEmergencyStop = 6,
  kRobotEmergencyStop = 7,
  kViolation = 8,
  kFault = 9,
};
enum class RuntimeState : std::uint32_t {
  kStopping = 0,
  kStopped = 1,
  kPlaying = 2,
  kPausing = 3,
  kPaused = 4,
  kResuming = 5,
};

// rtde.md §3.2: major, minor, bugfix, build.
struct ControllerVersion {
  std::uint32_t major = 0;
  std::uint32_t minor = 0;
  std::uint32_t bugfix = 0;
  std::uint32_t build = 0;
};
// rtde.md §10: direct_torque exists from PolyScope 5.23.0 (e-Series); 10.10.0 on PolyScope X.
inline constexpr ControllerVersion kDirectTorqueMinVersion{5, 23, 0, 0};
inline constexpr ControllerVersion kDirectTorqueMinVersionX{10, 10, 0, 0};
// True when `v` has direct_torque (5.x >= 5.23, or 10.x >= 10.10).
[[nodiscard]] bool has_direct_torque(const ControllerVersion& v) noexcept;

}  // namespace haptos::boards::ur5e
