// The torus controller: the optimal impedance law of seed 000 §4.2 and ch. 5 (eq. 4.9-4.21,
// 5.23-5.33) plus the orientation PD of eq. 5.64.
//
//   R         the handle point (tool frame origin, FK), ẋ_R = J_lin q̇
//   θ         torus_closest(R): the virtual joint angles nearest R (eq. 3.135); θ̇ = (dθ/dx) ẋ_R
//             (eq. 4.12, 3.136-3.143)
//   e, ė      E(θ) - R and J_E θ̇ - ẋ_R, in the virtual end effector frame R_v (eq. 5.29-5.32):
//             position errors only, no angular part
//   F         S [K e + D ė; 0] (eq. 5.7, 4.19-4.22), S = I - J_v (J_vᵀ J_v)⁻¹ J_vᵀ (eq. 5.6):
//             the part of the spring-damper wrench that does no work on the virtual
//             manipulator's own motion — the handle slides along the surface freely, leaving it
//             is resisted; the wrench goes back to base axes through R_v (eq. 4.20)
//   τ         J_baseᵀ F + the bias's tangential force + the force loop's + the wrist PD +
//             gravity and friction compensation (eq. 4.21; gravity_tool.hpp's compensation, not a
//             copy of it)
//   force loop  G (|f_t| - f_db) f_t / |f_t| along t1, t2, f_t the hand's measured tangential
//             force (torus.hpp: the felt inertia and friction along the surface over 1 + G)
//
// Orientation (eq. 5.64): "the orientation of the robotic manipulator is not actuated at all" by
// the law above, so a joint-space PD holds the handle to the virtual frame: R_d = R_v R_vh, where
// R_vh is the handle's orientation in R_v at selection (the seed sets R_e = R_v; a fixed offset
// lets the handle be mounted any way — the default geometry has the handle's z along t1). The
// joint error of the wrist (the last three joints of a six-joint arm) is the wrist's inverse
// kinematics linearised at the current q: Δq_w = J_w⁻¹ φ, φ the rotation vector of R_d Rᵀ (twice
// the error quaternion's vector, robot/rotation_error.hpp) and J_w the wrist columns of the
// angular Jacobian, inverted by damped least squares (bounded near the q5 = 0 singularity); its
// rate Δq̇_w = J_w⁻¹ (ω_d - ω) with ω_d = θ̇1 y + θ̇2 t1, the virtual frame's own angular velocity
// (eq. 3.122). So τ_w = J_w⁻¹ (K_p φ + K_d (ω_d - ω)) with scalar gains.
#include "haptos/fx/dls.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/robot/robot_data.hpp"
#include "haptos/robot/rotation_error.hpp"
#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::torus {
namespace {

using fx::Q30;
// Cartesian speeds, m/s and rad/s: ±128, 6.0e-8 (the PUMA's handle stays below 2 m/s).
using QSpeed = fx::Q<24>;
// The spring-damper sum before its cap, N: ±32768, 1.5e-5.
using QForceWide = fx::Q<16>;
// Rotation vector, rad: ±4, 1.9e-9 (|φ| <= π on the short way).
using QRotVec = fx::Q<29>;

constexpr std::size_t kAxes = 3;
constexpr std::size_t kWrench = 6;
constexpr std::size_t kWristJoints = 3;
constexpr std::size_t kArmJoints = 6;  // the wrist PD needs a six-joint arm with a wrist
// Caps that keep the law inside its formats when the handle starts far from the torus (the
// joints' torque limits bind long before: 230 N at the PUMA's handle): error 0.1 m, error rate
// 8 m/s, force 1000 N per axis (the wall tool's caps, wall_tool.hpp).
constexpr QPos kErrorMax = QPos::from_double(0.1);
constexpr QSpeed kErrorRateMax = QSpeed::from_double(8.0);
constexpr QForceWide kForceMax = QForceWide::from_double(1000.0);
// Damping of the wrist's pseudo-inverse: 0.05 (a unitless Jacobian): |Δq| <= |φ| / 0.1 near the
// singularity, plain inverse where the wrist's smallest singular value is well above 0.05.
constexpr QJac kWristDamping = QJac::from_double(0.05);
constexpr int kRotVecFromQuat = 1;  // φ = 2 vec(q_err): one doubling
constexpr QForce kForceDeadband = QForce::from_double(kForceDeadband_N);
// The force loop's ratio |a| / |f_t| <= G <= 40 (its own cap makes it smaller): ±128, 6.0e-8.
using QUnitScale = fx::Q<24>;

QPos clamp_abs(QPos x, QPos limit) { return fx::clamp(x, -limit, limit); }
QSpeed clamp_abs(QSpeed x, QSpeed limit) { return fx::clamp(x, -limit, limit); }

// J rows [r0, r0 + 3) times q̇: the handle's linear (r0 = 0) or angular (r0 = 3) velocity.
Vec3<QSpeed> twist_part(const robot::RobotData& rd, const runtime::EstimatorData& st,
                        std::size_t n_joints, std::size_t r0) {
  Vec3<QSpeed> v;
  for (std::size_t a = 0; a < kAxes; ++a) {
    fx::Accum<QJac::kFracBits + runtime::QJointVel::kFracBits> acc;
    for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
      if (j >= n_joints) {
        break;
      }
      acc.add_product(rd.J_base_tool(r0 + a, j), st.qd_rad_per_s[j]);
    }
    v[a] = fx::round<QSpeed>(acc);
  }
  return v;
}

