// M⁻¹ v through M = L D Lᵀ, with the fixed-point core's LDLᵀ (fx/ldlt.hpp: no square roots, rows
// scaled by powers of two, so the answer keeps its relative accuracy whatever the units and the
// condition of M). For the shipped robots' 3 and 6 joints the factor also keeps L and the solve
// substitutes through it in one fixed scale (fx/ldlt_shared.hpp), falling back to ldlt.hpp's
// block-floating-point solve when a system outgrows that scale.
#pragma once

#include <cstddef>

#include "haptos/fx/ldlt.hpp"
#include "haptos/fx/ldlt_shared.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"

namespace haptos::robot {

// The joint counts the factor and the solve are compiled for with loops of known length (the
// generated models: PUMA 560 and UR5e have six joints, the PHANToM three); any other count takes
// the run-time loops, with the same results.
inline constexpr std::size_t kArmJoints = 6;
inline constexpr std::size_t kPositionerJoints = 3;

// After crba(): factors the model's n x n block of data.M_kg_m2 into data.M_ldlt (the leading
// block of the kMaxJoints storage: a 3-joint arm costs a 3x3 factorisation). kOk, or why not
// (then fx::Status::kSingular is raised and mass_solve() gives zero).
fx::SolveStatus mass_factor(const RobotModel& model, RobotData& data);

// x = M⁻¹ v with the factor of the last mass_factor(), in the format QOut (v in any format:
// torques for accelerations, Jacobian columns for operational-space terms). Entries of v past
// n_joints are not read; those of x are zero.
template <fx::QFormat QOut, int kF>
fx::SolveStatus mass_solve(const RobotModel& model, const RobotData& data,
                           const JointArray<fx::Q<kF>>& v, JointArray<QOut>& x) {
  static_cast<void>(model);  // the factor knows its block: data.M_ldlt.n == n_joints
  // v and x are solved in place, without a copy into an fx::Vec and back (ldlt.hpp).
  switch (data.M_ldlt.n) {  // the same solution, in loops unrolled for the shipped robots' sizes
    case kArmJoints:
      return fx::ldlt_solve_with_l(data.M_ldlt, v, fx::Dim<kArmJoints>{}, x);
    case kPositionerJoints:
      return fx::ldlt_solve_with_l(data.M_ldlt, v, fx::Dim<kPositionerJoints>{}, x);
    default:
      return fx::ldlt_solve(data.M_ldlt, v, x);
  }
}

// The joint accelerations a torque produces: q̈ = M⁻¹ tau.
inline fx::SolveStatus joint_acceleration(const RobotModel& model, const RobotData& data,
                                          const JointArray<QTorque>& tau_Nm,
                                          JointArray<QJointAcc>& qdd) {
  return mass_solve(model, data, tau_Nm, qdd);
}

}  // namespace haptos::robot
