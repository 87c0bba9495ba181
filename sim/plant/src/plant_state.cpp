#include "haptos/plant/plant_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "haptos/model/crba.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/jacobian.hpp"
#include "plant_internal.hpp"

namespace haptos::plant {
namespace {

void check_vector(const PlantModel& model, const JointVector& v, const char* what) {
  const int n = model.robot.n_joints;
  if (v.size() != n) {
    throw std::invalid_argument(std::string("plant: ") + what + " has " + std::to_string(v.size()) +
                                " values, robot '" + model.robot.name + "' has " +
                                std::to_string(n) + " joints");
  }
  for (int j = 0; j < n; ++j) {
    if (!std::isfinite(v(j))) {
      throw std::invalid_argument(std::string("plant: ") + what + " of joint " +
                                  std::to_string(j + 1) + " is not finite");
    }
  }
}

}  // namespace

namespace detail {

void refresh_handle(const PlantModel& model, PlantState& state) {
  model::jacobians(model.robot, state.data, state.q_rad);
  state.T_base_tool = state.data.T_base_tool;
  state.T_base_sensor = model.robot.has_ft_sensor ? state.data.T_base_sensor : PoseD{};
  state.V_base_tool = state.data.J_base_tool * state.qd_rad_per_s;
}

std::uint32_t stop_mask(const PlantModel& model, const JointVector& q_rad) {
  std::uint32_t mask = 0;
  for (int j = 0; j < model.robot.n_joints; ++j) {
    const model::JointD& joint = model.robot.joints[static_cast<std::size_t>(j)];
    if (q_rad(j) < joint.q_min || q_rad(j) > joint.q_max) {
      mask |= 1U << static_cast<unsigned>(j);
    }
  }
  return mask;
}

}  // namespace detail

PlantState make_plant_state(const PlantModel& model, const JointVector& q0_rad) {
  return make_plant_state(model, q0_rad, JointVector::Zero(model.robot.n_joints));
}

PlantState make_plant_state(const PlantModel& model, const JointVector& q0_rad,
                            const JointVector& qd0_rad_per_s) {
  check_vector(model, q0_rad, "initial q");
  check_vector(model, qd0_rad_per_s, "initial q̇");
  const int n = model.robot.n_joints;
  PlantState s;
  s.q_rad = q0_rad;
  s.qd_rad_per_s = qd0_rad_per_s;
  for (JointVector* v : {&s.qdd_rad_per_s2, &s.tau_motor_applied_Nm, &s.tau_friction_Nm,
                         &s.tau_brake_Nm, &s.tau_stop_Nm, &s.tau_ext_Nm}) {
    *v = JointVector::Zero(n);
  }
  s.data = model::make_data(model.robot);
  s.at_stop = detail::stop_mask(model, s.q_rad);
  detail::refresh_handle(model, s);
  return s;
}

double kinetic_energy_J(const PlantModel& model, PlantState& state) {
  const JointMatrix& M = model::crba(model.robot, state.data, state.q_rad);
  return 0.5 * state.qd_rad_per_s.dot(M * state.qd_rad_per_s);
}

double potential_energy_J(const PlantModel& model, PlantState& state) {
  model::forward_kinematics(model.robot, state.data, state.q_rad);
  double U_J = 0.0;
  for (int i = 0; i < model.robot.n_joints; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const model::LinkD& link = model.robot.links[k];
    const PoseD& T = state.data.T_base_link[k];
    const Eigen::Vector3d p_com_base_m = T.R * link.com_m + T.p;
    U_J -= link.mass_kg * model.g_base_m_per_s2.dot(p_com_base_m);
  }
  return U_J;
}

}  // namespace haptos::plant
