#include "haptos/tools/phantom/constraint.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/trig.hpp"

namespace haptos::tools::phantom {
namespace {

constexpr std::size_t kAxes = 3;
constexpr QPos kL1 = QPos::from_double(kL1_m);
constexpr QPos kL2 = QPos::from_double(kL2_m);
// Tip velocity and acceleration from the robot library: m/s in Q28, m/s² in Q17 (robot QAcc).
using QTipVel = fx::Q<28>;

fx::Vec<3, QJac> gradient_row(const fx::Vec<3, QUnit>& n, const robot::RobotData& data) {
  fx::Vec<3, QJac> g;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    fx::Accum<QUnit::kFracBits + QJac::kFracBits> acc;
    for (std::size_t a = 0; a < kAxes; ++a) {
      acc.add_product(n[a], data.J_base_tool(a, j));
    }
    g[j] = fx::round<QJac>(acc);
  }
  return g;
}

fx::Vec<3, QTipVel> tip_velocity(const robot::RobotData& data) {
  fx::Vec<3, QTipVel> v;
  for (std::size_t a = 0; a < kAxes; ++a) {
    fx::Accum<QJac::kFracBits + QJointVel::kFracBits> acc;
    for (std::size_t j = 0; j < kPhantomJoints; ++j) {
      acc.add_product(data.J_base_tool(a, j), data.qd[j]);
    }
    v[a] = fx::round<QTipVel>(acc);
  }
  return v;
}

QPhiAcc normal_accel(const fx::Vec<3, QUnit>& n, const robot::RobotData& data) {
  fx::Accum<QUnit::kFracBits + robot::QAcc::kFracBits> acc;
  for (std::size_t a = 0; a < kAxes; ++a) {
    acc.add_product(n[a], data.Jdot_qd_base_tool[a]);
  }
  return fx::round<QPhiAcc>(acc);
}

QPhiRate rate_of(const fx::Vec<3, QJac>& J_phi, const robot::RobotData& data) {
  fx::Accum<QJac::kFracBits + QJointVel::kFracBits> acc;
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    acc.add_product(J_phi[j], data.qd[j]);
  }
  return fx::round<QPhiRate>(acc);
}

// φ from sin/cos of q2 and q2 + q3 (shared by seed_plane_phi and seed_plane's J_φ, J̇_φ q̇).
QPos plane_phi(const fx::SinCos& sc2, const fx::SinCos& sc3, QPos y0_m) {
  return kL2 - fx::mul<QPos>(kL2, sc3.cos) + fx::mul<QPos>(kL1, sc2.sin) - y0_m;
}

void seed_plane(const ConstraintParams& c, const robot::RobotData& data, ConstraintEval& e) {
  const QJointPos q3 = data.q[1] + data.q[2];
  const fx::SinCos sc2 = fx::sincos(data.q[1]);
  const fx::SinCos sc3 = fx::sincos(q3);
  e.phi_m = plane_phi(sc2, sc3, c.level_m);
  const QJac l2s3 = fx::mul<QJac>(kL2, sc3.sin);
  e.J_phi = {{QJac::zero(), fx::mul<QJac>(kL1, sc2.cos) + l2s3, l2s3}};
  const QJointVel qd2 = data.qd[1];
  const QJointVel qd3 = data.qd[1] + data.qd[2];
  // −l1 s2 q̇2² + l2 c3 q̇3²: squares in Q16 rad²/s² (±32768: |q̇| <= 46 rad/s gives 2100).
  const fx::Q<16> qd2_sq = fx::mul<fx::Q<16>>(qd2, qd2);
  const fx::Q<16> qd3_sq = fx::mul<fx::Q<16>>(qd3, qd3);
  e.Jdot_phi_qd_m_per_s2 = fx::mul<QPhiAcc>(fx::mul<QPos>(kL2, sc3.cos), qd3_sq) -
                           fx::mul<QPhiAcc>(fx::mul<QPos>(kL1, sc2.sin), qd2_sq);
  e.n_base = {{QUnit::zero(), QUnit::zero(), QUnit::one()}};
}

void plane(const ConstraintParams& c, const robot::RobotData& data, ConstraintEval& e) {
  e.n_base = c.normal;
  e.phi_m = fx::dot<QPos>(c.normal, data.T_base_tool.p_m) - c.level_m;
  e.J_phi = gradient_row(c.normal, data);
  e.Jdot_phi_qd_m_per_s2 = normal_accel(c.normal, data);
}

void sphere(const ConstraintParams& c, const robot::RobotData& data, ConstraintEval& e) {
  fx::Vec<3, QPos> d;
  for (std::size_t a = 0; a < kAxes; ++a) {
    d[a] = data.T_base_tool.p_m[a] - c.centre_m[a];
  }
  const QPos rho = fx::sqrt(fx::norm_sq<QPos>(d));
  if (rho.raw == 0) {  // the centre itself: any direction is the normal; take +z
    e.n_base = {{QUnit::zero(), QUnit::zero(), QUnit::one()}};
  } else {
    for (std::size_t a = 0; a < kAxes; ++a) {
      e.n_base[a] = fx::div<QUnit>(d[a], rho);
    }
  }
  e.phi_m = rho - c.level_m;
  e.J_phi = gradient_row(e.n_base, data);
  const fx::Vec<3, QTipVel> v = tip_velocity(data);
  // The curvature term (|v|² − (u·v)²)/ρ, m/s²; ρ below 1 mm is clipped there (the term's
  // 1/ρ would leave its format; the tip is then 1 mm from the centre, deep inside any object).
  constexpr QPos kRhoMin = QPos::from_double(1.0e-3);
  const fx::Q<24> v_sq = fx::norm_sq<fx::Q<24>>(v);
  const fx::Q<28> u_v = fx::dot<fx::Q<28>>(e.n_base, v);
  const fx::Q<24> tangential_sq = v_sq - fx::mul<fx::Q<24>>(u_v, u_v);
  e.Jdot_phi_qd_m_per_s2 =
      normal_accel(e.n_base, data) + fx::div<QPhiAcc>(tangential_sq, fx::max(rho, kRhoMin));
}

}  // namespace

QPos seed_plane_phi(const JointArray<QJointPos>& q_rad, QPos y0_m) noexcept {
  return plane_phi(fx::sincos(q_rad[1]), fx::sincos(q_rad[1] + q_rad[2]), y0_m);
}

ConstraintEval evaluate_constraint(const ConstraintParams& c,
                                   const robot::RobotData& data) noexcept {
  ConstraintEval e;
  switch (c.shape) {
    case Shape::kSeedPlane:
      seed_plane(c, data, e);
      break;
    case Shape::kPlane:
      plane(c, data, e);
      break;
    case Shape::kSphere:
      sphere(c, data, e);
      break;
  }
  e.phi_dot_m_per_s = rate_of(e.J_phi, data);
  return e;
}

}  // namespace haptos::tools::phantom
