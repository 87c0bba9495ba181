#include "haptos/safety/command_shaping.hpp"

#include "haptos/fx/q.hpp"

namespace haptos::safety {

inline constexpr std::int32_t kNsPerS = 1'000'000'000;

QSeconds period_s(const SafetyLimits& limits) noexcept {
  return fx::div<QSeconds>(fx::Q<0>::from_raw(static_cast<std::int32_t>(limits.period_ns)),
                           fx::Q<0>::from_raw(kNsPerS));
}

QTorque torque_step_max(const SafetyLimits& limits, std::size_t joint) noexcept {
  return fx::mul<QTorque>(limits.joints[joint].tau_rate_max_Nm_per_s, period_s(limits));
}

QTorque soft_limit_torque(const JointLimits& lim, QJointPos q_rad,
                          QJointVel qd_rad_per_s) noexcept {
  const QTorque damping = fx::mul<QTorque>(lim.soft_damping_Nm_s_per_rad, qd_rad_per_s);
  if (q_rad < lim.q_soft_min_rad) {
    const QTorque spring =
        fx::mul<QTorque>(lim.soft_stiffness_Nm_per_rad, lim.q_soft_min_rad - q_rad);
    return fx::max(QTorque::zero(), spring - damping);
  }
  if (q_rad > lim.q_soft_max_rad) {
    const QTorque spring =
        fx::mul<QTorque>(lim.soft_stiffness_Nm_per_rad, q_rad - lim.q_soft_max_rad);
    return fx::min(QTorque::zero(), -spring - damping);
  }
  return QTorque::zero();
}

JointArray<QTorque> singularity_torque(const SafetyLimits& limits,
                                       const SingularityInput& s) noexcept {
  JointArray<QTorque> tau{};
  for (std::size_t m = 0; m < kSingularityMeasures; ++m) {
    const SingularityMeasure& measure = s.measures[m];
    const SingularityLimit& lim = limits.singularity[m];
    if (!measure.enabled || measure.value >= lim.soft) {
      continue;
    }
    const QTorque push = fx::mul<QTorque>(lim.gain_Nm, lim.soft - measure.value);
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      tau[j] += fx::mul<QTorque>(push, measure.gradient_per_rad[j]);
    }
  }
  return tau;
}

JointArray<QTorque> field_torque(const SafetyLimits& limits, const SupervisorInput& in) noexcept {
  JointArray<QTorque> tau = singularity_torque(limits, in.singularity);
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= limits.n_joints) {
      break;
    }
    tau[j] += soft_limit_torque(limits.joints[j], in.q_rad[j], in.qd_rad_per_s[j]);
  }
  return tau;
}

JointArray<QTorque> saturate_and_rate_limit(const SafetyLimits& limits,
                                            const JointArray<QTorque>& tau_Nm,
                                            const JointArray<QTorque>& tau_last_Nm) noexcept {
  JointArray<QTorque> out{};
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= limits.n_joints) {
      break;
    }
    const QTorque tau_max = limits.joints[j].tau_max_Nm;
    const QTorque saturated = fx::clamp(tau_Nm[j], -tau_max, tau_max);
    const QTorque step = torque_step_max(limits, j);
    out[j] = fx::clamp(saturated, tau_last_Nm[j] - step, tau_last_Nm[j] + step);
  }
  return out;
}

}  // namespace haptos::safety
