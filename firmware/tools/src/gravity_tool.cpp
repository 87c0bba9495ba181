#include "haptos/tools/gravity_tool.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::tools {
namespace {

using runtime::QFraction;
using runtime::QJointVel;

constexpr std::size_t kAxes = 3;
// The drive torque that selects the full Coulomb level at rest: a hundredth of that level (PUMA
// joint 2: 0.14 N·m, 0.4 N at the handle; the sensor's 1/16 N noise gives 0.02 N·m there). So a
// resting joint breaks away at Tc / 101 of drive (HIL wall-push: F/k within 1.4 %, not 45 %).
constexpr std::int32_t kDriveBandDivisor = 100;

QFraction permille(std::int32_t value) {
  return fx::div<QFraction>(fx::Q<0>::from_raw(value), fx::Q<0>::from_raw(kPermille));
}

}  // namespace

Compensation compensation_params(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept {
  return Compensation{params[0], params[1], params[2]};
}

QTorque friction_compensation(const robot::DriveModel& drive, QJointVel qd_rad_per_s,
                              std::int32_t coulomb_band_urad_per_s,
                              QTorque tau_drive_Nm, QFraction s_f) noexcept {
  const QTorque viscous = fx::mul<QTorque>(drive.viscous_Nm_s_per_rad, qd_rad_per_s);
  const QJointVel band = safety::from_wire<QJointVel>(coulomb_band_urad_per_s, safety::kMicroPerUnit);
  // Only divided inside the band: outside it the ratio would saturate Q30 (and flag it).
  const QJointVel speed = fx::abs(qd_rad_per_s);
  const QFraction ramp = speed >= band ? QFraction::one() : fx::div<QFraction>(speed, band);
  // coulomb_neg_Nm <= 0 already carries the sign of a negative q̇.
  const QTorque level = qd_rad_per_s.raw > 0   ? drive.coulomb_pos_Nm
                        : qd_rad_per_s.raw < 0 ? drive.coulomb_neg_Nm
                                               : QTorque::zero();
  // Inside the band the motion's direction is predicted from the torque driving the joint
  // (seed 000, abstract: "the user-applied forces are measured to predict the desired direction of
  // motion, and the motion is then accelerated in that direction"): the Coulomb level of that
  // direction, reached once the drive exceeds a tenth of it, so sensor noise stays far below.
  const QTorque drive_level = tau_drive_Nm.raw > 0   ? drive.coulomb_pos_Nm
                              : tau_drive_Nm.raw < 0 ? drive.coulomb_neg_Nm
                                                     : QTorque::zero();
  const QTorque drive_band = fx::div<QTorque>(fx::abs(drive_level),
                                              fx::Q<0>::from_raw(kDriveBandDivisor));
  const QTorque drive_abs = fx::abs(tau_drive_Nm);
  const QFraction drive_ramp = drive_abs >= drive_band || drive_band.raw == 0
                                   ? QFraction::one()
                                   : fx::div<QFraction>(drive_abs, drive_band);
  return fx::mul<QTorque>(s_f, viscous + fx::mul<QTorque>(level, ramp)) +
         fx::mul<QTorque>(fx::mul<QTorque>(drive_level, drive_ramp), QFraction::one() - ramp);
}

fx::Vec<3, safety::QForceN> hand_force_base_N(const ToolInput& in) noexcept {
  fx::Vec<3, safety::QForceN> f{};
  if (in.ft_status != wire::FtStatus::kOk || in.robot == nullptr || in.robot_data == nullptr ||
      !in.robot->has_ft_sensor) {
    return f;
  }
  return fx::matvec<safety::QForceN>(in.robot_data->T_base_sensor.R, in.state->force_N);
}

void add_gravity_compensation(const ToolInput& in, const Compensation& c,
                              JointArray<QTorque>& tau_Nm) noexcept {
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  const QFraction s_g = permille(c.gravity_permille);
  const QFraction s_f = permille(c.friction_permille);
  const fx::Vec<3, safety::QForceN> f_hand_N = hand_force_base_N(in);
  for (std::size_t j = 0; j < runtime::kMaxJoints; ++j) {
    if (j >= in.robot->n_joints) {
      break;
    }
    // What drives joint j apart from the arm's own gravity and friction: the hand (J_linᵀ f, the
    // force part of the sensed wrench at the tool point) plus what the tool renders.
    fx::Accum<robot::QJac::kFracBits + safety::QForceN::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(in.robot_data->J_base_tool(a, j), f_hand_N[a]);
    }
    const QTorque tau_drive = fx::round<QTorque>(acc) + tau_Nm[j];
    const QTorque friction = friction_compensation(in.robot->drives[j], in.state->qd_rad_per_s[j],
                                                   c.coulomb_band_urad_per_s, tau_drive, s_f);
    tau_Nm[j] += fx::mul<QTorque>(s_g, in.robot_data->tau_gravity_Nm[j]) + friction;
  }
}

void gravity_tool_step(const ToolInput& in, ToolState& state,
                       JointArray<QTorque>& tau_Nm) noexcept {
  add_gravity_compensation(in, compensation_params(state.params), tau_Nm);
}

}  // namespace haptos::tools
