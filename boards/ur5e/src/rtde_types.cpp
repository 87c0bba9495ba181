// The RTDE type and variable tables (rtde_types.hpp; rtde.md §4 and §6).
#include "haptos/boards/ur5e/rtde_types.hpp"

#include <array>
#include <cstring>

namespace haptos::boards::ur5e {
namespace {

struct TypeRow {
  VarType type;
  const char* name;
  std::size_t size_B;
  std::size_t elements;
};

// rtde.md §4, in VarType order.
constexpr std::array<TypeRow, kVarTypeCount> kTypes = {{
    {VarType::kBool, "BOOL", 1, 1},
    {VarType::kUint8, "UINT8", 1, 1},
    {VarType::kUint32, "UINT32", 4, 1},
    {VarType::kUint64, "UINT64", 8, 1},
    {VarType::kInt32, "INT32", 4, 1},
    {VarType::kDouble, "DOUBLE", 8, 1},
    {VarType::kVector3d, "VECTOR3D", 24, 3},
    {VarType::kVector6d, "VECTOR6D", 48, 6},
    {VarType::kVector6Int32, "VECTOR6INT32", 24, 6},
    {VarType::kVector6Uint32, "VECTOR6UINT32", 24, 6},
    {VarType::kNotFound, "NOT_FOUND", 0, 0},
    {VarType::kInUse, "IN_USE", 0, 0},
}};

struct VariableRow {
  const char* name;
  VarType type;
};

// rtde.md §6.1: the outputs (fixed names; register families below).
constexpr VariableRow kOutputs[] = {
    {"timestamp", VarType::kDouble},
    {"actual_execution_time", VarType::kDouble},
    {"speed_scaling", VarType::kDouble},
    {"target_speed_fraction", VarType::kDouble},
    {"actual_momentum", VarType::kDouble},
    {"actual_main_voltage", VarType::kDouble},
    {"actual_robot_voltage", VarType::kDouble},
    {"actual_robot_current", VarType::kDouble},
    {"tcp_force_scalar", VarType::kDouble},
    {"payload", VarType::kDouble},
    {"joint_position_deviation_ratio", VarType::kDouble},
    {"target_q", VarType::kVector6d},
    {"target_qd", VarType::kVector6d},
    {"target_qdd", VarType::kVector6d},
    {"target_current", VarType::kVector6d},
    {"target_moment", VarType::kVector6d},
    {"actual_q", VarType::kVector6d},
    {"actual_qd", VarType::kVector6d},
    {"actual_current", VarType::kVector6d},
    {"actual_current_as_torque", VarType::kVector6d},
    {"joint_control_output", VarType::kVector6d},
    {"actual_TCP_pose", VarType::kVector6d},
    {"actual_TCP_speed", VarType::kVector6d},
    {"actual_TCP_force", VarType::kVector6d},
    {"target_TCP_pose", VarType::kVector6d},
    {"target_TCP_speed", VarType::kVector6d},
    {"tcp_offset", VarType::kVector6d},
    {"joint_temperatures", VarType::kVector6d},
    {"ft_raw_wrench", VarType::kVector6d},
    {"actual_tool_accelerometer", VarType::kVector3d},
    {"elbow_position", VarType::kVector3d},
    {"elbow_velocity", VarType::kVector3d},
    {"target_gravity", VarType::kVector3d},
    {"joint_mode", VarType::kVector6Int32},
    {"robot_mode", VarType::kInt32},
    {"safety_mode", VarType::kInt32},
    {"safety_status", VarType::kInt32},
    {"runtime_state", VarType::kUint32},
    {"robot_status_bits", VarType::kUint32},
    {"safety_status_bits", VarType::kUint32},
    {"script_control_line", VarType::kUint32},
    {"output_bit_registers0_to_31", VarType::kUint32},
    {"output_bit_registers32_to_63", VarType::kUint32},
    {"input_bit_registers0_to_31", VarType::kUint32},
    {"input_bit_registers32_to_63", VarType::kUint32},
    {"actual_digital_input_bits", VarType::kUint64},
    {"actual_digital_output_bits", VarType::kUint64},
    {"control_step", VarType::kUint64},
};

// rtde.md §6.2: the inputs.
constexpr VariableRow kInputs[] = {
    {"speed_slider_mask", VarType::kUint32},
    {"speed_slider_fraction", VarType::kDouble},
    {"standard_digital_output_mask", VarType::kUint8},
    {"standard_digital_output", VarType::kUint8},
    {"configurable_digital_output_mask", VarType::kUint8},
    {"configurable_digital_output", VarType::kUint8},
    {"tool_digital_output_mask", VarType::kUint8},
    {"tool_digital_output", VarType::kUint8},
    {"standard_analog_output_mask", VarType::kUint8},
    {"standard_analog_output_type", VarType::kUint8},
    {"standard_analog_output_0", VarType::kDouble},
    {"standard_analog_output_1", VarType::kDouble},
    {"input_bit_registers0_to_31", VarType::kUint32},
    {"input_bit_registers32_to_63", VarType::kUint32},
    {"external_force_torque", VarType::kVector6d},
};

struct RegisterFamily {
  const char* prefix;
  std::uint32_t first;
  std::uint32_t last;
  VarType type;
};

// rtde.md §6.1/§6.2: general-purpose registers 0..47 (bits 64..127), read back as outputs.
constexpr std::uint32_t kRegisterLast = 47;
constexpr std::uint32_t kBitRegisterFirst = 64;
constexpr std::uint32_t kBitRegisterLast = 127;
constexpr RegisterFamily kInputFamilies[] = {
    {"input_int_register_", 0, kRegisterLast, VarType::kInt32},
    {"input_double_register_", 0, kRegisterLast, VarType::kDouble},
    {"input_bit_register_", kBitRegisterFirst, kBitRegisterLast, VarType::kBool},
};
constexpr RegisterFamily kOutputFamilies[] = {
    {"output_int_register_", 0, kRegisterLast, VarType::kInt32},
    {"output_double_register_", 0, kRegisterLast, VarType::kDouble},
    {"output_bit_register_", kBitRegisterFirst, kBitRegisterLast, VarType::kBool},
    {"input_int_register_", 0, kRegisterLast, VarType::kInt32},
    {"input_double_register_", 0, kRegisterLast, VarType::kDouble},
    {"input_bit_register_", kBitRegisterFirst, kBitRegisterLast, VarType::kBool},
    {"standard_analog_input", 0, 1, VarType::kDouble},
    {"standard_analog_output", 0, 1, VarType::kDouble},
    {"tool_analog_input", 0, 1, VarType::kDouble},
};

constexpr std::uint32_t kDecimalBase = 10;
constexpr std::size_t kMaxIndexDigits = 3;

// `name` = prefix + a decimal index in [first, last] without leading zeros.
bool matches_family(const char* name, const RegisterFamily& f) {
  const std::size_t n = std::strlen(f.prefix);
  if (std::strncmp(name, f.prefix, n) != 0) {
    return false;
  }
  const char* digits = name + n;
  std::uint32_t index = 0;
  std::size_t count = 0;
  for (; count <= kMaxIndexDigits && digits[count] >= '0' && digits[count] <= '9'; ++count) {
    index = index * kDecimalBase + static_cast<std::uint32_t>(digits[count] - '0');
  }
  const bool leading_zero = count > 1 && digits[0] == '0';
  return count >= 1 && count <= kMaxIndexDigits && digits[count] == '\0' && !leading_zero &&
         index >= f.first && index <= f.last;
}

template <std::size_t N, std::size_t M>
VarType lookup(const char* name, const VariableRow (&rows)[N], const RegisterFamily (&families)[M]) {
  for (const VariableRow& row : rows) {
    if (std::strcmp(name, row.name) == 0) {
      return row.type;
    }
  }
  for (const RegisterFamily& family : families) {
    if (matches_family(name, family)) {
      return family.type;
    }
  }
  return VarType::kNotFound;
}

}  // namespace

bool is_package_type(std::uint8_t code) noexcept {
  switch (static_cast<PackageType>(code)) {
    case PackageType::kRequestProtocolVersion:
    case PackageType::kGetUrcontrolVersion:
    case PackageType::kTextMessage:
    case PackageType::kDataPackage:
    case PackageType::kSetupOutputs:
    case PackageType::kSetupInputs:
    case PackageType::kStart:
    case PackageType::kPause: return true;
  }
  return false;
}

const char* var_type_name(VarType type) noexcept {
  const auto i = static_cast<std::size_t>(type);
  return i < kTypes.size() ? kTypes[i].name : "?";
}

std::size_t var_type_size_B(VarType type) noexcept {
  const auto i = static_cast<std::size_t>(type);
  return i < kTypes.size() ? kTypes[i].size_B : 0U;
}

std::size_t var_type_elements(VarType type) noexcept {
  const auto i = static_cast<std::size_t>(type);
  return i < kTypes.size() ? kTypes[i].elements : 0U;
}

bool var_type_from_name(const char* token, std::size_t length, VarType& out) noexcept {
  for (const TypeRow& row : kTypes) {
    if (std::strlen(row.name) == length && std::strncmp(token, row.name, length) == 0) {
      out = row.type;
      return true;
    }
  }
  return false;
}

VarType output_variable_type(const char* name) noexcept {
  return lookup(name, kOutputs, kOutputFamilies);
}

VarType input_variable_type(const char* name) noexcept {
  return lookup(name, kInputs, kInputFamilies);
}

bool has_direct_torque(const ControllerVersion& v) noexcept {
  // e-Series 5.x from 5.23; PolyScope X 10.x from 10.10, and every later major.
  const ControllerVersion& e = kDirectTorqueMinVersion;
  const ControllerVersion& x = kDirectTorqueMinVersionX;
  return (v.major == e.major && v.minor >= e.minor) || (v.major == x.major && v.minor >= x.minor) ||
         v.major > x.major;
}

}  // namespace haptos::boards::ur5e
