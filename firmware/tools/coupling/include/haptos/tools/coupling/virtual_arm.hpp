// The virtual arm of the coupling (seed 002 §4.4, §5.3): the same robot as the real one, every
// link's mass and inertia scaled by s (25 % in the thesis), integrated inside the firmware.
//
// Scaling every link's mass, first moment and rotational inertia by s scales the rigid-body
// M(q), C(q, q̇) q̇ and g(q) by s exactly (each is linear in the inertial parameters), so the
// generated model serves with its results times s; the drives' armature is not a link property
// and is added unscaled: B2 = s M_rigid + diag(G² Jm). Gravity is left out (§3.3: the regulator
// sees no potential energy — the virtual arm floats as the compensated real one does).
//
// Dynamics (eq. 4.1 without g):  q̈ = B2⁻¹ (τ + J2ᵀ h_wall + τ_stop - s C(q, q̇) q̇ - μ q̇)
// Integration (eq. 4.2, zero-order hold of q̈ over h):
//   q_{k+1} = q_k + h q̇_k + h²/2 q̈_k,   q̇_{k+1} = q̇_k + h q̈_k
// with h = 1 ms (§5.3), i.e. ceil(T / 1 ms) substeps per servo period T: two at the UR5e's 500 Hz.
// The smooth dynamics terms B2(q) and C(q, q̇) q̇ are held over the servo period (evaluated once,
// at the period's start, as the law's Γ and A2 are), and only the stiff ones, the kinematics the
// wall and the stops act through, are re-evaluated at each substep (virtual_arm_kinematics). B2
// moves by |∂B/∂q| |q̇| h per substep: at the UR5e's 1-2 rad/s of a fast hand move, 1e-3 of B2 per
// ms, so q̈ of the later substeps is off by that fraction (times C's like change); the double twin
// bounds what it does to the coupling in closed loop (tests/unit/sim/twins/coupling).
//
// Virtual wall (§4.4): the plane x = 0.45 m of the base, normal -x; beyond it the tool point is
// pushed back by F = -(k δ + b δ̇) along x (pushing only), δ = x - 0.45 m, k = 6000 N/m. The thesis
// rendered k alone; a sampled spring adds energy unless the rendered damping covers the hold
// (Colgate & Schenkel 1997: b > k T / 2 at period T, wall_tool.hpp), and here both the real arm's
// 2 ms command hold and the virtual arm's 1 ms integration hold act, so b = k T (twice the bound).
//
// Joint stops (§6.4, the virtual arm's own physical limits): beyond a URDF joint limit a
// spring-damper pushes back (never pulls), stiffness B2_jj ω² and damping 2 B2_jj ω (critically
// damped on the joint's own inertia) with ω = 100 rad/s: ω h = 0.1 keeps the explicit hold stable.
// The reach limit needs nothing: the stretched arm's kinematics is the limit.
//
// Formats: q Q28 rad, q̇ Q24 rad/s (robot formats), q̈ Q16 (±32768 rad/s², 1.5e-5: the light
// wrist's accelerations), h and s Q30, wall force QForce (Q19 N).
#pragma once

#include <cstddef>
#include <cstdint>

#include "haptos/fx/q.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"

namespace haptos::tools::coupling {

using robot::JointArray;
using QVirtualAcc = fx::Q<16>;
using QScale = fx::Q<30>;

// §5.3: h = 0.001 s.
inline constexpr std::uint32_t kVirtualStepRate_Hz = 1000;
// Substeps per servo period are bounded (a 1 kHz servo takes one; the slowest rate, 1 Hz, would
// take 1000 — the runtime allows 1-4 kHz, the UR5e runs at 500 Hz).
inline constexpr std::uint32_t kMaxVirtualSubsteps = 8;
// §5.3: the virtual arm's mass parameters at 25 % of the real robot's.
inline constexpr double kMassScaleDefault = 0.25;
// §4.4.
inline constexpr double kWallX_m = 0.45;
inline constexpr std::int32_t kWallStiffnessDefault_N_per_m = 6'000;
// Wall force cap: as the wall tool's, it keeps the law inside its format when the arm starts deep
// inside the wall.
inline constexpr double kWallForceMax_N = 1000.0;
// Joint-stop natural frequency on the joint's own inertia.
inline constexpr double kStopOmega_rad_per_s = 100.0;

struct VirtualArmConfig {
  QScale mass_scale = QScale::from_double(kMassScaleDefault);  // s
  std::int32_t wall_stiffness_N_per_m = kWallStiffnessDefault_N_per_m;  // 0: no wall
  std::uint32_t rate_Hz = 0;                      // servo rate (the wall's damping b = k / rate)
  JointArray<robot::QDamping> mu{};               // joint damping, N·m·s/rad
};

// What the virtual arm's environment does to it this substep.
struct VirtualContact {
  robot::Wrench h_wall{};                 // on the tool point, base axes
  robot::QPos penetration_m{};            // δ (0 outside)
  JointArray<robot::QTorque> tau_stop{};  // joint stops
  bool at_stop = false;                   // some joint beyond its limit
};

// At data.q, data.qd: the kinematics (forward_kinematics, jacobians, and jacobian_dot_qd when
// with_jdot), B2 = s M_rigid + armature factored in data.M_ldlt, C(q, q̇) q̇ unscaled in
// data.tau_velocity_Nm, and the contact forces.
void virtual_arm_prepare(const robot::RobotModel& model, const VirtualArmConfig& cfg,
                         robot::RobotData& data, bool with_jdot, VirtualContact& contact) noexcept;

// At a later substep of the same servo period: the kinematics (forward_kinematics, jacobians) and
// the contact forces at data.q, data.qd; B2's factor and C q̇ stay those of the last
// virtual_arm_prepare (held over the period, see above).
void virtual_arm_kinematics(const robot::RobotModel& model, const VirtualArmConfig& cfg,
                            robot::RobotData& data, VirtualContact& contact) noexcept;

// The joint-space external torque of a contact: J2ᵀ h_wall + τ_stop.
void contact_torque(const robot::RobotModel& model, const robot::RobotData& data,
                    const VirtualContact& contact, JointArray<robot::QTorque>& tau_Nm) noexcept;

// One ZOH step of h_s (eq. 4.2) after virtual_arm_prepare, with tau_drive_Nm the coupling torque
// J2ᵀ u: data.q and data.qd move; q̈ is returned (data.qdd's Q20 would not hold a light wrist's).
JointArray<QVirtualAcc> virtual_arm_advance(const robot::RobotModel& model,
                                            const VirtualArmConfig& cfg, robot::RobotData& data,
                                            const VirtualContact& contact,
                                            const JointArray<robot::QTorque>& tau_drive_Nm,
                                            fx::Q<30> h_s) noexcept;

// Substeps per servo period: ceil(kVirtualStepRate_Hz / rate), 1 .. kMaxVirtualSubsteps.
[[nodiscard]] std::uint32_t virtual_substeps(std::uint32_t rate_Hz) noexcept;

}  // namespace haptos::tools::coupling