// The hand's force on the handle, base axes (the F/T force rotated from the sensor frame, the
// gravity tool's convention); zero without a healthy sensor, so the force loop is off then.
Vec3<QForce> hand_force_N(const ToolInput& in) {
  if (in.ft_status != wire::FtStatus::kOk || !in.robot->has_ft_sensor) {
    return Vec3<QForce>{};
  }
  return fx::convert<QForce>(
      fx::matvec<safety::QForceN>(in.robot_data->T_base_sensor.R, in.state->force_N));
}

void wrist_pd(const TorusParams& params, const ToolInput& in, const TorusControlMemory& memory,
              const TorusPoint& desired, const fx::Vec<2, QThetaRate>& theta_rate,
              TorusControlOut& out, JointArray<QTorque>& tau_Nm) {
  const robot::RobotData& rd = *in.robot_data;
  const fx::Rot3 R_d = fx::compose(desired.R_v, memory.R_v_handle);
  out.orientation_error =
      robot::rotation_error(fx::to_quaternion(R_d), fx::to_quaternion(rd.T_base_tool.R));
  const std::size_t n_joints = in.robot->n_joints;
  if (n_joints != kArmJoints) {
    return;
  }
  // ω_d = θ̇1 y + θ̇2 t1 (eq. 3.122, base axes).
  Vec3<QSpeed> w_d = fx::scale<QSpeed>(desired.t1, theta_rate[1]);
  w_d[1] += fx::convert<QSpeed>(theta_rate[0]);
  const Vec3<QSpeed> w = twist_part(rd, *in.state, n_joints, kAxes);
  fx::Vec<kAxes, QForce> b;
  fx::Mat<kAxes, kWristJoints, QJac> J_w;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QRotVec phi = fx::ldexp(fx::convert<QRotVec>(out.orientation_error[a]), kRotVecFromQuat);
    b[a] = fx::mul<QForce>(params.orient_kp_Nm_per_rad, phi) +
           fx::mul<QForce>(params.orient_kd_Nm_s_per_rad, w_d[a] - w[a]);
    for (std::size_t k = 0; k < kWristJoints; ++k) {
      J_w(a, k) = rd.J_base_tool(kAxes + a, n_joints - kWristJoints + k);
    }
  }
  // x = J_wᵀ (J_w J_wᵀ + ρ² I)⁻¹ b = J_w⁻¹ b away from the singularity.
  fx::Vec<kWristJoints, QTorque> tau_w;
  if (fx::dls_solve<QTorque>(J_w, b, kWristDamping, tau_w) != fx::SolveStatus::kOk) {
    return;
  }
  for (std::size_t k = 0; k < kWristJoints; ++k) {
    tau_Nm[n_joints - kWristJoints + k] += tau_w[k];
  }
}

}  // namespace

