// Simultaneous force–position control for constrained motion (seed 003 §5.2, eq. 16–17; seed 001
// §IV-B, eq. 15), the guidance law while the trainee's tip is on the object (phases b and c of
// 003 §5.3; contact_tool.hpp's phase_of).
//
// Our reading of eq. 16–17 (the OCR lost most signs, an index and the last factor of Q; this is the
// orthogonalised force–position law of the seeds' ref. [7]/[11], Parra-Vega & Arimoto):
//   τ = τ_d + τ_p + τ_f                     (003 eq. 16, τ = −τ_p − τ_f − τ_d, the signs moved
//                                            into the terms below so that each is a negative feedback)
//   Q(q) = I − J_φᵀ (J_φ J_φᵀ)⁻¹ J_φ       the projection onto the surface's tangent space in joint
//                                            space; the OCR prints Q without its trailing J_φ, which
//                                            leaves a 3×1, not the 3×3 projection the text names
//   τ_p = Q(q) τ_pid                         the position loop: eq. 15's sliding PID (−K_p Δq − K_v Δq̇
//                                            − K_ip I_p, guidance_tool.hpp) with its normal part
//                                            removed: J_φ τ_p = 0, position control cannot press
//   τ_f = J_φᵀ f_n,  f_n = K_λ Δλ + K_F ΔF,  Δλ = λ − λ_d,  ΔF = ∫ Δλ dt   (eq. 17's K_λ Δλ, K_F ΔF;
//                                            its separate K_iF I_f is the same integral and merged)
//   τ_d = J_φᵀ λ + compensation               eq. 17's K_g N + ζ: the dynamic terms N of 001 eq. 13
//                                            are the constrained Lagrangian's (constrained_lagrangian.hpp)
// λ is the contact force of the constrained Lagrangian (N, > 0 pushes the tip out of the object)
// and λ_d the teacher's normal-force profile. Sign check: the trainee pressing too lightly
// (λ < λ_d) gives f_n < 0, a push into the object, so the tip sinks until the object's own
// response λ reaches λ_d; pressing too hard lifts it. In equilibrium with a hand pressing F_h the
// integral settles at K_F ΔF = F_h − λ_d: λ = λ_d whatever the hand does (within the clamp).
//
// Formats: J_φ QJac (Q28 m/rad); τ QTorque (Q19 N·m); λ, f_n QForce (Q19 N); the gains Q16
// (K_λ dimensionless, K_F 1/s); ΔF QImpulse (Q24 N·s, clamped to ±kForceIntegralMax_N_s);
// J_φ τ Q24 N·m²/rad (|J_φ| < 0.28 m/rad, |τ| < 2 N·m); J_φ J_φᵀ Q28 m²/rad² (< 0.08).
#pragma once

#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"
#include "haptos/safety/formats.hpp"
#include "haptos/tools/phantom/constraint.hpp"

namespace haptos::tools::phantom {

using robot::QForce;
using robot::QTorque;
using QForceGain = fx::Q<16>;
using QImpulse = fx::Q<24>;

// The integral's clamp: K_F ΔF may cancel up to 3 N of hand force at the guidance tool's
// K_F = 40/s, half the device's 6 N (contact_tool.hpp kPhantomMaxForce_N) — anti-windup.
inline constexpr double kForceIntegralMax_N_s = 0.075;

struct ForceGains {
  QForceGain k_lambda{};    // K_λ
  QForceGain k_F_per_s{};   // K_F
};

struct ForcePositionTorque {
  JointArray<QTorque> tau_p_Nm{};  // Q(q) τ_pid
  JointArray<QTorque> tau_f_Nm{};  // J_φᵀ f_n
  QForce f_n_N{};
  bool ok = false;  // false: J_φ J_φᵀ = 0 (no normal): both torques zero
};

// Q(q) τ: τ − J_φᵀ (J_φ·τ) / (J_φ·J_φ).
[[nodiscard]] JointArray<QTorque> tangent_projection(const fx::Vec<3, QJac>& J_phi,
                                                     const JointArray<QTorque>& tau_Nm) noexcept;

// One cycle of eq. 16–17's position and force terms; advances dF_N_s by Δλ dt (clamped).
[[nodiscard]] ForcePositionTorque force_position_torque(const fx::Vec<3, QJac>& J_phi,
                                                        const JointArray<QTorque>& tau_pid_Nm,
                                                        QForce lambda_N, QForce lambda_d_N,
                                                        const ForceGains& gains,
                                                        safety::QFraction dt_s,
                                                        QImpulse& dF_N_s) noexcept;

}  // namespace haptos::tools::phantom
