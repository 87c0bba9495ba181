// A lockstep HIL scenario for the UR5e (sim/scenarios/ur5e/README.md): haptos-ursim --scenario
// runs haptos-fw against the emulated controller and OptoForce, the operator's hand (sim/operator)
// on the handle, and checks what the scenario expects. The sim board's format (sim/scenario) is
// the PUMA/TRC's; this one adds what the UR5e needs (joint-space waypoints for the wrist moves of
// seed 002 §6.1, RTDE faults, the coupling's error windows) and keeps the same conventions:
// file:line:col errors, unknown keys named, every number with its unit.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace haptos::sim::devices::rtde {

// "FILE:LINE:COL: key: reason" (one line).
class UrScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kScenarioJoints = 6;
inline constexpr double kScenarioDurationMax_s = 120.0;

// The hand's reference: the handle's start pose moved by dp_m (base axes), or the pose of the
// start joint angles plus dq_rad (the wrist rotations of §6.1). Minimum-jerk between waypoints.
struct UrWaypoint {
  double t_s = 0.0;
  Eigen::Vector3d dp_m = Eigen::Vector3d::Zero();
  std::array<double, kScenarioJoints> dq_rad{};
  bool joint = false;
};

// [t0_s, t1_s): the hand adds this force (base axes, N) to its spring.
struct UrPush {
  double t0_s = 0.0;
  double t1_s = 0.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  bool spring = true;  // false: the force alone (the hand no longer follows the path)
};

enum class UrFaultKind : std::uint8_t { kPacketLoss, kLatePackets, kProtectiveStop, kDeadmanRelease };

struct UrFault {
  UrFaultKind kind = UrFaultKind::kPacketLoss;
  double t_s = 0.0;
  std::uint32_t packets = 1;   // packet-loss: data packages withheld; late-packets: held back
  double duration_s = 0.0;     // deadman-release: how long the switch is let go
};

// One window of the coupling's error (telemetry words), seed 002 §6.1 / issue 8.
struct UrTrack {
  std::string name;
  double t0_s = 0.0;
  double t1_s = 0.0;
  std::optional<double> ep_rms_max_mm;   // translational error RMS over [t0, t1)
  std::optional<double> eo_rms_max_deg;  // rotational error RMS over [t0, t1)
  std::optional<double> settle_t_s;      // from here to settle_until_s ...
  std::optional<double> settle_until_s;
  std::optional<double> settle_max_mm;   // ... |e_p| stays below this
};

struct UrExpect {
  std::vector<UrTrack> track;
  // Surface collision (§6.3): over [t0, t1) the wall penetration's mean against F/k, F the
  // hand's push along -normal (the wall's k from the tool params).
  std::optional<double> wall_t0_s;
  std::optional<double> wall_t1_s;
  std::optional<double> wall_rel_tol;
  // Physical limitation (§6.4): over [t0, t1) the real handle's distance from the shoulder axis
  // stays below the virtual arm's reach + this (mm), while the hand pulls beyond it.
  std::optional<double> reach_t0_s;
  std::optional<double> reach_t1_s;
  std::optional<double> reach_margin_mm;
  std::optional<std::string> fault;        // a fault (ur_fault_code) that must latch, or "none"
  std::optional<std::string> final_state;  // idle, active, fault
  std::optional<double> torque_off_within_ms;  // after the first fault: direct_torque stops
  std::optional<double> fault_t_s;  // when the fault strikes (default: the first [[fault]]'s t_s)
  std::optional<std::uint32_t> protective_stops;
  std::optional<double> max_torque_Nm;     // |τ| the program commanded, whole run
  bool no_fixed_point_flags = true;
};

struct UrScenario {
  std::string file;
  std::string name;
  std::string description;
  double duration_s = 0.0;
  std::uint64_t seed = 1;
  std::array<double, kScenarioJoints> q0_rad{};
  bool controller_gravity = true;
  std::string tool = "coupling";
  std::uint32_t rate_Hz = 500;
  std::map<std::string, std::int64_t> params;
  double arm_s = 0.3;   // the arm request (after the OptoForce's 100-sample offset at 500 Hz)
  double grab_s = 0.4;  // the hand takes the handle
  double stiffness_N_per_m = 300.0;
  double damping_N_s_per_m = 20.0;
  bool orientation = true;
  double rot_stiffness_Nm_per_rad = 2.0;
  double rot_damping_Nm_s_per_rad = 0.05;
  double max_force_N = 300.0;
  // The emulated OptoForce's noise and drift, as multiples of its defaults (optoforce_sensor.hpp).
  double sensor_noise_scale = 1.0;
  double sensor_drift_scale = 1.0;
  std::vector<UrWaypoint> path;
  std::vector<UrPush> pushes;
  std::vector<UrFault> faults;
  UrExpect expect;
};

// Reads and checks a scenario file (throws UrScenarioError).
[[nodiscard]] UrScenario load_ur_scenario(const std::string& path);

// A supervisor fault as a UR5e scenario names it: the fault_codes.hpp enumerator in kebab-case
// (sequence-gap, ft-overload-force); the code, or nothing for an unknown name. And back.
[[nodiscard]] std::optional<std::uint16_t> ur_fault_code(std::string_view kebab_name);
[[nodiscard]] std::string ur_fault_name(std::uint16_t code);
[[nodiscard]] UrScenario parse_ur_scenario(const std::string& text, const std::string& file);

}  // namespace haptos::sim::devices::rtde
