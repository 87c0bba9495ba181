// The master-slave coupling law of seed 002 ch. 3: two arms held together by virtual kinematic
// constraints. Arm 1 is the real arm (the master the hand moves), arm 2 the virtual one.
//
//   constraint   p2 - p1 = Δp,  R1ᵀ R2 = ΔR                                   (eq. 3.2)
//   velocity     G q̇ = 0,  G = [-J1, J2],  ẏ = G q̇ = [v2 - v1; ω2 - ω1]       (eq. 3.4-3.7)
//   error        e = [p2 - (p1 + Δp); 2 ε],  ε = vec(quat(R2 (R1 ΔR)ᵀ))       (eq. 3.23-3.27)
//   Γ = G M⁻¹ Gᵀ = J1 B1⁻¹ J1ᵀ + J2 B2⁻¹ J2ᵀ                                 (eq. 3.18)
//   A_i = J_i B_i⁻¹ (C_i q̇_i - J_iᵀ h_i + μ_i q̇_i) - J̇_i q̇_i                 (eq. 3.34, the OCR's
//         "J_i q̇_i" is J̇_i q̇_i: it is the Ġ q̇ of eq. 3.18-3.19)
//   u = Γ⁻¹ (-A1 + A2 - Kd ẏ - Kp e)                                         (eq. 3.21, 3.34)
//   τ = Gᵀ u:  τ1 = -J1ᵀ u,  τ2 = J2ᵀ u                                      (eq. 3.22)
// J the geometric Jacobians of the tool point in base axes, [linear; angular] rows, h_i the
// external wrench on arm i at its tool point (base axes, about the tool point: the hand's on arm 1,
// the virtual wall's on arm 2), B_i the mass matrices, gravity left out (§3.3: the regulator sees
// no potential energy; the real arm's gravity is compensated separately). With it the constraint
// error obeys ë + Kd ė + Kp e = 0 (eq. 3.28).
//
// Γ⁻¹ is the damped pseudo-inverse Γᵀ (Γ Γᵀ + ρ² I)⁻¹ of eq. 3.32 on every cycle (fx/dls.hpp),
// taken in a unit-consistent metric: Γ's rows and columns mix m/s² with rad/s² and N with N·m, so
// its moment rows and columns are scaled by a length L (Γ̂ = W Γ W, b̂ = W b, u = W û with
// W = diag(1, 1, 1, L, L, L)). With L = 1/32 m (about the UR5e wrist's radius of gyration) the
// rotational block of Γ̂ is as large as the translational one (1-20 1/kg at 25 % mass), and
// ρ = 0.02 (1/kg) damps only directions whose singular value approaches it: at the stretched arm
// (both arms singular along the arm, σ → 0) |û| stays below |b̂| / (2ρ); the double twin applies
// the same damping, and the closed-loop tests bound what it costs (tests/unit/sim/twins/coupling).
// The condition estimate reported is max D / min D of Γ̂'s LDLᵀ factor (fx/ldlt.hpp).

// Formats (range, resolution). Everything of Γ is formed in the metric W directly: the moment rows
// of J are scaled by L (an exact shift of Q28), so
//   X̂ = B⁻¹ (W J)ᵀ   rad/(kg·m): Q18 (±8192, 3.8e-6); B's smallest eigenvalue (the UR5e's wrist 3,
//                     2.6e-4 kg·m², 6.4e-5 at 25 %) times the lever or L gives at most 1e3 at 25 %,
//                     5e3 at the 5 % minimum scale.
//   Γ̂ = (W J) X̂    1/kg: Q20 (±2048, 9.5e-7); its entries stay below 100.
//   Â = (W J) B⁻¹ w - W J̇ q̇ = X̂ᵀ w - W J̇ q̇, b̂, Kp e, Kd ẏ: m/s² (and L rad/s²): Q16 (±32768,
//                     1.5e-5): a 1000 N wall force on the 25 % arm's lightest direction is 2e4.
//   û: Q12 (±524288, 2.4e-4); u = W û: N, N·m (L 2.4e-4 = 7.5e-6 N·m), clamped to
//   kForceMax_N / kMomentMax_Nm before it becomes a QForce (Q19) wrench.
//   e: Q28 (m, and 2ε in [-2, 2]); ẏ: QVel (Q23, m/s, rad/s); gains: Q16 (1/s², 1/s).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/ldlt.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/robot/pose.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"

