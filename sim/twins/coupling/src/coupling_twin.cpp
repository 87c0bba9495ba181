#include "haptos/twins/coupling/coupling_twin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

#include "haptos/model/crba.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/jacobian_dot.hpp"
#include "haptos/model/rotation_error.hpp"

namespace haptos::twins::coupling {
namespace {

constexpr int kLinear = 3;
constexpr double kPivotMinRel = 1.0 / 1048576.0;  // fx kDefaultPivotMinRel, 2^-20
constexpr double kNotFactorable = 2147483647.0;   // the firmware's "2^31 - 1"

using MassLdlt = Eigen::LDLT<model::JointMatrix>;

// x = M⁻¹ v over the model's n joints.
JointVector mass_solve(const model::JointMatrix& M, const JointVector& v) {
  const MassLdlt ldlt(M);
  return ldlt.solve(v);
}

// max D / min D of the LDLᵀ of Γ equilibrated by powers of two as fx/spd.hpp does: S = P⁻¹ Γ P⁻¹,
// P = diag(2^e_i), S_ii in [1/4, 1).
double pivot_ratio(const Matrix6& gamma) {
  Eigen::Matrix<double, 6, 1> p;
  for (int i = 0; i < 6; ++i) {
    if (!(gamma(i, i) > 0.0)) {
      return kNotFactorable;
    }
    const int e = static_cast<int>(std::floor(std::log2(gamma(i, i)) / 2.0)) + 1;
    p[i] = std::ldexp(1.0, e);
  }
  const Matrix6 s = p.cwiseInverse().asDiagonal() * gamma * p.cwiseInverse().asDiagonal();
  Matrix6 L = Matrix6::Identity();
  Eigen::Matrix<double, 6, 1> d;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < i; ++j) {
      double acc = s(i, j);
      for (int k = 0; k < j; ++k) {
        acc -= L(i, k) * L(j, k) * d[k];
      }
      L(i, j) = acc / d[j];
    }
    double piv = s(i, i);
    for (int k = 0; k < i; ++k) {
      piv -= L(i, k) * L(i, k) * d[k];
    }
    if (!(piv > kPivotMinRel * s.diagonal().maxCoeff())) {
      return kNotFactorable;
    }
    d[i] = piv;
  }
  return d.maxCoeff() / d.minCoeff();
}

struct ContactD {
  Vector6 h_wall = Vector6::Zero();
  double penetration_m = 0.0;
  JointVector tau_stop;
};

// The virtual arm's kinematics and contact at (q2, q̇2), and with `dynamics` its J̇ q̇, scaled
// B2 and C q̇ too (virtual_arm.hpp; without, those of the last call are held).
ContactD prepare_virtual(CouplingTwin& t, bool dynamics) {
  const model::RobotModelD& r = t.robot;
  const int n = r.n_joints;
  model::RobotDataD& d = t.d2;
  model::jacobians(r, d, t.q2);
  if (dynamics) {
    model::jacobian_dot_qd(r, d, t.q2, t.qd2);
    model::crba(r, d, t.q2);
    d.M_kg_m2 = t.params.mass_scale * d.M_rigid_kg_m2;
    for (int j = 0; j < n; ++j) {
      d.M_kg_m2(j, j) += r.drives[static_cast<std::size_t>(j)].armature_kg_m2;
    }
    model::velocity_torque(r, d, t.q2, t.qd2);
  }
  ContactD c;
  c.tau_stop = JointVector::Zero(n);
  const double k = t.params.wall_stiffness_N_per_m;
  const double depth = d.T_base_tool.p.x() - kWallX_m;
  if (k > 0.0 && depth > 0.0) {
    c.penetration_m = depth;
    const double xdot = d.J_base_tool.row(0).dot(t.qd2);
    const double f = std::clamp(k * std::min(depth, kWallPenetrationMax_m) + k / t.params.rate_Hz * xdot,
                                0.0, kWallForceMax_N);
    c.h_wall[0] = -f;
  }
  const double w = kStopOmega_rad_per_s;
  for (int j = 0; j < n; ++j) {
    const model::JointD& jd = r.joints[static_cast<std::size_t>(j)];
    const bool above = t.q2[j] > jd.q_max;
    const bool below = t.q2[j] < jd.q_min;
    if (!above && !below) {
      continue;
    }
    const double beyond = t.q2[j] - (above ? jd.q_max : jd.q_min);
    const double tau = -d.M_kg_m2(j, j) * (w * w * beyond + 2.0 * w * t.qd2[j]);
    c.tau_stop[j] = above ? std::min(tau, 0.0) : std::max(tau, 0.0);
  }
  return c;
}

JointVector contact_torque(const model::RobotDataD& d, const ContactD& c) {
  return d.J_base_tool.transpose() * c.h_wall + c.tau_stop;
}

}  // namespace

ArmTermsD arm_terms(const model::RobotDataD& data, const JointVector& qd,
                    const JointVector& tau_ext_Nm, double velocity_scale, const JointVector& mu) {
  const int n = static_cast<int>(qd.size());
  const model::JointMatrix M = data.M_kg_m2.topLeftCorner(n, n);
  const MassLdlt ldlt(M);
  ArmTermsD out;
  out.minv_jt = ldlt.solve(data.J_base_tool.transpose());
  out.gamma = data.J_base_tool * out.minv_jt;
  const JointVector w =
      velocity_scale * data.tau_velocity_Nm + mu.cwiseProduct(qd) - tau_ext_Nm;
  out.a = data.J_base_tool * ldlt.solve(w) - data.Jdot_qd_base_tool;
  return out;
}