fx::Vec<2, QForce> torus_force_assist(const TorusParams& params, const TorusPoint& pt,
                                      const Vec3<QForce>& f_hand_N) noexcept {
  const fx::Vec<2, QForce> f_t{{fx::dot<QForce>(pt.t1, f_hand_N), fx::dot<QForce>(pt.t2, f_hand_N)}};
  const QForce f_abs = fx::norm(f_t);
  if (f_abs <= kForceDeadband || params.force_gain.raw <= 0) {
    return fx::Vec<2, QForce>{};
  }
  // |a| = G (|f_t| - f_db), capped; a = |a| f_t / |f_t|.
  const QForce a_abs =
      fx::min(fx::mul<QForce>(params.force_gain, f_abs - kForceDeadband), params.force_max_N);
  const QUnitScale s = fx::div<QUnitScale>(a_abs, f_abs);
  return fx::Vec<2, QForce>{{fx::mul<QForce>(s, f_t[0]), fx::mul<QForce>(s, f_t[1])}};
}

TorusObservation torus_observe(const TorusParams& params, const ToolInput& in,
                               const TorusControlMemory& memory) noexcept {
  TorusObservation obs;
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return obs;
  }
  const robot::RobotData& rd = *in.robot_data;
  const TorusGeometry& geom = params.geometry;
  const Vec3<QPos>& p_m = rd.T_base_tool.p_m;
  obs.closest = torus_closest(geom, p_m, memory.theta_prev);
  const Vec3<QSpeed> v_R = twist_part(rd, *in.state, in.robot->n_joints, 0);
  obs.theta_rate_rad_per_s =
      fx::matvec<QThetaRate>(torus_angle_jacobian(geom, p_m, obs.closest), v_R);
  obs.at_closest = torus_point(geom, obs.closest.theta);
  return obs;
}

void torus_control(const TorusParams& params, const ToolInput& in, TorusControlMemory& memory,
                   const TorusBias& bias, TorusControlOut& out, JointArray<QTorque>& tau_Nm) noexcept {
  torus_control(params, in, memory, torus_observe(params, in, memory), bias, out, tau_Nm);
}