namespace haptos::tools::coupling {

using robot::JointArray;
using robot::kCartesianDim;
using robot::kMaxJoints;

using QGamma = fx::Q<20>;
using QCartAcc = fx::Q<16>;
using QMinvJt = fx::Q<18>;
using QWrenchWide = fx::Q<12>;
using QError = fx::Q<28>;
using QGain = fx::Q<16>;

using CartVec = fx::Vec<kCartesianDim, QCartAcc>;  // in the metric W (b̂, Â)
using GammaMat = fx::Mat<kCartesianDim, kCartesianDim, QGamma>;  // Γ̂
// X̂ = B⁻¹ (W J)ᵀ: row = joint, column = constraint direction.
using MinvJt = fx::Mat<kMaxJoints, kCartesianDim, QMinvJt>;

// Linear and angular rows of a 6-vector.
inline constexpr std::size_t kLinearRows = 3;

// Seed 002 §5.5 (eq. 5.2): a 0.5 s settling time gave k_p = 110.87 1/s², k_d = 16.85 1/s for
// every direction, translational and rotational alike.
inline constexpr double kKp_per_s2 = 110.87;
inline constexpr double kKd_per_s = 16.85;

// The damped pseudo-inverse's ρ (eq. 3.32, "ρ ≪ 1") in Γ̂'s units (1/kg), and the length L of
// the metric (a power of two: the scaling is an exact shift).
inline constexpr double kRho = 0.02;
inline constexpr int kRotationLengthLog2 = -5;  // L = 2^-5 m = 31.25 mm
// Above this condition estimate Γ counts as near singular (state flag).
inline constexpr std::int32_t kCondNearSingular = 10'000;
// u beyond this is clipped (N in the linear rows, N·m in the angular ones): ten times the
// OptoForce HEX-E's ±200 N / ±10 N·m capacity (seed 002 Table 5.1), far above anything the UR5e's
// 150 N·m joints can resist, and within QForce (±4096).
inline constexpr double kForceMax_N = 2000.0;
inline constexpr double kMomentMax_Nm = 100.0;

struct CouplingGains {
  std::array<QGain, kCartesianDim> kp_per_s2{};  // x, y, z, rx, ry, rz (base axes)
  std::array<QGain, kCartesianDim> kd_per_s{};
};

// The default gains of §5.5 on every axis.
[[nodiscard]] CouplingGains default_gains() noexcept;

// One arm's terms after its kinematics and dynamics are computed in `data` (forward_kinematics,
// jacobians, jacobian_dot_qd, crba + mass_factor, velocity_torque for C q̇), in the metric W:
// X̂ = B⁻¹ (W J)ᵀ, Γ̂_i = W J B⁻¹ Jᵀ W and Â_i = W A_i of eq. 3.34.
struct ArmTerms {
  MinvJt minv_jt{};
  GammaMat gamma{};
  CartVec a{};
};

// tau_ext_Nm: every external joint torque on the arm, Jᵀ h of its tool-point wrench included
// (the "τ from outside sources" of §3.7: the virtual arm's joint stops go here); velocity_scale
// multiplies data.tau_velocity_Nm (the virtual arm's C is s C(q, q̇)); mu the joint damping
// (N·m·s/rad) the arm has beyond its compensation.
void arm_terms(const robot::RobotModel& model, const robot::RobotData& data,
               const JointArray<robot::QTorque>& tau_ext_Nm, fx::Q<30> velocity_scale,
               const JointArray<robot::QDamping>& mu, ArmTerms& out) noexcept;

// The constraint's geometric offsets (eq. 3.2) from the two arms' start poses.
struct CouplingOffsets {
  robot::Vec3<robot::QPos> dp_base_m{};  // Δp = p2 - p1, base axes
  fx::Rot3 dR = fx::Rot3::identity();    // ΔR = R1ᵀ R2
};
[[nodiscard]] CouplingOffsets offsets_from(const robot::Pose& T1, const robot::Pose& T2) noexcept;

// e = [p2 - (p1 + Δp); 2 vec(quat(R2 (R1 ΔR)ᵀ))] (eq. 3.24-3.27, ε by Shepperd's method and the
// short way as in robot/rotation_error.hpp).
[[nodiscard]] fx::Vec<kCartesianDim, QError> constraint_error(const robot::Pose& T1,
                                                              const robot::Pose& T2,
                                                              const CouplingOffsets& o) noexcept;

// ẏ = J2 q̇2 - J1 q̇1: the difference of the tool twists [v; ω].
[[nodiscard]] fx::Vec<kCartesianDim, robot::QVel> constraint_rate(
    const robot::RobotData& arm1, const robot::RobotData& arm2) noexcept;

struct CouplingSolution {
  robot::Wrench u{};                        // eq. 3.21, N and N·m, clipped to kForce/MomentMax
  std::int32_t cond_estimate = 0;  // max D / min D of Γ̂'s LDLᵀ factor (2^31 - 1: not factorable)
  bool clipped = false;            // u reached kForceMax_N or kMomentMax_Nm
};

// u = Γ⁻¹ (-A1 + A2 - Kd ẏ - Kp e) with Γ = Γ1 + Γ2, Γ⁻¹ the damped pseudo-inverse above.
[[nodiscard]] CouplingSolution solve_coupling(const ArmTerms& arm1, const ArmTerms& arm2,
                                              const fx::Vec<kCartesianDim, QError>& e,
                                              const fx::Vec<kCartesianDim, robot::QVel>& ydot,
                                              const CouplingGains& gains) noexcept;

// τ = sign Jᵀ u over the model's joints (eq. 3.22: sign -1 for arm 1, +1 for arm 2).
void constraint_torque(const robot::RobotModel& model, const robot::Jacobian& J,
                       const robot::Wrench& u, bool negate,
                       JointArray<robot::QTorque>& tau_Nm) noexcept;

}  // namespace haptos::tools::coupling
