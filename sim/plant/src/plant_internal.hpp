// Helpers shared by the plant's source files; not part of the library's interface.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"

namespace haptos::plant::detail {

// Forward kinematics and tool Jacobian at state.q_rad; fills the state's handle and sensor poses
// and the handle twist J q̇.
void refresh_handle(const PlantModel& model, PlantState& state);

// Bit j set when q_j is outside [q_min, q_max] of the URDF.
[[nodiscard]] std::uint32_t stop_mask(const PlantModel& model, const JointVector& q_rad);

// The friction limits of one joint during one substep, as torques ACTING on the joint.
struct JointFriction {
  double hold_pos_Nm = 0.0;  // the most it can resist a push toward +q while stuck (>= 0)
  double hold_neg_Nm = 0.0;  // the same toward −q (>= 0)
  double slip_pos_Nm = 0.0;  // magnitude of its resistance while moving toward +q
  double slip_neg_Nm = 0.0;  // the same toward −q
};

// Solves M q̈ = tau_known + tau_hold for the accelerations and the Coulomb/brake torques
// tau_hold (acting on the joints), with the Karnopp stick band: joints with |q̇| <= band and a
// non-zero holding limit start stuck (q̈ = −q̇/h, so q̇ becomes 0 this substep); a stuck joint
// whose holding torque exceeds its limit slips with the slip torque opposing the impending motion
// (the worst one first, re-solved, at most n rounds). Moving joints get the slip torque opposing
// q̇. Returns the stuck mask.
std::uint32_t solve_with_stiction(const JointMatrix& M_kg_m2, const JointVector& tau_known_Nm,
                                  const JointVector& qd_rad_per_s,
                                  const std::array<JointFriction, kMaxJoints>& friction,
                                  double band_rad_per_s, double h_s, JointVector& qdd_rad_per_s2,
                                  JointVector& tau_hold_Nm);

}  // namespace haptos::plant::detail
