// The emulated controller's RTDE variables by name (rtde.md §6): what each output reports and
// where each input goes. Variables the emulator does not model report zero of their type.
#include <bit>
#include <cmath>
#include <cstring>

#include <Eigen/Geometry>

#include "session.hpp"

namespace haptos::sim::devices::rtde::detail {
namespace {

using ur::VarType;

void put_double(ur::PackageWriter& w, double v) { ur::put_u64(w, std::bit_cast<std::uint64_t>(v)); }

void put_doubles(ur::PackageWriter& w, const double* v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    put_double(w, v[i]);
  }
}

void put_zero(ur::PackageWriter& w, VarType type) {
  const std::size_t n = ur::var_type_size_B(type);
  for (std::size_t i = 0; i < n; ++i) {
    ur::put_u8(w, 0);
  }
}

// "prefixNN" with NN in 0..47: the index, or -1.
int register_index(const std::string& name, const char* prefix) {
  const std::size_t n = std::strlen(prefix);
  if (name.compare(0, n, prefix) != 0 || name.size() == n) {
    return -1;
  }
  int index = 0;
  for (std::size_t i = n; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') {
      return -1;
    }
    index = index * 10 + (name[i] - '0');
  }
  return index < static_cast<int>(kRegisters) ? index : -1;
}

std::array<double, kJoints> joint_array(const plant::JointVector& v) {
  std::array<double, kJoints> a{};
  for (std::size_t j = 0; j < kJoints; ++j) {
    a[j] = v[static_cast<Eigen::Index>(j)];
  }
  return a;
}

// actual_TCP_pose: x, y, z [m] and the rotation vector [rad] of the tool frame in the base.
std::array<double, kJoints> tcp_pose(const Ur5eController& c) {
  const plant::PoseD& T = plant::handle_pose(c.state);
  const Eigen::AngleAxisd aa(T.R);
  const Eigen::Vector3d r = aa.angle() * aa.axis();
  return {T.p.x(), T.p.y(), T.p.z(), r.x(), r.y(), r.z()};
}

std::uint32_t safety_status_bits(const Ur5eController& c) {
  // rtde.md §6.1: bit 0 normal, 1 reduced, 2 protective stop.
  switch (c.safety_mode) {
    case ur::SafetyMode::kNormal: return 1U << 0U;
    case ur::SafetyMode::kReduced: return 1U << 1U;
    case ur::SafetyMode::kProtectiveStop: return 1U << 2U;
    default: return 0U;
  }
}

std::uint32_t robot_status_bits(const Ur5eController& c) {
  // bit 0 power on, bit 1 program running.
  const bool on = c.robot_mode == ur::RobotMode::kRunning;
  const bool running = c.runtime_state == ur::RuntimeState::kPlaying;
  return (on ? 1U : 0U) | (running ? 2U : 0U);
}

}  // namespace

void pack_output(const Ur5eController& c, const std::string& name, VarType type,
                 ur::PackageWriter& w) {
  const auto vec6 = [&w](const std::array<double, kJoints>& a) { put_doubles(w, a.data(), kJoints); };
  if (name == "timestamp") {
    put_double(w, controller_time_s(c));
  } else if (name == "actual_q" || name == "target_q") {
    vec6(joint_array(c.state.q_rad));
  } else if (name == "actual_qd" || name == "target_qd") {
    vec6(joint_array(c.state.qd_rad_per_s));
  } else if (name == "target_qdd") {
    vec6(joint_array(c.state.qdd_rad_per_s2));
  } else if (name == "target_moment") {
    vec6(c.tau_command_Nm);
  } else if (name == "actual_current_as_torque" || name == "joint_control_output") {
    vec6(c.tau_applied_Nm);
  } else if (name == "actual_TCP_pose" || name == "target_TCP_pose") {
    vec6(tcp_pose(c));
  } else if (name == "actual_TCP_speed" || name == "target_TCP_speed") {
    const plant::Vector6& v = plant::handle_twist(c.state);
    vec6({v[0], v[1], v[2], v[3], v[4], v[5]});
  } else if (name == "robot_mode") {
    ur::put_i32(w, static_cast<std::int32_t>(c.robot_mode));
  } else if (name == "safety_mode" || name == "safety_status") {
    ur::put_i32(w, static_cast<std::int32_t>(c.safety_mode));
  } else if (name == "runtime_state") {
    ur::put_u32(w, static_cast<std::uint32_t>(c.runtime_state));
  } else if (name == "robot_status_bits") {
    ur::put_u32(w, robot_status_bits(c));
  } else if (name == "safety_status_bits") {
    ur::put_u32(w, safety_status_bits(c));
  } else if (name == "actual_digital_input_bits") {
    ur::put_u64(w, c.options.deadman_held ? std::uint64_t{1} << kDeadmanInputBit : 0U);
  } else if (name == "control_step") {
    ur::put_u64(w, c.steps);
  } else if (name == "speed_scaling" || name == "target_speed_fraction") {
    put_double(w, 1.0);
  } else if (const int i = register_index(name, "output_int_register_"); i >= 0) {
    ur::put_i32(w, c.output_int[static_cast<std::size_t>(i)]);
  } else if (const int k = register_index(name, "input_int_register_"); k >= 0) {
    ur::put_i32(w, c.input_int[static_cast<std::size_t>(k)]);
  } else if (const int d = register_index(name, "output_double_register_"); d >= 0) {
    put_double(w, c.output_double[static_cast<std::size_t>(d)]);
  } else if (const int e = register_index(name, "input_double_register_"); e >= 0) {
    put_double(w, c.input_double[static_cast<std::size_t>(e)]);
  } else {
    put_zero(w, type);
  }
}

bool unpack_input(Ur5eController& c, const std::string& name, VarType type,
                  const std::uint8_t* bytes) {
  if (const int i = register_index(name, "input_int_register_"); i >= 0 && type == VarType::kInt32) {
    c.input_int[static_cast<std::size_t>(i)] = static_cast<std::int32_t>(ur::load_u32(bytes));
  } else if (const int d = register_index(name, "input_double_register_");
             d >= 0 && type == VarType::kDouble) {
    const double v = std::bit_cast<double>(ur::load_u64(bytes));
    if (!std::isfinite(v)) {
      return false;
    }
    c.input_double[static_cast<std::size_t>(d)] = v;
  }
  // Other inputs (speed slider, digital outputs, ...) are accepted and have no effect here.
  note_input_written(c, name);
  return true;
}

}  // namespace haptos::sim::devices::rtde::detail
