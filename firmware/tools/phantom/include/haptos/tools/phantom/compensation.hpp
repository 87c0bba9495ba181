// Gravity and friction compensation for the PHANToM tools while they render a constraint: the
// gravity tool's law (gravity_tool.hpp, seed 001 eq. 4: τ = g(q) + B q̇, plus its smoothed Coulomb
// part), reused term by term with two inputs of its own:
//   q̇        the tools' 100 Hz velocity (tip_velocity.hpp), not the 20 Hz estimate: at an
//            object's 5 Hz the estimate's lag (14°) puts the velocity-directed Coulomb part on
//            the wrong side of each reversal for 8 ms;
//   drive_j   the direction joint j is driven in, from the joint ACCELERATION the tool's torque
//            produces, M_jj (M⁻¹ τ_tool)_j, not τ_tool,j's own sign: on the PHANToM a normal force
//            on the seed plane is mostly joint 2's torque (l1 c2 + l2 s3 against l2 s3 on joint 3),
//            and through M's coupling joint 3 moves against the sign of its own small torque —
//            the gravity tool's sign rule then adds joint 3's Coulomb level with the friction
//            instead of against it (measured: the released object oscillated at 0.80 of √(k/m)).
#pragma once

#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/tools/gravity_tool.hpp"

namespace haptos::tools::phantom {

// τ += s_g g(q) + friction_compensation(q̇_j, drive_j) for the robot's joints. After mass_factor on
// in.robot_data when factored is true; otherwise drive_j = τ_tool,j (the gravity tool's rule).
void add_constrained_compensation(const ToolInput& in, const Compensation& c,
                                  const JointArray<runtime::QJointVel>& qd_rad_per_s, bool factored,
                                  JointArray<QTorque>& tau_Nm) noexcept;

}  // namespace haptos::tools::phantom
