// The emulated UR5e controller behind the RTDE server (sim/devices/rtde/README.md): the arm
// (sim/plant with shared/models/ur5e), the general-purpose registers, robot and safety modes,
// the controller's own protections, and the behaviour of the shipped URScript program
// (boards/ur5e/urscript/haptos_torque.script) — one 2 ms control cycle per controller_step().
//
// The program, every cycle while it plays: echo input_int_register_<base> into
// output_int_register_<base>; if input_int_register_<base+1> == 1 apply the six torques of
// input_double_register_<base..base+5> with direct_torque (plus the controller's gravity
// compensation, as on the real arm — optional here so that the firmware's own g(q) can be tested);
// otherwise hold the arm in position control. Its rtde_set_watchdog("input_int_register_<base>",
// 50 Hz) stops it when that register is not written for 1/50 s; the emulator reports the stop as
// a protective stop. The controller protective-stops on a commanded torque beyond
// 150/150/150/28/28/28 N·m (rtde.md, the UR5e's joint torque limits) or a joint faster than its
// URDF velocity limit.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "haptos/boards/ur5e/rtde_types.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"

namespace haptos::sim::devices::rtde {

namespace ur = boards::ur5e;

inline constexpr std::size_t kJoints = 6;
inline constexpr std::size_t kRegisters = 48;          // rtde.md §6: registers 0..47
inline constexpr double kControlPeriod_s = 0.002;      // rtde.md §5: 500 Hz
// URCL's boot check wants a controller that has been up for > 40 s (rtde.md §3.6).
inline constexpr double kBootTime_s = 100.0;
inline constexpr double kWatchdogMin_Hz = 50.0;        // the shipped program's watchdog
// Position hold when the program does not command torque (the controller's position control):
// computed torque τ = g + M(q) (ω² e − 2 ω q̇), critically damped at 10 Hz — ω T = 0.13 at the
// 2 ms cycle, well inside the zero-order hold's stability bound.
inline constexpr double kHoldBandwidth_Hz = 10.0;
// The deadman switch of the handle is wired to standard digital input 0 (boards/ur5e README).
inline constexpr std::uint32_t kDeadmanInputBit = 0;
// A hand on the handle (Ur5eController::hand) is evaluated this often per 2 ms cycle: at the
// plant's 10 kHz, as a hand acts continuously (its damper on the UR5e's light wrist, 2.6e-4 kg·m²
// about the last axis, would be an explicit 2 ms damper otherwise).
inline constexpr int kHandSubsteps = 20;

struct ControllerOptions {
  ur::ControllerVersion version{5, 23, 0, 0};
  bool gravity_by_controller = true;  // direct_torque adds g(q) (rtde.md §10); false: it does not
  bool program_playing = true;        // the program runs from the start; false: wait for upload
  std::array<double, kJoints> torque_limit_Nm{150.0, 150.0, 150.0, 28.0, 28.0, 28.0};
  std::uint32_t register_base = 24;
  bool deadman_held = true;
  std::array<double, kJoints> q0_rad{0.0, -1.5707963267948966, 1.5707963267948966,
                                     -1.5707963267948966, -1.5707963267948966, 0.0};
  bool friction = true;  // the plant's joint friction
};

struct Ur5eController {
  plant::PlantModel plant;
  plant::PlantState state;
  model::RobotDataD scratch;
  ControllerOptions options;
  std::uint64_t steps = 0;
  ur::RobotMode robot_mode = ur::RobotMode::kRunning;
  ur::SafetyMode safety_mode = ur::SafetyMode::kNormal;
  ur::RuntimeState runtime_state = ur::RuntimeState::kStopped;
  std::array<std::int32_t, kRegisters> input_int{};
  std::array<double, kRegisters> input_double{};
  std::array<std::int32_t, kRegisters> output_int{};
  std::array<double, kRegisters> output_double{};
  // Watchdog: armed by the first write of the watched register after the program started.
  bool watchdog_armed = false;
  std::uint64_t watchdog_last_write_step = 0;
  bool torque_mode = false;                      // direct_torque was called this cycle
  std::array<double, kJoints> tau_command_Nm{};  // the program's torque (without gravity)
  std::array<double, kJoints> tau_applied_Nm{};  // what the motors were told
  std::array<double, kJoints> tau_gravity_Nm{};  // g(q) at the state the step started from
  plant::JointVector q_hold;
  // The operator's wrench on the handle (base axes, about the tool point), held over the next
  // cycle (haptos-ursim --scenario sets it every cycle from sim/operator's hand).
  model::Vector6 F_hand_base = model::Vector6::Zero();
  // When set, the hand's wrench at the plant's state (same frame as F_hand_base), re-evaluated
  // every 1/kHandSubsteps of the cycle instead of holding F_hand_base.
  std::function<model::Vector6(const plant::PlantState&)> hand;
  std::uint64_t protective_stops = 0;
  std::string stop_reason;  // why the last protective stop happened (one line)
};

// Loads models_dir/ur5e.drive.toml and puts the arm at rest at options.q0_rad. Throws
// std::invalid_argument / model errors with one line.
[[nodiscard]] Ur5eController make_controller(const std::filesystem::path& models_dir,
                                             const ControllerOptions& options);

// One 2 ms control cycle: the program, the protections, the plant.
void controller_step(Ur5eController& c);

// A protective stop (the program stops, position control holds the arm where it is); `why` is
// the one line the summary gives. A second stop while stopped changes nothing.
void protective_stop(Ur5eController& c, const std::string& why);

// The program was handed to the controller (primary/secondary upload): it starts playing.
void start_program(Ur5eController& c);

// An input variable was written by a client this cycle (rtde_set_watchdog counts the writes).
void note_input_written(Ur5eController& c, const std::string& name);

// Seconds since the controller "booted" (the RTDE `timestamp`).
[[nodiscard]] double controller_time_s(const Ur5eController& c);

}  // namespace haptos::sim::devices::rtde
