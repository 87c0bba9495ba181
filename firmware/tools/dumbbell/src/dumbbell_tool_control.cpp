// The computed-torque law of dumbbell_tool.hpp (seed 000 eq. 4.1-4.8).
#include <cstddef>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/dls.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/robot/rotation_error.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QAcc;
using robot::QForce;
using robot::QJac;
using robot::QJointAcc;
using robot::QPos;
using robot::QVel;
using robot::Vec3;

constexpr std::size_t kAxes = 3;
constexpr std::size_t kTask = robot::kCartesianDim;
// ρ of J⁺ = Jᵀ (J Jᵀ + ρ² I)⁻¹, in J's units (m/rad and 1): see dumbbell_tool.hpp.
constexpr QJac kDlsDamping = QJac::from_double(0.002);
// The rotation error's factor 2: vec(Q_d ⊗ Q⁻¹) = sin(θ/2) k ≈ θ k / 2.
constexpr int kHalfAngleToAngle = 1;
constexpr double kTwoPi = 6.283185307179586;
// ω_n = 2π f with f in mHz: 2π / 1000 rad/s per mHz, Q30 (6.3e-3, 9.3e-10 relative 1.5e-7).
constexpr fx::Q30 kRadPerSPerMilliHz = fx::Q30::from_double(kTwoPi / 1000.0);
constexpr int kCriticalDampingShift = 1;  // K_v = 2 ζ ω_n with ζ = 1
constexpr std::int32_t kPermille = 1'000;

// g(q) + friction of the arm (eq. 4.7's g and f̂), the friction taken at the desired joint speed
// q̇_d = J⁺ [v_d; ω_d] (friction feed-forward). The plant's Coulomb friction is large on the PUMA
// (joint 1: |G| Tc = 62.6 · 0.4 = 25 N·m, 35 N at the handle) and steps where a joint reverses;
// compensated from the estimator's q̇ (gravity_tool.hpp's add_gravity_compensation) its sign
// arrives the velocity filter's 8 ms late, and the PD alone meets the residue with F / (Λ K_p):
// at 6 Hz and Λ = 5 kg, 1 mm per 7 N. q̇_d is the dumbbell's own speed, free of sensor noise; its
// ramp (kDesiredCoulombBand_urad_per_s, dumbbell_tool.hpp) is sized for the supervisor's
// torque-rate limit. Inside the ramp the rest of the level follows the torque that drives the
// joint (M q̈_ref + C q̇: the hand's Jᵀ F and the law's - Jᵀ F cancel; at rest the PD's
// correction), as the gravity tool does, so a resting arm holds against stiction.
void add_feedforward_compensation(const runtime::ToolInput& in, const Compensation& c,
                                  const HandWrench& hand,
                                  const fx::Vec<robot::kMaxJoints, robot::QJointVel>& qd_d,
                                  runtime::JointArray<runtime::QTorque>& tau_Nm) {
  const runtime::QFraction s_g = fx::div<runtime::QFraction>(
      fx::Q<0>::from_raw(c.gravity_permille), fx::Q<0>::from_raw(kPermille));
  const runtime::QFraction s_f = fx::div<runtime::QFraction>(
      fx::Q<0>::from_raw(c.friction_permille), fx::Q<0>::from_raw(kPermille));
  const robot::RobotData& rd = *in.robot_data;
  for (std::size_t j = 0; j < in.robot->n_joints && j < robot::kMaxJoints; ++j) {
    fx::Accum<QJac::kFracBits + QForce::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(rd.J_base_tool(a, j), hand.f_N[a]);
    }
    const runtime::QTorque tau_drive = fx::round<runtime::QTorque>(acc) + tau_Nm[j];
    tau_Nm[j] += fx::mul<runtime::QTorque>(s_g, rd.tau_gravity_Nm[j]) +
                 friction_compensation(in.robot->drives[j], qd_d[j],
                                       kDesiredCoulombBand_urad_per_s, tau_drive, s_f);
  }
}

