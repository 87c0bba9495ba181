// The torus twin in double: the firmware's formulas (torus_geometry.cpp, torus_control.cpp)
// without rounding.
#include "haptos/twins/torus/torus_twin.hpp"

#include <algorithm>
#include <cmath>

#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/rotation_error.hpp"

namespace haptos::twins::torus {
namespace {

constexpr double kErrorMax_m = 0.1;
constexpr double kErrorRateMax_m_per_s = 8.0;
constexpr double kForceMax_N = 1000.0;
constexpr double kWristDamping = 0.05;
constexpr int kArmJoints = 6;
constexpr int kWristJoints = 3;

}  // namespace

TorusPointD torus_point(const TorusGeometryD& g, const Eigen::Vector2d& th) {
  const double s1 = std::sin(th[0]);
  const double c1 = std::cos(th[0]);
  const double s2 = std::sin(th[1]);
  const double c2 = std::cos(th[1]);
  const double r = g.L1_m + g.L2_m * c2;
  TorusPointD pt;
  pt.E_m = g.C_m + Eigen::Vector3d(s1 * r, -g.L2_m * s2, c1 * r);
  pt.t1 = Eigen::Vector3d(c1, 0.0, -s1);
  pt.t2 = Eigen::Vector3d(s1 * s2, c2, c1 * s2);
  pt.n = Eigen::Vector3d(s1 * c2, -s2, c1 * c2);
  pt.R_v.col(0) = pt.t1;
  pt.R_v.col(1) = pt.t2;
  pt.R_v.col(2) = pt.n;
  pt.J_E.col(0) = r * pt.t1;
  pt.J_E.col(1) = -g.L2_m * pt.t2;
  return pt;
}

TorusClosestD torus_closest(const TorusGeometryD& g, const Eigen::Vector3d& p,
                            const Eigen::Vector2d& fallback) {
  TorusClosestD c;
  const Eigen::Vector3d d = p - g.C_m;
  const double rho = std::hypot(d.x(), d.z());
  double radial = rho;
  if (rho < kDegenerate_m) {
    c.flags |= kOnAxis;
    c.theta_rad[0] = fallback[0];
    radial = d.x() * std::sin(fallback[0]) + d.z() * std::cos(fallback[0]);
  } else {
    c.theta_rad[0] = std::atan2(d.x(), d.z());
  }
  const double a = -d.y();
  const double b = radial - g.L1_m;
  const double q = std::hypot(a, b);
  if (q < kDegenerate_m) {
    c.flags |= kOnCentreCircle;
    c.theta_rad[1] = fallback[1];
  } else {
    c.theta_rad[1] = std::atan2(a, b);
  }
  c.distance_m = q - g.L2_m;
  return c;
}

Eigen::Matrix<double, 2, 3> torus_angle_jacobian(const TorusGeometryD& g, const Eigen::Vector3d& p,
                                                 const TorusClosestD& c) {
  Eigen::Matrix<double, 2, 3> J = Eigen::Matrix<double, 2, 3>::Zero();
  const double s1 = std::sin(c.theta_rad[0]);
  const double c1 = std::cos(c.theta_rad[0]);
  const double s2 = std::sin(c.theta_rad[1]);
  const double c2 = std::cos(c.theta_rad[1]);
  const Eigen::Vector3d d = p - g.C_m;
  const double rho = std::hypot(d.x(), d.z());
  if ((c.flags & kOnAxis) == 0U) {
    const double inv = 1.0 / std::max(rho, kDegenerate_m);
    J(0, 0) = c1 * inv;
    J(0, 2) = -s1 * inv;
  }
  if ((c.flags & kOnCentreCircle) == 0U) {
    const double radial = d.x() * s1 + d.z() * c1;
    const double inv = 1.0 / std::max(std::hypot(d.y(), radial - g.L1_m), kDegenerate_m);
    J(1, 0) = -s2 * s1 * inv;
    J(1, 1) = -c2 * inv;
    J(1, 2) = -s2 * c1 * inv;
  }
  return J;
}

Eigen::Matrix<double, 6, 2> torus_virtual_jacobian(const TorusGeometryD& g,
                                                   const Eigen::Vector2d& th) {
  Eigen::Matrix<double, 6, 2> J = Eigen::Matrix<double, 6, 2>::Zero();
  J(0, 0) = g.L1_m + g.L2_m * std::cos(th[1]);
  J(1, 1) = -g.L2_m;
  J(3, 1) = 1.0;
  J(4, 0) = std::cos(th[1]);
  J(5, 0) = -std::sin(th[1]);
  return J;
}

Eigen::Matrix<double, 6, 6> null_space_filter(const Eigen::Matrix<double, 6, 2>& J) {
  const Eigen::Matrix2d G = J.transpose() * J;
  return Eigen::Matrix<double, 6, 6>::Identity() - J * G.inverse() * J.transpose();
}

Eigen::Vector2d torus_force_assist(const TorusParamsD& p, const TorusPointD& pt,
                                   const Eigen::Vector3d& f_hand_N) {
  const Eigen::Vector2d f_t(pt.t1.dot(f_hand_N), pt.t2.dot(f_hand_N));
  const double f_abs = f_t.norm();
  if (f_abs <= kForceDeadband_N || p.force_gain <= 0.0) {
    return Eigen::Vector2d::Zero();
  }
  const double a_abs = std::min(p.force_gain * (f_abs - kForceDeadband_N), p.force_max_N);
  return (a_abs / f_abs) * f_t;
}

model::JointVector torus_torque(const TorusParamsD& p, const model::RobotModelD& m,
                                const model::JointVector& q, const model::JointVector& qd,
                                TorusMemoryD& memory, TorusOutD& out) {
  model::RobotDataD d = model::make_data(m);
  model::jacobians(m, d, q);
  const Eigen::Vector3d R = d.T_base_tool.p;
  out.closest = torus_closest(p.geometry, R, memory.theta_prev_rad);
  if (!memory.initialized) {
    memory.R_v_handle = torus_point(p.geometry, out.closest.theta_rad).R_v.transpose() *
                        d.T_base_tool.R;
    memory.initialized = true;
  }
  memory.theta_prev_rad = out.closest.theta_rad;
  const Eigen::Vector3d v_R = d.J_base_tool.topRows<3>() * qd;
  out.theta_rate_rad_per_s = torus_angle_jacobian(p.geometry, R, out.closest) * v_R;
  out.desired = torus_point(p.geometry, out.closest.theta_rad);
  const TorusPointD& pt = out.desired;
  out.error_m = pt.E_m - R;
  const Eigen::Vector3d v_d = pt.J_E * out.theta_rate_rad_per_s;
  const Eigen::Vector3d e_v = pt.R_v.transpose() * out.error_m;
  const Eigen::Vector3d edot_v = pt.R_v.transpose() * (v_d - v_R);
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  for (int a = 0; a < 3; ++a) {
    const double f = p.stiffness_N_per_m * std::clamp(e_v[a], -kErrorMax_m, kErrorMax_m) +
                     p.damping_N_s_per_m *
                         std::clamp(edot_v[a], -kErrorRateMax_m_per_s, kErrorRateMax_m_per_s);
    w[a] = std::clamp(f, -kForceMax_N, kForceMax_N);
  }
  const Eigen::Matrix<double, 6, 1> F =
      null_space_filter(torus_virtual_jacobian(p.geometry, out.closest.theta_rad)) * w;
  Eigen::Matrix<double, 6, 1> wrench;
  wrench.head<3>() = pt.R_v * F.head<3>();
  wrench.tail<3>() = pt.R_v * F.tail<3>();
  model::JointVector tau = d.J_base_tool.transpose() * wrench;
  out.force_base_N = wrench.head<3>();
  out.force_normal_N = pt.n.dot(out.force_base_N);
  out.force_t_N = Eigen::Vector2d(pt.t1.dot(out.force_base_N), pt.t2.dot(out.force_base_N));

  if (m.n_joints == kArmJoints) {
    const Eigen::Matrix3d R_d = pt.R_v * memory.R_v_handle;
    const Eigen::Vector3d phi =
        2.0 * model::rotation_error(model::quaternion_from_rotation(R_d),
                                    model::quaternion_from_rotation(d.T_base_tool.R));
    const Eigen::Vector3d w_d =
        out.theta_rate_rad_per_s[0] * Eigen::Vector3d::UnitY() + out.theta_rate_rad_per_s[1] * pt.t1;
    const Eigen::Vector3d omega = d.J_base_tool.bottomRows<3>() * qd;
    const Eigen::Vector3d b = p.orient_kp_Nm_per_rad * phi + p.orient_kd_Nm_s_per_rad * (w_d - omega);
    const Eigen::Matrix3d J_w = d.J_base_tool.block<3, 3>(3, kArmJoints - kWristJoints);
    const Eigen::Vector3d tau_w =
        J_w.transpose() *
        (J_w * J_w.transpose() + kWristDamping * kWristDamping * Eigen::Matrix3d::Identity())
            .ldlt()
            .solve(b);
    tau.tail<kWristJoints>() += tau_w;
  }
  return tau;
}

}  // namespace haptos::twins::torus
