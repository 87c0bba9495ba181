#include "haptos/plant/plant_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "haptos/model/crba.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/rnea.hpp"
#include "plant_internal.hpp"

namespace haptos::plant {
namespace {

void check_input(const PlantModel& model, const PlantInput& input) {
  const int n = model.robot.n_joints;
  if (input.tau_motor_Nm.size() != n) {
    throw std::invalid_argument("plant: tau_motor_Nm has " +
                                std::to_string(input.tau_motor_Nm.size()) + " values, robot '" +
                                model.robot.name + "' has " + std::to_string(n) + " joints");
  }
  if (!input.tau_motor_Nm.allFinite()) {
    throw std::invalid_argument("plant: tau_motor_Nm is not finite");
  }
  if (!input.F_ext.allFinite()) {
    throw std::invalid_argument("plant: F_ext is not finite");
  }
}

// Unilateral spring-damper beyond a URDF limit, pushing back only (plant_model.hpp).
double stop_torque(const PlantModel& model, int j, double q, double qd) {
  const model::JointD& joint = model.robot.joints[static_cast<std::size_t>(j)];
  const double k = model.options.stop_stiffness_Nm_per_rad;
  const double c = model.options.stop_damping_Nm_s_per_rad;
  if (q < joint.q_min) {
    return std::max(0.0, k * (joint.q_min - q) - c * qd);
  }
  if (q > joint.q_max) {
    return std::min(0.0, -k * (q - joint.q_max) - c * qd);
  }
  return 0.0;
}

}  // namespace

int substeps_for(const PlantModel& model, double dt_s) {
  // dt × rate is an integer for the usual periods (1 ms × 10 kHz); without the slack its rounding
  // error would add a substep.
  constexpr double kRoundingSlack = 1e-9;
  const double needed = std::ceil(dt_s * kMinSubstepRate_Hz - kRoundingSlack);
  const int rate_substeps = static_cast<int>(std::min(needed, static_cast<double>(kMaxSubsteps)));
  return std::clamp(std::max(model.options.substeps, rate_substeps), 1, kMaxSubsteps);
}

void plant_acceleration(const PlantModel& model, PlantState& state, const PlantInput& input,
                        double h_s, JointVector& qdd_rad_per_s2) {
  const int n = model.robot.n_joints;
  const JointVector& q = state.q_rad;
  const JointVector& qd = state.qd_rad_per_s;
  model::RobotDataD& data = state.data;

  // Amplifier saturation.
  for (int j = 0; j < n; ++j) {
    const double limit_Nm = model.torque_limit_Nm(j);
    const double tau_Nm = std::clamp(input.tau_motor_Nm(j), -limit_Nm, limit_Nm);
    if (tau_Nm != input.tau_motor_Nm(j)) {
      state.saturated |= 1U << static_cast<unsigned>(j);
    }
    state.tau_motor_applied_Nm(j) = tau_Nm;
  }

  // C(q, q̇) q̇ + g(q): the RNEA torque at q̈ = 0.
  JointVector bias_Nm(n);
  model::rnea(model.robot, data, q, qd, JointVector::Zero(n), model.g_base_m_per_s2, bias_Nm);
  const JointMatrix& M = model::crba(model.robot, data, q);
  model::jacobians(model.robot, data, q);
  const model::Jacobian& J =
      input.wrench_frame == WrenchFrame::kBase ? data.J_base_tool : data.J_tool_tool;
  state.tau_ext_Nm = J.transpose() * input.F_ext;

  std::array<detail::JointFriction, kMaxJoints> friction{};
  const std::uint32_t engaged = input.brake_engaged & model.brake_mask;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    state.tau_stop_Nm(j) = model.options.hard_stops ? stop_torque(model, j, q(j), qd(j)) : 0.0;
    const bool braked = ((engaged >> static_cast<unsigned>(j)) & 1U) != 0U;
    const double brake_Nm = braked ? model.brake_holding_Nm(j) : 0.0;
    friction[k].hold_pos_Nm = model.static_pos_Nm(j) + brake_Nm;
    friction[k].hold_neg_Nm = model.static_neg_Nm(j) + brake_Nm;
    friction[k].slip_pos_Nm = model.kinetic_pos_Nm(j) + brake_Nm;
    friction[k].slip_neg_Nm = model.kinetic_neg_Nm(j) + brake_Nm;
  }
  const JointVector viscous_Nm = -(model.viscous_Nm_s_per_rad.cwiseProduct(qd));
  const JointVector tau_known_Nm =
      state.tau_motor_applied_Nm - bias_Nm + state.tau_ext_Nm + state.tau_stop_Nm + viscous_Nm;

  JointVector tau_hold_Nm(n);
  state.stuck =
      detail::solve_with_stiction(M, tau_known_Nm, qd, friction, model.options.stick_band_rad_per_s,
                                  h_s, qdd_rad_per_s2, tau_hold_Nm);
  // Report the holding torque as Coulomb friction up to its limit, the rest as brake.
  for (int j = 0; j < n; ++j) {
    const double coulomb_Nm =
        std::clamp(tau_hold_Nm(j), -model.static_pos_Nm(j), model.static_neg_Nm(j));
    state.tau_friction_Nm(j) = viscous_Nm(j) + coulomb_Nm;
    state.tau_brake_Nm(j) = tau_hold_Nm(j) - coulomb_Nm;
  }
}

int plant_step(const PlantModel& model, PlantState& state, const PlantInput& input, double dt_s) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("plant: step dt " + std::to_string(dt_s) +
                                " s must be finite and > 0");
  }
  check_input(model, input);
  const int n = model.robot.n_joints;
  const int substeps = substeps_for(model, dt_s);
  const double h_s = dt_s / substeps;
  state.saturated = 0;
  JointVector qdd(n);
  for (int i = 0; i < substeps; ++i) {
    plant_acceleration(model, state, input, h_s, qdd);
    // Semi-implicit Euler: the updated velocity moves the position.
    state.qd_rad_per_s += h_s * qdd;
    for (int j = 0; j < n; ++j) {
      if ((state.stuck >> static_cast<unsigned>(j) & 1U) != 0U) {
        state.qd_rad_per_s(j) = 0.0;
      }
    }
    state.q_rad += h_s * state.qd_rad_per_s;
  }
  state.qdd_rad_per_s2 = qdd;
  ++state.steps;
  state.t_s += dt_s;
  state.at_stop = detail::stop_mask(model, state.q_rad);
  detail::refresh_handle(model, state);
  return substeps;
}

}  // namespace haptos::plant