// The tool point's twist J q̇ rows [first, first + 3) (0: linear, 3: angular).
Vec3<QVel> twist_part(const robot::RobotData& rd, std::size_t first) {
  Vec3<QVel> out;
  for (std::size_t a = 0; a < kAxes; ++a) {
    fx::Accum<QJac::kFracBits + robot::QJointVel::kFracBits> acc;
    for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
      acc.add_product(rd.J_base_tool(first + a, j), rd.qd[j]);
    }
    out[a] = fx::round<QVel>(acc);
  }
  return out;
}

// a_d + K_v (v_d - v) + K_p e - (J̇ q̇) for one 3-row block, each entry one rounding of the sum.
void task_acceleration(const Vec3<QAcc>& a_d, QGain kv, const Vec3<QVel>& v_d,
                       const Vec3<QVel>& v, QGain kp, const Vec3<QPos>& e,
                       const fx::Vec<kTask, QAcc>& jdot_qd, std::size_t first,
                       fx::Vec<kTask, QAcc>& out) {
  // Products of Q16 gains and Q23 errors sum exactly in Q39 (the position error loses 5 bits to
  // Q23: 1.2e-7 m, far below the 9e-5 m an encoder count of 1e-4 rad moves the handle at 0.9 m).
  constexpr int kSum = QGain::kFracBits + QVel::kFracBits;
  for (std::size_t a = 0; a < kAxes; ++a) {
    fx::Accum<kSum> acc;
    acc.add_product(kp, fx::convert<QVel>(e[a]));
    acc.add_product(kv, v_d[a] - v[a]);
    acc.add(a_d[a]);
    acc.sub(jdot_qd[first + a]);
    out[first + a] = fx::round<QAcc>(acc);
  }
}

}  // namespace

TrackingGains tracking_gains(std::int32_t tracking_mHz) noexcept {
  // ω_n <= 2π 25 Hz = 157 rad/s: ω_n² <= 24674 1/s² stays inside Q16's 32768 (the parameter's
  // range ends there); Q16 holds ω_n to 1.5e-5 rad/s.
  const QGain omega = fx::mul<QGain>(fx::Q<0>::from_raw(tracking_mHz), kRadPerSPerMilliHz);
  TrackingGains g;
  g.kp_lin_per_s2 = omega * omega;
  g.kv_lin_per_s = fx::ldexp(omega, kCriticalDampingShift);
  g.kp_ang_per_s2 = g.kp_lin_per_s2;
  g.kv_ang_per_s = g.kv_lin_per_s;
  return g;
}

HandWrench hand_wrench_base(const runtime::ToolInput& in) noexcept {
  HandWrench w;
  if (in.ft_status != wire::FtStatus::kOk || in.robot == nullptr || in.robot_data == nullptr ||
      !in.robot->has_ft_sensor) {
    return w;
  }
  const robot::RobotData& rd = *in.robot_data;
  Vec3<QForce> f_s;
  Vec3<QForce> m_s;
  for (std::size_t a = 0; a < kAxes; ++a) {
    f_s[a] = fx::convert<QForce>(in.state->force_N[a]);
    m_s[a] = fx::convert<QForce>(in.state->torque_Nm[a]);
  }
  w.f_N = fx::rotate(rd.T_base_sensor.R, f_s);
  // Moment transfer from the sensor origin to the handle (ati_sensor: m_s = m_h + (p_h - p_s) x f).
  const Vec3<QPos> r_m = rd.T_base_sensor.p_m - rd.T_base_tool.p_m;
  w.m_Nm = fx::rotate(rd.T_base_sensor.R, m_s) + fx::cross<QForce>(r_m, w.f_N);
  return w;
}

