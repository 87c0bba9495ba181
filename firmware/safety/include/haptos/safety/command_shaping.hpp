// What the supervisor does to every torque command on its way out: repelling fields at the joint
// soft limits and near singularities are added, then the sum is saturated and its rate limited
// (libfranka's order: limits always run after the user's control law and before the write).
// All torques QTorque (Q19, N·m).
#pragma once

#include "haptos/safety/formats.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/safety/supervisor.hpp"

namespace haptos::safety {

// Joint soft-limit field, an impedance that only pushes back (never pulls toward the limit):
//   q < q_soft_min:  τ = max(0,  k (q_soft_min - q) - b q̇)
//   q > q_soft_max:  τ = min(0, -k (q - q_soft_max) - b q̇)
// and zero between the soft limits.
[[nodiscard]] QTorque soft_limit_torque(const JointLimits& lim, QJointPos q_rad,
                                        QJointVel qd_rad_per_s) noexcept;

// Singularity fields, summed over the enabled measures: below a measure's soft margin σ_s,
// τ_j = k (σ_s - σ) ∂σ/∂q_j, pushing σ up (a gradient step on the measure).
[[nodiscard]] JointArray<QTorque> singularity_torque(const SafetyLimits& limits,
                                                     const SingularityInput& s) noexcept;

// Both fields of one cycle, before the arming ramp and the saturation: the soft-limit field of
// every joint plus the singularity fields, from the supervisor's own input. servo_step evaluates it
// before the tool and hands it over (runtime::ToolInput::tau_field_Nm), so a law that predicts the
// arm's motion counts it as a known external torque; the supervisor evaluates it again after the
// tool and adds it itself (the tool never adds it: it would act twice).
[[nodiscard]] JointArray<QTorque> field_torque(const SafetyLimits& limits,
                                               const SupervisorInput& in) noexcept;

// |τ_j| <= tau_max_j, then |τ_j - τ_last_j| <= tau_rate_max_j * period. Returns the shaped command.
[[nodiscard]] JointArray<QTorque> saturate_and_rate_limit(const SafetyLimits& limits,
                                                          const JointArray<QTorque>& tau_Nm,
                                                          const JointArray<QTorque>& tau_last_Nm) noexcept;

// The largest change of joint j's torque in one nominal period, N·m.
[[nodiscard]] QTorque torque_step_max(const SafetyLimits& limits, std::size_t joint) noexcept;

// The nominal period in s.
[[nodiscard]] QSeconds period_s(const SafetyLimits& limits) noexcept;

}  // namespace haptos::safety
