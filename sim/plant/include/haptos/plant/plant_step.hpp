// The plant's equations of motion and their integration.
//
//   M(q) q̈ = τ_motor − τ_friction(q̇) − C(q, q̇) q̇ − g(q) + Jᵀ F_ext + τ_stop(q, q̇) + τ_brake
//
// M with the motors' armature G² Jm on the diagonal (sim/model crba), g and C q̇ by RNEA, J the
// tool Jacobian of sim/model (base or tool axes to match F_ext). τ_motor is clipped to the drive
// file's torque limit (amplifier saturation). Friction: viscous + Coulomb (drive file, joint side)
// while |q̇_j| > the stick band; inside the band the joint is STUCK (Karnopp 1985) if the torque
// needed to keep it still — solved from the coupled equations with every stuck joint's q̈ fixed
// so that its velocity becomes exactly 0 in this substep — is within its static limit
// (stiction + engaged brake). A joint whose holding torque would exceed the limit slips, with the
// friction (and brake) torque at the limit opposing the impending motion; the stuck set is
// re-solved (at most n rounds). This neither chatters at q̇ ≈ 0 nor lets a held joint creep.
// An engaged brake outside the band acts as kinetic friction of its holding torque.
//
// Integrator: semi-implicit (symplectic) Euler — q̇ += h q̈(q, q̇); q += h q̇ — first order, with
// bounded energy error for conservative motion; h = dt / substeps, at least kMinSubstepRate_Hz.
#pragma once

#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"

namespace haptos::plant {

// Advances the state by dt_s (> 0, finite) with the input held constant; returns the number of
// substeps taken. Throws std::invalid_argument on a bad dt or a non-finite input.
int plant_step(const PlantModel& model, PlantState& state, const PlantInput& input, double dt_s);

// The substep count plant_step() uses for dt_s: max(options.substeps, ⌈dt_s·kMinSubstepRate_Hz⌉).
[[nodiscard]] int substeps_for(const PlantModel& model, double dt_s);

// q̈ at the current state for the input, the function plant_step() integrates; h_s is the substep
// the stuck joints' velocity is cancelled over. Fills the state's last-step torque fields and
// stuck/saturated masks for this evaluation; does not move the state.
void plant_acceleration(const PlantModel& model, PlantState& state, const PlantInput& input,
                        double h_s, JointVector& qdd_rad_per_s2);

}  // namespace haptos::plant
