// The virtual object's surface as an implicit function of the joint angles, φ(q) = 0 (seed 001
// eq. 2, seed 003 eq. 2): φ > 0 outside (free space), φ < 0 inside (deformation), every φ here in
// metres with a unit Cartesian gradient, so the constraint multiplier is the normal force in N.
//
//   kSeedPlane  φ(q) = l2 − l2 cos q3 + l1 sin q2 − y0   (seed 003 §6.1, l1 = l2 = 139.7 mm, q3 the
//               absolute elbow angle = URDF joint2 + joint3). In the URDF base frame this is
//               z + l2 − y0: a horizontal plane y0 − l2 below the shoulder (seed frame y_s = z +
//               l2). Its gradient is analytic: ∂φ/∂(j1, j2, j3) = (0, l1 c2 + l2 s3, l2 s3).
//   kPlane      φ = n·p − d (unit normal n from the ‰ vector, offset d), p the tip (FK).
//   kSphere     φ = |p − c| − R, gradient u = (p − c)/|p − c|.
//
// With J the tip's linear Jacobian and a = J q̈ + J̇ q̇ its acceleration (robot library):
//   φ̇ = J_φ q̇,  J_φ = nᵀ J (plane), uᵀ J (sphere)
//   φ̈ = J_φ q̈ + J̇_φ q̇,  J̇_φ q̇ = n·(J̇ q̇) (plane),  u·(J̇ q̇) + (|v|² − (u·v)²)/|p − c| (sphere),
//        −l1 s2 q̇2² + l2 c3 q̇3² (seed plane, q̇3 = q̇_j2 + q̇_j3).
//
// Formats: φ QPos (Q28 m, ±8 m, 3.7e-9 m); J_φ QJac (Q28 m/rad); φ̇ QPhiRate (Q28 m/s, the tip stays
// below 8 m/s: 0.28 m × 46 rad/s = 13 m/s only at every velocity limit at once, clipped and
// flagged); J̇_φ q̇ QPhiAcc (Q16 m/s², ±32768). The unit normal Q30.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"

namespace haptos::tools::phantom {

using robot::JointArray;
using robot::QJac;
using robot::QJointPos;
using robot::QJointVel;
using robot::QPos;
using QPhiRate = fx::Q<28>;
using QPhiAcc = fx::Q<16>;
using QUnit = fx::Q<30>;

// l1 = l2 = 139.7 mm (seed 003 §6.1; robot-models.md: PHANToM 1.0A).
inline constexpr double kL1_m = 0.1397;
inline constexpr double kL2_m = 0.1397;
inline constexpr std::size_t kPhantomJoints = 3;

enum class Shape : std::int32_t { kSeedPlane = 0, kPlane = 1, kSphere = 2 };

struct ConstraintParams {
  Shape shape = Shape::kSeedPlane;
  QPos level_m{};               // y0 (seed plane), d (plane), R (sphere)
  fx::Vec<3, QUnit> normal{};   // plane: unit normal
  fx::Vec<3, QPos> centre_m{};  // sphere: centre, base frame
};

struct ConstraintEval {
  QPos phi_m{};
  fx::Vec<3, QJac> J_phi{};  // ∂φ/∂q of the three joints, m/rad
  QPhiRate phi_dot_m_per_s{};
  QPhiAcc Jdot_phi_qd_m_per_s2{};
  fx::Vec<3, QUnit> n_base{};  // unit outward normal at the tip, base frame
};

// After forward_kinematics, jacobians and jacobian_dot_qd on `data` (at data.q, data.qd).
[[nodiscard]] ConstraintEval evaluate_constraint(const ConstraintParams& c,
                                                 const robot::RobotData& data) noexcept;

// The seed's φ(q) of 003 §6.1 straight from the joint angles (the reference evaluate_constraint's
// kSeedPlane is checked against).
[[nodiscard]] QPos seed_plane_phi(const JointArray<QJointPos>& q_rad, QPos y0_m) noexcept;

}  // namespace haptos::tools::phantom