OffsetsD offsets_from(const PoseD& T1, const PoseD& T2) {
  return OffsetsD{T2.p - T1.p, T1.R.transpose() * T2.R};
}

Vector6 constraint_error(const PoseD& T1, const PoseD& T2, const OffsetsD& o) {
  Vector6 e;
  e.head<3>() = T2.p - (T1.p + o.dp);
  const Eigen::Quaterniond q2 = model::quaternion_from_rotation(T2.R);
  const Eigen::Quaterniond qd = model::quaternion_from_rotation(T1.R * o.dR);
  e.tail<3>() = 2.0 * model::rotation_error(q2, qd);
  return e;
}

SolutionD solve_coupling(const Matrix6& gamma, const Vector6& b) {
  SolutionD s;
  Vector6 w = Vector6::Ones();
  w.tail<3>().setConstant(kRotationLength_m);
  const Matrix6 gamma_hat = w.asDiagonal() * gamma * w.asDiagonal();
  s.cond_estimate = pivot_ratio(gamma_hat);
  const Matrix6 a = gamma_hat * gamma_hat.transpose() + kRho * kRho * Matrix6::Identity();
  const Vector6 u = w.asDiagonal() * (gamma_hat.transpose() * a.llt().solve(w.asDiagonal() * b));
  for (int r = 0; r < 6; ++r) {
    const double lim = r < kLinear ? kForceMax_N : kMomentMax_Nm;
    const double c = std::clamp(u[r], -lim, lim);
    s.clipped = s.clipped || c != u[r];
    s.u[r] = c;
  }
  return s;
}

CouplingTwin make_twin(const model::RobotModelD& robot, const CouplingParams& p) {
  CouplingTwin t{robot, p, JointVector::Zero(robot.n_joints), JointVector::Zero(robot.n_joints),
                 OffsetsD{}, model::make_data(robot), model::make_data(robot)};
  return t;
}

void anchor(CouplingTwin& t, const JointVector& q1, const JointVector& qd1) {
  t.q2 = q1;
  t.qd2 = qd1;
  if (kElbowJoint < t.robot.n_joints) {
    t.q2[kElbowJoint] += t.params.elbow_offset_rad;
  }
  model::forward_kinematics(t.robot, t.d1, q1);
  model::forward_kinematics(t.robot, t.d2, t.q2);
  t.offsets = offsets_from(t.d1.T_base_tool, t.d2.T_base_tool);
}

CycleD coupling_step(CouplingTwin& t, const JointVector& q1, const JointVector& qd1,
                     const Vector6& h1_tool_base, bool torque_on) {
  const model::RobotModelD& r = t.robot;
  const int n = r.n_joints;
  if (!torque_on) {
    anchor(t, q1, qd1);
  }
  model::RobotDataD& d1 = t.d1;
  model::jacobians(r, d1, q1);
  model::jacobian_dot_qd(r, d1, q1, qd1);
  model::crba(r, d1, q1);
  model::velocity_torque(r, d1, q1, qd1);
  model::gravity_torque(r, d1, q1);
  const JointVector tau_ext1 = d1.J_base_tool.transpose() * h1_tool_base;

  ContactD contact = prepare_virtual(t, true);
  const JointVector mu = JointVector::Zero(n);
  const ArmTermsD t1 = arm_terms(d1, qd1, tau_ext1, 1.0, mu);
  const ArmTermsD t2 = arm_terms(t.d2, t.qd2, contact_torque(t.d2, contact), t.params.mass_scale, mu);

  CycleD c;
  c.e = constraint_error(d1.T_base_tool, t.d2.T_base_tool, t.offsets);
  c.ydot = t.d2.J_base_tool * t.qd2 - d1.J_base_tool * qd1;
  c.a1 = t1.a;
  c.a2 = t2.a;
  c.gamma = t1.gamma + t2.gamma;
  const Vector6 b = t2.a - t1.a - t.params.kd_per_s.cwiseProduct(c.ydot) -
                    t.params.kp_per_s2.cwiseProduct(c.e);
  c.solution = solve_coupling(c.gamma, b);
  c.penetration_m = contact.penetration_m;
  c.h_wall = contact.h_wall;
  c.tau1_Nm = -(d1.J_base_tool.transpose() * c.solution.u) + t.params.gravity_scale * d1.tau_gravity_Nm;
  if (!torque_on) {
    return c;
  }
  const int n_sub =
      std::max(1, static_cast<int>(std::ceil(kVirtualStepRate_Hz / t.params.rate_Hz - 1e-9)));
  const double h = 1.0 / (t.params.rate_Hz * n_sub);
  for (int k = 0; k < n_sub; ++k) {
    if (k > 0) {
      contact = prepare_virtual(t, t.params.renew_substep_dynamics);
    }
    const JointVector tau = t.d2.J_base_tool.transpose() * (c.solution.u + contact.h_wall) +
                            contact.tau_stop - t.params.mass_scale * t.d2.tau_velocity_Nm -
                            mu.cwiseProduct(t.qd2);
    const JointVector qdd = mass_solve(t.d2.M_kg_m2.topLeftCorner(n, n), tau);
    t.q2 += h * (t.qd2 + 0.5 * h * qdd);
    t.qd2 += h * qdd;
  }
  return c;
}

}  // namespace haptos::twins::coupling
