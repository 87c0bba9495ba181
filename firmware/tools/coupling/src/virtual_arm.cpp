#include "haptos/tools/coupling/virtual_arm.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/robot/crba.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"

namespace haptos::tools::coupling {
namespace {

using robot::QForce;
using robot::QJointPos;
using robot::QJointVel;
using robot::QPos;
using robot::QTorque;
using QStopAcc = fx::Q<12>;  // rad/s², the stop's spring-damper per unit inertia

constexpr std::size_t kWallAxis = 0;  // x of the base (§4.4)
constexpr QPos kWallX = QPos::from_double(kWallX_m);
// As the wall tool's x_max: the law's input stays in range when the arm starts deep inside.
constexpr QPos kPenetrationMax = QPos::from_double(0.1);
constexpr QForce kWallForceMax = QForce::from_double(kWallForceMax_N);
constexpr auto kOmegaSq = fx::Q<0>::from_raw(static_cast<std::int32_t>(
    kStopOmega_rad_per_s * kStopOmega_rad_per_s));
constexpr auto kTwoOmega = fx::Q<0>::from_raw(static_cast<std::int32_t>(2.0 * kStopOmega_rad_per_s));

// The tool point's velocity along the wall normal's axis, J_x q̇.
robot::QVel wall_axis_speed(const robot::RobotData& data) noexcept {
  fx::Accum<robot::QJac::kFracBits + QJointVel::kFracBits> acc;
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    acc.add_product(data.J_base_tool(kWallAxis, j), data.qd[j]);
  }
  return fx::round<robot::QVel>(acc);
}

void wall_contact(const VirtualArmConfig& cfg, const robot::RobotData& data,
                  VirtualContact& contact) noexcept {
  const QPos depth = data.T_base_tool.p_m[kWallAxis] - kWallX;
  if (cfg.wall_stiffness_N_per_m <= 0 || depth.raw <= 0) {
    return;
  }
  contact.penetration_m = depth;
  const auto k = fx::Q<0>::from_raw(cfg.wall_stiffness_N_per_m);
  const auto rate = fx::Q<0>::from_raw(static_cast<std::int32_t>(cfg.rate_Hz == 0 ? 1 : cfg.rate_Hz));
  const fx::Q<16> b_N_s_per_m = fx::div<fx::Q<16>>(k, rate);  // b = k T
  const QForce spring = fx::mul<QForce>(k, fx::min(depth, kPenetrationMax));
  const QForce damper = fx::mul<QForce>(b_N_s_per_m, wall_axis_speed(data));
  const QForce f = fx::clamp(spring + damper, QForce::zero(), kWallForceMax);
  contact.h_wall[kWallAxis] = -f;  // along the normal -x
}

void joint_stops(const robot::RobotModel& model, const robot::RobotData& data,
                 VirtualContact& contact) noexcept {
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    const robot::JointModel& jm = model.joints[j];
    const QJointPos q = data.q[j];
    const bool above = q > jm.q_max;
    const bool below = q < jm.q_min;
    if (!above && !below) {
      continue;
    }
    contact.at_stop = true;
    const QJointPos beyond = q - (above ? jm.q_max : jm.q_min);
    const QStopAcc acc = fx::mul<QStopAcc>(kOmegaSq, beyond) + fx::mul<QStopAcc>(kTwoOmega, data.qd[j]);
    const QTorque tau = -fx::mul<QTorque>(data.M_kg_m2(j, j), acc);
    // Pushes back into the range, never pulls the joint out of it.
    contact.tau_stop[j] = above ? fx::min(tau, QTorque::zero()) : fx::max(tau, QTorque::zero());
  }
}

}  // namespace

std::uint32_t virtual_substeps(std::uint32_t rate_Hz) noexcept {
  if (rate_Hz == 0) {
    return 1;
  }
  const std::uint32_t n = (kVirtualStepRate_Hz + rate_Hz - 1U) / rate_Hz;
  return n < 1U ? 1U : (n > kMaxVirtualSubsteps ? kMaxVirtualSubsteps : n);
}

void virtual_arm_prepare(const robot::RobotModel& model, const VirtualArmConfig& cfg,
                         robot::RobotData& data, bool with_jdot, VirtualContact& contact) noexcept {
  robot::forward_kinematics(model, data);
  robot::jacobians(model, data);
  if (with_jdot) {
    robot::jacobian_dot_qd(model, data);
  }
  robot::crba(model, data);
  for (std::size_t i = 0; i < robot::kMaxJoints; ++i) {
    for (std::size_t k = 0; k < robot::kMaxJoints; ++k) {
      data.M_kg_m2(i, k) = fx::mul<robot::QInertia>(cfg.mass_scale, data.M_rigid_kg_m2(i, k));
    }
    if (i < model.n_joints) {
      data.M_kg_m2(i, i) += model.drives[i].armature_kg_m2;
    }
  }
  static_cast<void>(robot::mass_factor(model, data));
  robot::velocity_torque(model, data);
  contact = VirtualContact{};
  wall_contact(cfg, data, contact);
  joint_stops(model, data, contact);
}

void virtual_arm_kinematics(const robot::RobotModel& model, const VirtualArmConfig& cfg,
                            robot::RobotData& data, VirtualContact& contact) noexcept {
  robot::forward_kinematics(model, data);
  robot::jacobians(model, data);
  contact = VirtualContact{};
  wall_contact(cfg, data, contact);
  joint_stops(model, data, contact);
}

void contact_torque(const robot::RobotModel& model, const robot::RobotData& data,
                    const VirtualContact& contact, JointArray<QTorque>& tau_Nm) noexcept {
  const fx::Vec<robot::kMaxJoints, QTorque> t =
      fx::matvec_transposed<QTorque>(data.J_base_tool, contact.h_wall);
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    tau_Nm[j] = j < model.n_joints ? t[j] + contact.tau_stop[j] : QTorque::zero();
  }
}

JointArray<QVirtualAcc> virtual_arm_advance(const robot::RobotModel& model,
                                            const VirtualArmConfig& cfg, robot::RobotData& data,
                                            const VirtualContact& contact,
                                            const JointArray<QTorque>& tau_drive_Nm,
                                            fx::Q<30> h_s) noexcept {
  JointArray<QTorque> tau_ext{};
  contact_torque(model, data, contact, tau_ext);
  JointArray<QTorque> tau_net{};
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    tau_net[j] = tau_drive_Nm[j] + tau_ext[j] -
                 fx::mul<QTorque>(cfg.mass_scale, data.tau_velocity_Nm[j]) -
                 fx::mul<QTorque>(cfg.mu[j], data.qd[j]);
  }
  JointArray<QVirtualAcc> qdd{};
  static_cast<void>(robot::mass_solve(model, data, tau_net, qdd));
  const fx::Q<30> half_h = fx::ldexp(h_s, -1);
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= model.n_joints) {
      break;
    }
    // q + h (q̇ + h/2 q̈) = q + h q̇ + h²/2 q̈ (eq. 4.2), then q̇ + h q̈.
    const QJointVel qd_mid = data.qd[j] + fx::mul<QJointVel>(qdd[j], half_h);
    data.q[j] += fx::mul<QJointPos>(qd_mid, h_s);
    data.qd[j] += fx::mul<QJointVel>(qdd[j], h_s);
  }
  return qdd;
}

}  // namespace haptos::tools::coupling
