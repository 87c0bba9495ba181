// PlantState (everything that changes: joint state, time, the last step's torques and flags, the
// handle's kinematics) and PlantInput (what acts on the arm during one plant_step()).
#pragma once

#include <cstdint>

#include "haptos/model/robot_data.hpp"
#include "haptos/plant/plant_model.hpp"

namespace haptos::plant {

// Frame of PlantInput::F_ext. Either way the wrench acts at the tool (handle) origin and is the
// one the operator or environment applies ON the handle: [f; m], force in N, moment in N·m about
// the tool origin (linear on top, like the Jacobians of sim/model).
enum class WrenchFrame : std::uint8_t {
  kBase,  // base axes (what sim/operator returns)
  kTool,  // tool axes
};

struct PlantInput {
  JointVector tau_motor_Nm;  // joint side, what the amplifiers produce; saturated in the plant
  std::uint32_t brake_engaged = 0;  // bit j: joint j's brake engaged (ignored where no brake)
  Vector6 F_ext = Vector6::Zero();  // on the handle, at the tool origin (see WrenchFrame)
  WrenchFrame wrench_frame = WrenchFrame::kBase;
};

struct PlantState {
  double t_s = 0.0;
  std::uint64_t steps = 0;  // plant_step() calls so far
  JointVector q_rad;        // URDF joint positions (rad or m)
  JointVector qd_rad_per_s;

  // Of the last substep of the last plant_step() (zeros before the first):
  JointVector qdd_rad_per_s2;
  JointVector tau_motor_applied_Nm;  // after amplifier saturation
  JointVector tau_friction_Nm;       // acting on the joint (opposes motion)
  JointVector tau_brake_Nm;          // acting on the joint
  JointVector tau_stop_Nm;           // hard-stop springs, acting on the joint
  JointVector tau_ext_Nm;            // Jᵀ F_ext
  std::uint32_t saturated = 0;       // bit j: τ_motor_j was clipped in some substep of the step
  std::uint32_t stuck = 0;           // bit j: joint j held by stiction or brake at the end
  std::uint32_t at_stop = 0;         // bit j: joint j beyond its URDF limit at the end

  // Handle (tool frame) and F/T sensor frame at the current q, q̇ (refreshed by every step).
  PoseD T_base_tool;
  PoseD T_base_sensor;                    // identity when the robot has no F/T sensor
  Vector6 V_base_tool = Vector6::Zero();  // [v; ω] of the tool origin, base axes

  model::RobotDataD data;  // sim/model scratch, sized for the robot
};

// At rest at q0 (checked: n values, finite; throws std::invalid_argument otherwise).
[[nodiscard]] PlantState make_plant_state(const PlantModel& model, const JointVector& q0_rad);
// Same, with an initial velocity.
[[nodiscard]] PlantState make_plant_state(const PlantModel& model, const JointVector& q0_rad,
                                          const JointVector& qd0_rad_per_s);

// The handle: pose of the tool frame in the base, its origin's position, its rotation, and its
// twist [v; ω] in base axes. Valid after make_plant_state() and every plant_step().
[[nodiscard]] inline const PoseD& handle_pose(const PlantState& s) {
  return s.T_base_tool;
}
[[nodiscard]] inline const Eigen::Vector3d& handle_position_m(const PlantState& s) {
  return s.T_base_tool.p;
}
[[nodiscard]] inline const Eigen::Matrix3d& handle_rotation(const PlantState& s) {
  return s.T_base_tool.R;
}
[[nodiscard]] inline const Vector6& handle_twist(const PlantState& s) {
  return s.V_base_tool;
}
[[nodiscard]] inline const PoseD& sensor_pose(const PlantState& s) {
  return s.T_base_sensor;
}

// Kinetic energy ½ q̇ᵀ M(q) q̇ (with armature) and potential energy −Σ m_i gᵀ p_com_i [J]
// (gravity of the model; zero when the plant has gravity off).
[[nodiscard]] double kinetic_energy_J(const PlantModel& model, PlantState& state);
[[nodiscard]] double potential_energy_J(const PlantModel& model, PlantState& state);

}  // namespace haptos::plant
