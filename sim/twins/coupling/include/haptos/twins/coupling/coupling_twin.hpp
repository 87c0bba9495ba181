// The double-precision twin of the coupling tool (firmware/tools/coupling): the same law (seed 002
// eq. 3.2-3.34), the same virtual arm (eq. 4.1-4.2, §4.4, §5.3) and the same solver switch, over
// sim/model's kinematics and dynamics (loaded from the URDF and drive file) in double precision.
// It is the reference the unit tests bound the fixed-point tool against, and the sim board's
// checks can compute expected values with it. Host side: Eigen, no allocation after make_*.
#pragma once

#include <array>

#include "haptos/model/robot_data.hpp"
#include "haptos/model/robot_model.hpp"
#include "haptos/model/types.hpp"

namespace haptos::twins::coupling {

using model::JointVector;
using model::Matrix6;
using model::PoseD;
using model::Vector6;

// Constants of the firmware tool (coupling_law.hpp, virtual_arm.hpp), restated in double.
inline constexpr double kKp_per_s2 = 110.87;  // §5.5
inline constexpr double kKd_per_s = 16.85;
inline constexpr double kRho = 0.02;                  // eq. 3.32, in Γ̂ = W Γ W
inline constexpr double kRotationLength_m = 0.03125;  // W = diag(1, 1, 1, L, L, L)
inline constexpr double kForceMax_N = 2000.0;
inline constexpr double kMomentMax_Nm = 100.0;
inline constexpr double kVirtualStepRate_Hz = 1000.0;  // h = 1 ms (§5.3)
inline constexpr double kWallX_m = 0.45;               // §4.4
inline constexpr double kWallPenetrationMax_m = 0.1;
inline constexpr double kWallForceMax_N = 1000.0;
inline constexpr double kStopOmega_rad_per_s = 100.0;
inline constexpr int kElbowJoint = 2;

struct CouplingParams {
  double gravity_scale = 1.0;
  double mass_scale = 0.25;  // §5.3
  Vector6 kp_per_s2 = Vector6::Constant(kKp_per_s2);
  Vector6 kd_per_s = Vector6::Constant(kKd_per_s);
  double wall_stiffness_N_per_m = 6000.0;  // 0: no wall
  double elbow_offset_rad = 0.0;
  double rate_Hz = 500.0;
  // false: B2 and C2 q̇2 held over a servo period's substeps, as the tool runs
  // (tools::SubstepDynamics::kHeld); true: renewed at each substep (the exact ZOH of eq. 4.2).
  bool renew_substep_dynamics = false;
};

// One arm's terms of eq. 3.34 (see coupling_law.hpp).
struct ArmTermsD {
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::ColMajor, model::kMaxJoints, 6> minv_jt;
  Matrix6 gamma = Matrix6::Zero();
  Vector6 a = Vector6::Zero();
};

// data holds the arm's kinematics (jacobians, jacobian_dot_qd), tau_velocity_Nm (C q̇ unscaled)
// and the mass matrix M (already scaled for the virtual arm) in M_kg_m2.
[[nodiscard]] ArmTermsD arm_terms(const model::RobotDataD& data, const JointVector& qd,
                                  const JointVector& tau_ext_Nm, double velocity_scale,
                                  const JointVector& mu);

struct OffsetsD {
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  Eigen::Matrix3d dR = Eigen::Matrix3d::Identity();
};
[[nodiscard]] OffsetsD offsets_from(const PoseD& T1, const PoseD& T2);
[[nodiscard]] Vector6 constraint_error(const PoseD& T1, const PoseD& T2, const OffsetsD& o);

struct SolutionD {
  Vector6 u = Vector6::Zero();
  double cond_estimate = 0.0;  // max D / min D of the power-of-two-equilibrated LDLᵀ of Γ̂
  bool clipped = false;
};
[[nodiscard]] SolutionD solve_coupling(const Matrix6& gamma, const Vector6& b);

// The virtual arm and the constraint offsets.
struct CouplingTwin {
  model::RobotModelD robot;
  CouplingParams params;
  JointVector q2;
  JointVector qd2;
  OffsetsD offsets;
  model::RobotDataD d1;  // scratch for the real arm
  model::RobotDataD d2;  // the virtual arm's kinematics and dynamics
};

[[nodiscard]] CouplingTwin make_twin(const model::RobotModelD& robot, const CouplingParams& p);

// What one cycle computed (the tool's state words in SI units).
struct CycleD {
  JointVector tau1_Nm;  // the master's command, gravity compensation included
  Vector6 e = Vector6::Zero();
  Vector6 ydot = Vector6::Zero();
  SolutionD solution;
  Vector6 a1 = Vector6::Zero();
  Vector6 a2 = Vector6::Zero();
  Matrix6 gamma = Matrix6::Zero();
  double penetration_m = 0.0;
  Vector6 h_wall = Vector6::Zero();
};

// Re-anchors the virtual arm to the real one (q2 = q1 + elbow offset, q̇2 = q̇1, offsets).
void anchor(CouplingTwin& t, const JointVector& q1, const JointVector& qd1);

// One servo cycle: the real arm at (q1, q̇1) with the hand's wrench h1 at its tool point (base
// axes); torque_on false re-anchors and leaves the virtual arm where it is.
[[nodiscard]] CycleD coupling_step(CouplingTwin& t, const JointVector& q1, const JointVector& qd1,
                                   const Vector6& h1_tool_base, bool torque_on);

}  // namespace haptos::twins::coupling
