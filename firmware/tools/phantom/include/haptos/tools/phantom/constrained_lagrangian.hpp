// The contact force as the constrained Lagrangian of the device and the object (seed 003 §3.3,
// eq. 5–9; seed 001 §III-B, eq. 6–12), instead of a penalty spring.
//
// The device M q̈ + C q̇ + g = τ + J_φᵀ/‖J_φ J_φᵀ‖ f_r (003 eq. 1) runs with τ = g(q) + B q̇ (the free
// tool's compensation, 001 eq. 4) plus the constraint term. The object is m ξ̈ + b ξ̇ + k ξ = 0
// (003 eq. 5) with ξ = φ in contact (eq. 6). With φ̈ = J_φ q̈ + J̇_φ q̇ (eq. 4) and q̈ from eq. 8,
// solving eq. 7 for the multiplier gives eq. 9, here with τ − G = 0 (the compensation cancels
// gravity; the operator's hand is not measured on the PHANToM — no F/T — so, as in the seeds, it
// is not part of τ):
//
//   f_r = ‖J_φ J_φᵀ‖ / (m J_φ M⁻¹ J_φᵀ) · { −b φ̇ − k φ − m J̇_φ q̇ + m J_φ M⁻¹ C q̇ }       (003 eq.
//   9)
//
// Every φ here has a unit Cartesian gradient, so λ = f_r / ‖J_φ J_φᵀ‖ is the normal force in N on
// the tip, and τ_c = J_φᵀ λ. Written with the device's normal mass m_n = 1 / (J_φ M⁻¹ J_φᵀ):
//
//   dynamic (001 eq. 10–11):  λ = m_n { −(b φ̇ + k (φ + φ̇ T/2))/m − J̇_φ q̇ + J_φ M⁻¹ C q̇ }
//      closed loop without the hand: m φ̈ + b φ̇ + k φ = 0 (001 eq. 12); the hand pushing with F_n
//      feels the object through the device: stiffness k m_n / m, damping b m_n / m.
//   static  (001 eq. 6–7):    λ = −(b φ̇ + k φ) + m_n { −J̇_φ q̇ + J_φ M⁻¹ C q̇ }
//      with b = k = 0 exactly eq. 7, whose closed loop φ̈ = 0 (eq. 8) keeps any entry speed and
//      drifts with every rounding; b and k (Baumgarte stabilisation, 1972) pull φ back to 0 and are
//      what the hand feels of a rigid object: stiffness k, damping b (m = m_n: the object adds no
//      inertia of its own).
//
// Formats: w = M⁻¹ J_φᵀ Q20 (1/(kg·m)... per rad: ±2048; the PHANToM's |w| stays below 300);
// a = J_φ w Q20 1/kg; m_n Q24 kg (±128 kg, 6e-8 kg; the tip's normal mass is 0.02–0.2 kg);
// k/m Q12 1/s² (±524288: an object at 100 Hz is 3.9e5), b/m Q16 1/s; accelerations QPhiAcc
// (Q16 m/s²); λ QForce (Q19 N); f_r Q24 N·m²/rad² (‖J_φ‖² < 0.08 m²/rad²).
#pragma once

#include <cstdint>

#include "haptos/robot/formats.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/robot_model.hpp"
#include "haptos/tools/phantom/constraint.hpp"

namespace haptos::tools::phantom {

using robot::QForce;
using robot::QTorque;
using QInvMass = fx::Q<20>;
using QObjectMass = fx::Q<24>;
using QGainPerS2 = fx::Q<12>;
using QGainPerS = fx::Q<16>;
using QObjectGain = fx::Q<16>;  // N/m and N·s/m of the static law
using QFr = fx::Q<24>;

enum class ObjectKind : std::int32_t { kStatic = 0, kDynamic = 1 };

// The zero-order hold's lead, s (Q30): half a servo period.
using QLead = fx::Q<30>;

struct ObjectParams {
  ObjectKind kind = ObjectKind::kStatic;
  QObjectMass m_kg{};         // dynamic: the object's mass
  QObjectGain b_N_s_per_m{};  // damping (dynamic: of φ per m; static: felt)
  QObjectGain k_N_per_m{};    // stiffness
  // Dynamic: the spring acts on φ + φ̇ T/2, the state in the middle of the period the command is
  // held for. The DAC holds λ for T, so the force lags φ by T/2 on average — a negative damping
  // of k T/2 (the sampled spring's energy leak, Colgate & Schenkel 1997): 128 N/m at 1 kHz against
  // b = 0.506 N·s/m is −12.6 % of ζ, measured −11 % (ζ 0.089 from the steady half-cycle ratio
  // 0.755 of phantom-dynamic-object, session 5); at 4 kHz −3 %. Zero: no lead (the twin's tests).
  QLead lead_s{};
};

struct ContactForce {
  QForce lambda_N{};             // normal force on the tip (> 0 pushes out of the object)
  QFr f_r{};                     // 003 eq. 9's f_r = ‖J_φ J_φᵀ‖ λ
  QObjectMass m_normal_kg{};     // m_n
  JointArray<QTorque> tau_Nm{};  // J_φᵀ λ
  bool ok = false;               // false: M or a singular (torque zero)
};

// After crba, mass_factor and velocity_torque on `data` (at data.q, data.qd) and
// evaluate_constraint on the same state.
[[nodiscard]] ContactForce constrained_lagrangian(const robot::RobotModel& model,
                                                  const robot::RobotData& data,
                                                  const ConstraintEval& e,
                                                  const ObjectParams& obj) noexcept;

}  // namespace haptos::tools::phantom
