#include "haptos/twins/phantom/contact_twin.hpp"

#include <cmath>

#include "haptos/model/crba.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/jacobian_dot.hpp"
#include "haptos/model/ldlt.hpp"

namespace haptos::twins::phantom {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kHalfPi = 1.5707963267948966;
constexpr double kCircleH_m = -0.025;
constexpr double kCircleY0_m = 0.020;
constexpr double kCircleK_m = 0.0;
constexpr double kRhoMin_m = 1.0e-3;

}  // namespace

ConstraintEvalD evaluate_constraint(const model::RobotModelD& robot, model::RobotDataD& data,
                                    const ConstraintD& c, const JointVector& q,
                                    const JointVector& qd) {
  model::forward_kinematics(robot, data, q);
  model::jacobians(robot, data, q);
  model::jacobian_dot_qd(robot, data, q, qd);
  const Eigen::Vector3d p = data.T_base_tool.p;
  const Eigen::Matrix3Xd J = data.J_base_tool.topRows<3>();
  const Eigen::Vector3d a = data.Jdot_qd_base_tool.head<3>();
  ConstraintEvalD e;
  switch (c.shape) {
    case Shape::kSeedPlane: {
      const double q2 = q[1];
      const double q3 = q[1] + q[2];
      const double qd2 = qd[1];
      const double qd3 = qd[1] + qd[2];
      e.phi_m = kL2_m - kL2_m * std::cos(q3) + kL1_m * std::sin(q2) - c.level_m;
      e.J_phi = {0.0, kL1_m * std::cos(q2) + kL2_m * std::sin(q3), kL2_m * std::sin(q3)};
      e.Jdot_phi_qd_m_per_s2 = kL2_m * std::cos(q3) * qd3 * qd3 - kL1_m * std::sin(q2) * qd2 * qd2;
      e.n_base = Eigen::Vector3d::UnitZ();
      break;
    }
    case Shape::kPlane:
      e.n_base = c.normal.normalized();
      e.phi_m = e.n_base.dot(p) - c.level_m;
      e.J_phi = (e.n_base.transpose() * J).transpose();
      e.Jdot_phi_qd_m_per_s2 = e.n_base.dot(a);
      break;
    case Shape::kSphere: {
      const Eigen::Vector3d d = p - c.centre_m;
      const double rho = d.norm();
      e.n_base = rho > 0.0 ? Eigen::Vector3d(d / rho) : Eigen::Vector3d::UnitZ();
      e.phi_m = rho - c.level_m;
      e.J_phi = (e.n_base.transpose() * J).transpose();
      const Eigen::Vector3d v = J * qd;
      const double u_v = e.n_base.dot(v);
      e.Jdot_phi_qd_m_per_s2 =
          e.n_base.dot(a) + (v.squaredNorm() - u_v * u_v) / std::max(rho, kRhoMin_m);
      break;
    }
  }
  e.phi_dot_m_per_s = e.J_phi.dot(qd);
  return e;
}

ContactForceD constrained_lagrangian(const model::RobotModelD& robot, model::RobotDataD& data,
                                     const ConstraintEvalD& e, const ObjectD& obj,
                                     const JointVector& q, const JointVector& qd) {
  model::crba(robot, data, q);
  ContactForceD out;
  if (!model::ldlt_factor(robot, data)) {
    return out;
  }
  JointVector w = e.J_phi;
  model::ldlt_solve(robot, data, w, w);
  const double a = e.J_phi.dot(w);
  out.m_normal_kg = 1.0 / a;
  const JointVector cqd = model::velocity_torque(robot, data, q, qd);
  const double device = w.dot(cqd) - e.Jdot_phi_qd_m_per_s2;
  if (obj.kind == ObjectKind::kDynamic) {
    const double object =
        -(obj.b_N_s_per_m * e.phi_dot_m_per_s +
          obj.k_N_per_m * (e.phi_m + e.phi_dot_m_per_s * obj.lead_s)) / obj.m_kg;
    out.lambda_N = out.m_normal_kg * (object + device);
  } else {
    out.lambda_N =
        -(obj.b_N_s_per_m * e.phi_dot_m_per_s + obj.k_N_per_m * e.phi_m) + out.m_normal_kg * device;
  }
  out.f_r = e.J_phi.squaredNorm() * out.lambda_N;
  out.tau_Nm = e.J_phi * out.lambda_N;
  return out;
}

SurfaceTorqueD surface_torque(const SurfaceD& s, double t_s, const ConstraintEvalD& e,
                              const model::RobotDataD& data, const JointVector& qd,
                              double lambda_N) {
  SurfaceTorqueD out;
  out.texture_Nm = s.amp_Nm * (std::sin(kTwoPi * s.f_Hz * t_s) + 1.0);
  if (s.load_from_normal_force) {
    out.load_N = std::max(lambda_N, 0.0);
  } else {
    const double seed_q2 = e.J_phi[1] - e.J_phi[2];
    const double seed_norm =
        std::sqrt(e.J_phi[0] * e.J_phi[0] + seed_q2 * seed_q2 + e.J_phi[2] * e.J_phi[2]);
    const double in_plane = std::hypot(e.J_phi[0], e.J_phi[2]);
    out.load_N = std::abs(s.R_N * std::sin(kTwoPi * s.fR_Hz * t_s) *
                          (seed_norm > 0.0 ? in_plane / seed_norm : 0.0));
  }
  const Eigen::Matrix3Xd J = data.J_base_tool.topRows<3>();
  const Eigen::Vector3d v = J * qd;
  const Eigen::Vector3d v_t = v - e.n_base * e.n_base.dot(v);
  const Eigen::Vector3d f_t = -s.mu * out.load_N * v_t;
  out.tangential_N = f_t.norm();
  const double grad = e.J_phi.norm();
  out.tau_Nm = J.transpose() * f_t + (grad > 0.0 ? Eigen::Vector3d(e.J_phi / grad * out.texture_Nm)
                                                 : Eigen::Vector3d::Zero());
  return out;
}

Eigen::Vector3d circle_centre_m() {
  return {kL1_m + kCircleK_m, kCircleH_m, kCircleY0_m - kL2_m};
}

Eigen::Vector3d circle_point_m(double radius_m, double phase_turns) {
  const double angle = kTwoPi * phase_turns;
  return circle_centre_m() +
         Eigen::Vector3d(radius_m * std::sin(angle), radius_m * std::cos(angle), 0.0);
}

bool phantom_ik(const Eigen::Vector3d& p_m, Eigen::Vector3d& q_rad) {
  const double rho = std::hypot(p_m[0], p_m[1]);
  const double d = std::hypot(rho, p_m[2]);
  if (d >= 2.0 * kL1_m || d == 0.0) {
    return false;
  }
  const double gamma = std::acos(d / (2.0 * kL1_m));
  const double beta = std::atan2(p_m[2], rho);
  const double q2 = beta + gamma;
  const double q3 = beta - gamma + kHalfPi;
  q_rad = {rho == 0.0 ? 0.0 : std::atan2(p_m[1], p_m[0]), q2, q3 - q2};
  return true;
}

Eigen::Vector3d phantom_fk(const Eigen::Vector3d& q_rad) {
  const double q3 = q_rad[1] + q_rad[2];
  const double r = kL1_m * std::cos(q_rad[1]) + kL2_m * std::sin(q3);
  return {std::cos(q_rad[0]) * r, std::sin(q_rad[0]) * r,
          kL1_m * std::sin(q_rad[1]) - kL2_m * std::cos(q3)};
}

}  // namespace haptos::twins::phantom
