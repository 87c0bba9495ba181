// The emulated UR5e controller's cycle (ur5e_controller.hpp).
#include "haptos/devices/rtde/ur5e_controller.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "haptos/model/crba.hpp"
#include "haptos/model/rnea.hpp"
#include "haptos/plant/plant_step.hpp"

namespace haptos::sim::devices::rtde {
namespace {

Eigen::Index ix(std::size_t j) { return static_cast<Eigen::Index>(j); }

// g(q): what the joints must supply to hold the arm still (sim/model RNEA with q̇ = q̈ = 0).
plant::JointVector gravity_Nm(Ur5eController& c) {
  const plant::JointVector zero = plant::JointVector::Zero(c.state.q_rad.size());
  plant::JointVector g(c.state.q_rad.size());
  model::rnea(c.plant.robot, c.scratch, c.state.q_rad, zero, zero, c.plant.g_base_m_per_s2, g);
  return g;
}

// The shipped program's body for one cycle (haptos_torque.script): the torque it commands, or
// false when it holds position.
bool run_program(Ur5eController& c, std::array<double, kJoints>& tau_Nm) {
  const std::size_t base = c.options.register_base;
  c.output_int[base] = c.input_int[base];
  if (c.input_int[base + 1U] != 1) {
    return false;
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    tau_Nm[j] = c.input_double[base + j];
  }
  return true;
}

}  // namespace

void protective_stop(Ur5eController& c, const std::string& why) {
  if (c.safety_mode == ur::SafetyMode::kProtectiveStop) {
    return;
  }
  c.safety_mode = ur::SafetyMode::kProtectiveStop;
  c.runtime_state = ur::RuntimeState::kStopped;
  c.watchdog_armed = false;
  c.q_hold = c.state.q_rad;
  ++c.protective_stops;
  c.stop_reason = why;
}

Ur5eController make_controller(const std::filesystem::path& models_dir,
                               const ControllerOptions& options) {
  if (options.register_base + kJoints > kRegisters) {
    throw std::invalid_argument("register base " + std::to_string(options.register_base) +
                                " leaves no room for 6 torque registers below 48");
  }
  plant::PlantModel loaded = plant::load_plant(models_dir / "ur5e.drive.toml");
  plant::PlantOptions plant_options = loaded.options;
  plant_options.friction = options.friction;
  // One integrator substep per plant_step() beyond the 10 kHz minimum: a 2 ms cycle still takes
  // 20, and the hand's 0.1 ms slices take one each.
  plant_options.substeps = 1;
  Ur5eController c;
  c.plant = plant::make_plant_model(loaded.robot, plant_options);
  c.options = options;
  if (c.plant.robot.n_joints != static_cast<int>(kJoints)) {
    throw std::invalid_argument("ur5e.drive.toml: expected 6 joints, the model has " +
                                std::to_string(c.plant.robot.n_joints));
  }
  plant::JointVector q0(ix(kJoints));
  for (std::size_t j = 0; j < kJoints; ++j) {
    q0[ix(j)] = options.q0_rad[j];
  }
  c.state = plant::make_plant_state(c.plant, q0);
  c.scratch = model::make_data(c.plant.robot);
  c.q_hold = q0;
  c.runtime_state =
      options.program_playing ? ur::RuntimeState::kPlaying : ur::RuntimeState::kStopped;
  return c;
}

void start_program(Ur5eController& c) {
  if (c.safety_mode == ur::SafetyMode::kProtectiveStop) {
    // Playing again after a protective stop is the operator's unlock + play.
    c.safety_mode = ur::SafetyMode::kNormal;
  }
  c.runtime_state = ur::RuntimeState::kPlaying;
  c.watchdog_armed = false;
}

void note_input_written(Ur5eController& c, const std::string& name) {
  const std::string watched = "input_int_register_" + std::to_string(c.options.register_base);
  if (name == watched && c.runtime_state == ur::RuntimeState::kPlaying) {
    c.watchdog_armed = true;
    c.watchdog_last_write_step = c.steps;
  }
}

double controller_time_s(const Ur5eController& c) {
  return kBootTime_s + static_cast<double>(c.steps) * kControlPeriod_s;
}

void controller_step(Ur5eController& c) {
  // rtde_set_watchdog: no write of the watched register within 1/50 s = 10 cycles.
  const auto watchdog_cycles =
      static_cast<std::uint64_t>(std::llround(1.0 / (kWatchdogMin_Hz * kControlPeriod_s)));
  if (c.runtime_state == ur::RuntimeState::kPlaying && c.watchdog_armed &&
      c.steps - c.watchdog_last_write_step > watchdog_cycles) {
    protective_stop(c, "RTDE watchdog: input_int_register_" +
                           std::to_string(c.options.register_base) + " not written for " +
                           std::to_string(c.steps - c.watchdog_last_write_step) + " cycles");
  }
  std::array<double, kJoints> tau{};
  const bool was_torque = c.torque_mode;
  c.torque_mode = c.runtime_state == ur::RuntimeState::kPlaying && run_program(c, tau);
  if (c.torque_mode) {
    for (std::size_t j = 0; j < kJoints; ++j) {
      if (!std::isfinite(tau[j]) || std::abs(tau[j]) > c.options.torque_limit_Nm[j]) {
        char why[160];
        std::snprintf(why, sizeof why, "joint %zu torque %.3f N·m beyond its %.0f N·m limit",
                      j + 1, tau[j], c.options.torque_limit_Nm[j]);
        protective_stop(c, why);
        c.torque_mode = false;
        break;
      }
    }
  }
  if (was_torque && !c.torque_mode) {
    c.q_hold = c.state.q_rad;  // position control takes over where torque control left it
  }
  const plant::JointVector g = gravity_Nm(c);
  plant::JointVector hold = plant::JointVector::Zero(ix(kJoints));
  if (!c.torque_mode) {
    constexpr double kTwoPi = 6.283185307179586;
    const double w = kTwoPi * kHoldBandwidth_Hz;
    const plant::JointVector a =
        w * w * (c.q_hold - c.state.q_rad) - 2.0 * w * c.state.qd_rad_per_s;
    hold = model::crba(c.plant.robot, c.scratch, c.state.q_rad) * a;
  }
  plant::PlantInput in;
  in.tau_motor_Nm = plant::JointVector::Zero(ix(kJoints));
  for (std::size_t j = 0; j < kJoints; ++j) {
    const Eigen::Index i = ix(j);
    if (c.torque_mode) {
      c.tau_command_Nm[j] = tau[j];
      in.tau_motor_Nm[i] = tau[j] + (c.options.gravity_by_controller ? g[i] : 0.0);
    } else {
      c.tau_command_Nm[j] = 0.0;
      in.tau_motor_Nm[i] = g[i] + hold[i];
    }
    c.tau_applied_Nm[j] = in.tau_motor_Nm[i];
    c.tau_gravity_Nm[j] = g[i];
  }
  in.F_ext = c.F_hand_base;
  in.wrench_frame = plant::WrenchFrame::kBase;
  if (c.hand) {
    for (int k = 0; k < kHandSubsteps; ++k) {
      in.F_ext = c.hand(c.state);
      static_cast<void>(plant::plant_step(c.plant, c.state, in, kControlPeriod_s / kHandSubsteps));
    }
  } else {
    static_cast<void>(plant::plant_step(c.plant, c.state, in, kControlPeriod_s));
  }
  ++c.steps;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const double limit = c.plant.robot.joints[j].qd_max;
    const double qd = c.state.qd_rad_per_s[ix(j)];
    if (limit > 0.0 && std::abs(qd) > limit) {
      char why[160];
      std::snprintf(why, sizeof why, "joint %zu speed %.3f rad/s beyond its %.3f rad/s limit",
                    j + 1, qd, limit);
      protective_stop(c, why);
    }
  }
}

}  // namespace haptos::sim::devices::rtde
