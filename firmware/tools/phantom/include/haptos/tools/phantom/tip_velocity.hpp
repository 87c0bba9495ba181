// The joint velocity the PHANToM tools differentiate their constraint with. The runtime's estimate
// is low-passed at 20 Hz (servo_config.cpp: voluntary hand motion), whose lag at an object's
// 5–20 Hz would turn the object's damping b φ̇ into a phase error of 14–45°. The tools keep their
// own first-order low-pass of the same backward difference at kVelocityCutoff_Hz = 100 Hz: lag 3°
// at 5 Hz; quantisation noise α δ / T = 0.47 · 1.37e-4 rad · 1 kHz = 0.064 rad/s on joints 2–3 at
// 1 kHz (estimator.hpp's bound), 9 mm/s at the tip.
#pragma once

#include <cstdint>

#include "haptos/runtime/tool.hpp"

namespace haptos::tools::phantom {

inline constexpr std::uint32_t kVelocityCutoff_mHz = 100'000;

struct VelocityFilter {
  runtime::JointArray<runtime::QJointPos> q_prev_rad{};
  runtime::JointArray<runtime::QJointVel> qd_rad_per_s{};
  runtime::QFraction alpha{};
  bool primed = false;
};

// One step on a fresh sample (a stale one changes nothing): the filtered q̇ of the n joints.
void update_velocity(const runtime::ToolInput& in, VelocityFilter& f) noexcept;

}  // namespace haptos::tools::phantom