TrackingError computed_torque(const runtime::ToolInput& in, const TrackingGains& gains,
                              const Compensation& c, const HandleTarget& target,
                              const HandWrench& hand, runtime::JointArray<runtime::QTorque>& tau_Nm)
    noexcept {
  TrackingError err;
  if (in.robot == nullptr || in.robot_data == nullptr ||
      in.robot->n_joints != robot::kArmJoints) {
    return err;
  }
  const robot::RobotModel& model = *in.robot;
  robot::RobotData& rd = *in.robot_data;

  // Pose error (eq. 4.1).
  err.e_p_m = target.T_base_handle.p_m - rd.T_base_tool.p_m;
  const fx::Vec3_Q30 e_half = robot::rotation_error(fx::to_quaternion(target.T_base_handle.R),
                                                    fx::to_quaternion(rd.T_base_tool.R));
  for (std::size_t a = 0; a < kAxes; ++a) {
    err.e_rot_rad[a] = fx::ldexp(fx::convert<QPos>(e_half[a]), kHalfAngleToAngle);
  }

  // ẍ_ref - J̇ q̇ (eq. 4.4-4.5).
  robot::jacobian_dot_qd(model, rd);
  const Vec3<QVel> v = twist_part(rd, 0);
  const Vec3<QVel> w = twist_part(rd, kAxes);
  fx::Vec<kTask, QAcc> rhs;
  task_acceleration(target.a_m_per_s2, gains.kv_lin_per_s, target.v_m_per_s, v,
                    gains.kp_lin_per_s2, err.e_p_m, rd.Jdot_qd_base_tool, 0, rhs);
  task_acceleration(target.alpha_rad_per_s2, gains.kv_ang_per_s, target.w_rad_per_s, w,
                    gains.kp_ang_per_s2, err.e_rot_rad, rd.Jdot_qd_base_tool, kAxes, rhs);

  // q̈_ref = J⁺ (ẍ_ref - J̇ q̇).
  fx::Vec<robot::kMaxJoints, QJointAcc> qdd;
  err.solve = fx::dls_solve(rd.J_base_tool, rhs, kDlsDamping, qdd);
  if (err.solve != fx::SolveStatus::kOk) {
    // No acceleration command from a singular system: the arm floats (compensation only).
    add_gravity_compensation(in, c, tau_Nm);
    return err;
  }

  // M q̈_ref + C q̇ + armature - Jᵀ F_hand in one RNEA pass (eq. 4.7): the tool's wrench on its
  // environment is the reaction -F_hand, in tool axes about the tool origin.
  rd.qdd = qdd.e;
  const fx::Rot3& R = rd.T_base_tool.R;
  const Vec3<QForce> f_tool = fx::rotate_inverse(R, hand.f_N);
  const Vec3<QForce> m_tool = fx::rotate_inverse(R, hand.m_Nm);
  for (std::size_t a = 0; a < kAxes; ++a) {
    rd.F_tool_ext[a] = -f_tool[a];
    rd.F_tool_ext[kAxes + a] = -m_tool[a];
  }
  constexpr robot::DynamicsTerms kTerms{false, true, true, true, true, false};
  robot::inverse_dynamics(model, rd, kTerms);
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    tau_Nm[j] = rd.tau_Nm[j];
  }
  // q̇_d = J⁺ [v_d; ω_d] of the dumbbell's unfiltered twist (the friction acts on the true speed).
  fx::Vec<kTask, QVel> twist_d;
  for (std::size_t a = 0; a < kAxes; ++a) {
    twist_d[a] = target.v_ff_m_per_s[a];
    twist_d[kAxes + a] = target.w_ff_rad_per_s[a];
  }
  fx::Vec<robot::kMaxJoints, robot::QJointVel> qd_d;
  if (fx::dls_solve(rd.J_base_tool, twist_d, kDlsDamping, qd_d) != fx::SolveStatus::kOk) {
    add_gravity_compensation(in, c, tau_Nm);
    return err;
  }
  add_feedforward_compensation(in, c, hand, qd_d, tau_Nm);
  return err;
}

}  // namespace haptos::tools::dumbbell
