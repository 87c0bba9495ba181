// SafetyLimits: every limit the supervisor checks, named, with its unit and format. Constant after
// boot (part of the ServoModel). Joint arrays use their first n_joints entries.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/vec.hpp"
#include "haptos/safety/formats.hpp"
#include "haptos/safety/singularity.hpp"

namespace haptos::safety {

// ATI F/T transducer at the PUMA handle: 133 N in x and y, 266 N in z, 11.3 N·m about every axis
// (seed 000 §6.3; ref devices.md §3). Exceeding them risks the strain gauges (seed 000 §6.4).
inline constexpr double kAtiForceXYMax_N = 133.0;
inline constexpr double kAtiForceZMax_N = 266.0;
inline constexpr double kAtiTorqueMax_Nm = 11.3;

struct JointLimits {
  QJointPos q_soft_min_rad{};   // repelling field starts below this
  QJointPos q_soft_max_rad{};   // ... and above this
  QJointPos q_hard_min_rad{};   // fault below this
  QJointPos q_hard_max_rad{};   // fault above this
  QStiffness soft_stiffness_Nm_per_rad{};    // spring of the repelling field
  QDampingGain soft_damping_Nm_s_per_rad{};  // damper of the field, acts only while inside it
  QJointVel qd_max_rad_per_s{};              // fault above this speed
  QTorque tau_max_Nm{};                      // every command saturates here
  QTorqueRate tau_rate_max_Nm_per_s{};       // every command's slope is limited to this
  // The largest position step between two samples a motor can make: fault above (encoder glitch).
  QJointPos encoder_step_max_rad{};
  // A tool command beyond this is a device overload (kDeviceOverload; OpenHaptics'
  // HD_EXCEEDED_MAX_FORCE, devices.md §1.5), checked before saturation; zero: not checked.
  QTorque tau_overload_Nm{};
};

struct SafetyLimits {
  std::size_t n_joints = 0;
  std::array<JointLimits, kMaxJoints> joints{};

  // Timing. Nominal sample period of the board, and the largest deviation of one measured period
  // from it before power is cut (seed 000 §6.4). The overrun budget bounds servo_step's compute
  // time; it is checked only where compute time is real time: in lockstep the simulator owns the
  // clock, the firmware's wall-clock compute time moves no deadline, and a loaded build machine
  // must not trip a fault that no real cycle would (the Linux process clears compute_checked).
  std::uint32_t period_ns = 0;
  std::uint32_t period_jitter_max_ns = 0;
  bool compute_checked = true;
  std::uint32_t compute_max_ns = 0;

  // Communication watchdog: the number of consecutive cycles without a fresh SensorFrame that is
  // still tolerated, and the number of SensorFrames that may be lost between two fresh ones.
  std::uint32_t stale_cycles_max = 0;
  std::uint32_t lost_frames_max = 0;

  // Torque ramp on arming: from zero to the full command over this time.
  std::uint32_t arm_ramp_ns = 0;

  // F/T range per axis of the sensor frame (x, y, z): overload above.
  bool ft_checked = false;
  fx::Vec<3, QForceN> ft_force_max_N{};
  fx::Vec<3, QMomentNm> ft_torque_max_Nm{};

  // Singularity proximity, per measure (SingularityMeasureId): a repelling field below the soft
  // margin, a fault below the hard one. Only measures the caller enables are checked.
  std::array<SingularityLimit, kSingularityMeasures> singularity{};

  // Workspace box of the tool point in the base frame: fault outside (when checked and the caller
  // knows the tool point).
  bool workspace_checked = false;
  fx::Vec<3, QPos> workspace_min_m{};
  fx::Vec<3, QPos> workspace_max_m{};

  // Consecutive cycles a tool command may stay beyond tau_overload_Nm before it latches: an
  // impact's spike is clipped and rate-limited anyway; a command held past the limit is not.
  std::uint32_t overload_cycles_max = 0;

  // A device with an inkwell (the PHANToM): the stylus docked (din kDinInkwellClosed) while the
  // torque is on returns to idle like a dead-man release (InfoCode::kInkwellDocked), and an Arm
  // request is ignored while it is docked.
  bool inkwell_idles = false;
};

// The ATI ranges in the supervisor's formats.
constexpr void set_ati_delta_ranges(SafetyLimits& limits) noexcept {
  limits.ft_checked = true;
  limits.ft_force_max_N = {{QForceN::from_double(kAtiForceXYMax_N),
                            QForceN::from_double(kAtiForceXYMax_N),
                            QForceN::from_double(kAtiForceZMax_N)}};
  const QMomentNm m = QMomentNm::from_double(kAtiTorqueMax_Nm);
  limits.ft_torque_max_Nm = {{m, m, m}};
}

}  // namespace haptos::safety