void torus_control(const TorusParams& params, const ToolInput& in, TorusControlMemory& memory,
                   const TorusObservation& obs, const TorusBias& bias, TorusControlOut& out,
                   JointArray<QTorque>& tau_Nm) noexcept {
  out = TorusControlOut{};
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  const robot::RobotData& rd = *in.robot_data;
  const std::size_t n_joints = in.robot->n_joints;
  const TorusGeometry& geom = params.geometry;
  out.p_handle_m = rd.T_base_tool.p_m;
  out.closest = obs.closest;
  if (memory.initialized == 0U) {
    memory.R_v_handle = fx::compose(fx::inverse(obs.at_closest.R_v), rd.T_base_tool.R);
    memory.initialized = 1U;
  }
  memory.theta_prev = out.closest.theta;

  const Vec3<QSpeed> v_R = twist_part(rd, *in.state, n_joints, 0);
  out.theta_rate_rad_per_s = obs.theta_rate_rad_per_s;

  TorusAngles theta_d = out.closest.theta;
  fx::Vec<2, QThetaRate> theta_rate_d = out.theta_rate_rad_per_s;
  if (bias.replace_desired) {
    theta_d = bias.theta_desired;
    theta_rate_d = bias.theta_rate_desired;
    out.desired = torus_point(geom, theta_d);
  } else {
    out.desired = obs.at_closest;
  }
  const TorusPoint& pt = out.desired;
  out.error_m = pt.E_m - out.p_handle_m;
  const Vec3<QSpeed> v_d = fx::matvec<QSpeed>(pt.J_E, theta_rate_d);

  // [K e + D ė; 0] in the virtual frame (eq. 4.19, 5.29-5.32), then S (eq. 5.7).
  const Vec3<QPos> e_v = fx::rotate_inverse(pt.R_v, out.error_m);
  const Vec3<QSpeed> edot_v = fx::rotate_inverse(pt.R_v, v_d - v_R);
  fx::Vec<kWrench, QForce> w_v;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QForceWide f = fx::mul<QForceWide>(params.stiffness_N_per_m, clamp_abs(e_v[a], kErrorMax)) +
                         fx::mul<QForceWide>(params.damping_N_s_per_m,
                                             clamp_abs(edot_v[a], kErrorRateMax));
    w_v[a] = fx::convert<QForce>(fx::clamp(f, -kForceMax, kForceMax));
  }
  const NullSpaceFilter S = null_space_filter(torus_virtual_jacobian(geom, theta_d));
  const fx::Vec<kWrench, QForce> F_v = fx::matvec<QForce>(S, w_v);

  // Back to base axes (eq. 4.20) and the bias's tangential force f = (J_E⁺)ᵀ Q = t1 Q1 / r -
  // t2 Q2 / L2 (J_Eᵀ J_E = diag(r², L2²): t1 ⊥ t2), r = L1 + L2 cθ2 >= L1 - L2 > 0.
  const Vec3<QForce> f_lin_v{{F_v[0], F_v[1], F_v[2]}};
  const Vec3<QForce> m_v{{F_v[3], F_v[4], F_v[5]}};
  Vec3<QForce> f_base = fx::rotate(pt.R_v, f_lin_v);
  const Vec3<QForce> m_base = fx::rotate(pt.R_v, m_v);
  const QPos r_m = geom.L1_m + fx::mul<QPos>(geom.L2_m, fx::cos(theta_d.theta2_rad));
  if (r_m > QPos::zero() && geom.L2_m > QPos::zero()) {
    const QForce f1 = fx::div<QForce>(bias.Q_theta_Nm_per_rad[0], r_m);
    const QForce f2 = fx::div<QForce>(bias.Q_theta_Nm_per_rad[1], geom.L2_m);
    f_base += fx::scale<QForce>(pt.t1, f1) - fx::scale<QForce>(pt.t2, f2);
  }
  // What the constraint and the bias render, for telemetry; the force loop's part separately.
  out.force_base_N = f_base;
  out.force_normal_N = fx::dot<QForce>(pt.n, f_base);
  out.force_t_N[0] = fx::dot<QForce>(pt.t1, f_base);
  out.force_t_N[1] = fx::dot<QForce>(pt.t2, f_base);
  out.force_tangential_N = fx::norm(out.force_t_N);
  out.assist_t_N = torus_force_assist(params, pt, hand_force_N(in));
  f_base += fx::scale<QForce>(pt.t1, out.assist_t_N[0]) + fx::scale<QForce>(pt.t2, out.assist_t_N[1]);

  // τ = J_baseᵀ [f; m] (rows linear then angular).
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= n_joints) {
      break;
    }
    fx::Accum<QJac::kFracBits + QForce::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(rd.J_base_tool(a, j), f_base[a]);
      acc.add_product(rd.J_base_tool(kAxes + a, j), m_base[a]);
    }
    tau_Nm[j] += fx::round<QTorque>(acc);
  }

  wrist_pd(params, in, memory, pt, theta_rate_d, out, tau_Nm);
  add_gravity_compensation(in, params.compensation, tau_Nm);
}

}  // namespace haptos::tools::torus
