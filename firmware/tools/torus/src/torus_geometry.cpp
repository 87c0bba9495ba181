// Torus kinematics, closest point and the virtual Jacobians (seed 000 §3.3, eq. 3.114-3.143).
#include "haptos/fx/atan2.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/trig.hpp"
#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::torus {
namespace {

using fx::Q30;

constexpr QPos kDegenerate = QPos::from_double(kDegenerate_m);
constexpr std::size_t kX = 0;
constexpr std::size_t kY = 1;
constexpr std::size_t kZ = 2;

}  // namespace

TorusPoint torus_point(const TorusGeometry& geom, const TorusAngles& theta) noexcept {
  const fx::SinCos a1 = fx::sincos(theta.theta1_rad);
  const fx::SinCos a2 = fx::sincos(theta.theta2_rad);
  TorusPoint pt;
  // r = L1 + L2 cθ2: the distance of E from the symmetry axis (eq. 3.115).
  const QPos r_m = geom.L1_m + fx::mul<QPos>(geom.L2_m, a2.cos);
  pt.E_m[kX] = geom.C_m[kX] + fx::mul<QPos>(r_m, a1.sin);
  pt.E_m[kY] = geom.C_m[kY] - fx::mul<QPos>(geom.L2_m, a2.sin);
  pt.E_m[kZ] = geom.C_m[kZ] + fx::mul<QPos>(r_m, a1.cos);
  // eq. 3.118-3.120
  pt.t1 = fx::Vec3_Q30{{a1.cos, Q30::zero(), -a1.sin}};
  pt.t2 = fx::Vec3_Q30{{a1.sin * a2.sin, a2.cos, a1.cos * a2.sin}};
  pt.n = fx::Vec3_Q30{{a1.sin * a2.cos, -a2.sin, a1.cos * a2.cos}};
  for (std::size_t i = 0; i < 3; ++i) {
    pt.R_v(i, 0) = pt.t1[i];
    pt.R_v(i, 1) = pt.t2[i];
    pt.R_v(i, 2) = pt.n[i];
    // dE/dθ1 = r t1, dE/dθ2 = -L2 t2 (eq. 3.124-3.125 in base axes).
    pt.J_E(i, 0) = fx::mul<QJac>(r_m, pt.t1[i]);
    pt.J_E(i, 1) = -fx::mul<QJac>(geom.L2_m, pt.t2[i]);
  }
  return pt;
}

TorusClosest torus_closest(const TorusGeometry& geom, const Vec3<QPos>& p_m,
                           const TorusAngles& fallback) noexcept {
  TorusClosest c;
  const QPos dx = p_m[kX] - geom.C_m[kX];
  const QPos dy = p_m[kY] - geom.C_m[kY];
  const QPos dz = p_m[kZ] - geom.C_m[kZ];
  const QPos rho_m = fx::norm(fx::Vec<2, QPos>{{dx, dz}});
  // θ1: the half plane through the axis that holds p (eq. 3.135). On the axis every half plane
  // does: keep the fallback's, and measure p's radial coordinate in it (it may be negative).
  QPos radial_m = rho_m;
  if (rho_m < kDegenerate) {
    c.flags |= kTorusOnAxis;
    c.theta.theta1_rad = fallback.theta1_rad;
    const fx::SinCos a1 = fx::sincos(fallback.theta1_rad);
    radial_m = fx::mul<QPos>(dx, a1.sin) + fx::mul<QPos>(dz, a1.cos);
  } else {
    c.theta.theta1_rad = fx::atan2<QTheta>(dx, dz);
  }
  // θ2: the direction from the centre circle's point in that half plane to p (eq. 3.135 with
  // ρ - L1 = (z_r - z_c) / cθ1 - L1, without the division by cθ1).
  const QPos b_m = radial_m - geom.L1_m;
  const QPos a_m = -dy;
  const QPos q_m = fx::norm(fx::Vec<2, QPos>{{a_m, b_m}});
  if (q_m < kDegenerate) {
    c.flags |= kTorusOnCentreCircle;
    c.theta.theta2_rad = fallback.theta2_rad;
  } else {
    c.theta.theta2_rad = fx::atan2<QTheta>(a_m, b_m);
  }
  c.distance_m = q_m - geom.L2_m;
  return c;
}

fx::Mat<2, 3, QThetaJac> torus_angle_jacobian(const TorusGeometry& geom, const Vec3<QPos>& p_m,
                                              const TorusClosest& closest) noexcept {
  // θ1 = atan2(dx, dz): dθ1/dp = (cθ1, 0, -sθ1) / ρ. θ2 = atan2(a, b), a = y_c - y,
  // b = ρ - L1, q = |(a, b)|: dθ2/dp = (cθ2 da - sθ2 db) / q with da = -dy and
  // db = sθ1 dx + cθ1 dz, i.e. -(sθ2 sθ1, cθ2, sθ2 cθ1) / q (eq. 3.138-3.143).
  fx::Mat<2, 3, QThetaJac> J;
  const fx::SinCos a1 = fx::sincos(closest.theta.theta1_rad);
  const fx::SinCos a2 = fx::sincos(closest.theta.theta2_rad);
  const QPos dx = p_m[kX] - geom.C_m[kX];
  const QPos dy = p_m[kY] - geom.C_m[kY];
  const QPos dz = p_m[kZ] - geom.C_m[kZ];
  const QPos rho_m = fx::norm(fx::Vec<2, QPos>{{dx, dz}});
  if ((closest.flags & kTorusOnAxis) == 0U) {
    const QThetaJac inv_rho = fx::reciprocal<QThetaJac>(fx::max(rho_m, kDegenerate));
    J(0, kX) = fx::mul<QThetaJac>(a1.cos, inv_rho);
    J(0, kZ) = -fx::mul<QThetaJac>(a1.sin, inv_rho);
  }
  if ((closest.flags & kTorusOnCentreCircle) == 0U) {
    const QPos radial_m = fx::mul<QPos>(dx, a1.sin) + fx::mul<QPos>(dz, a1.cos);
    const QPos q_m = fx::norm(fx::Vec<2, QPos>{{-dy, radial_m - geom.L1_m}});
    const QThetaJac inv_q = fx::reciprocal<QThetaJac>(fx::max(q_m, kDegenerate));
    J(1, kX) = -fx::mul<QThetaJac>(a2.sin * a1.sin, inv_q);
    J(1, kY) = -fx::mul<QThetaJac>(a2.cos, inv_q);
    J(1, kZ) = -fx::mul<QThetaJac>(a2.sin * a1.cos, inv_q);
  }
  return J;
}

fx::Mat<6, 2, QJac> torus_virtual_jacobian(const TorusGeometry& geom,
                                           const TorusAngles& theta) noexcept {
  // eq. 3.129 with eq. 3.122-3.125: v = ((L1 + L2 cθ2) θ̇1, -L2 θ̇2, 0) and
  // ω = (θ̇2, cθ2 θ̇1, -sθ2 θ̇1) in the virtual end effector frame.
  const fx::SinCos a2 = fx::sincos(theta.theta2_rad);
  fx::Mat<6, 2, QJac> J;
  J(0, 0) = geom.L1_m + fx::mul<QPos>(geom.L2_m, a2.cos);
  J(1, 1) = -geom.L2_m;
  J(3, 1) = QJac::one();
  J(4, 0) = fx::convert<QJac>(a2.cos);
  J(5, 0) = -fx::convert<QJac>(a2.sin);
  return J;
}

NullSpaceFilter null_space_filter(const fx::Mat<6, 2, QJac>& J_v) noexcept {
  // S = I - J (JᵀJ)⁻¹ Jᵀ (eq. 5.3-5.6). The Gram matrix's diagonal is >= 1 (each column has a
  // unit angular part) and <= 1 + (L1 + L2)² <= 3.25 (the parameter ranges), so JᵀJ, its
  // determinant and the inverse (entries <= 1 for the torus's orthogonal columns) fit Q28/Q30.
  using QGram = fx::Q<28>;
  const fx::Mat<2, 2, QGram> G = fx::matmul<QGram>(fx::transpose(J_v), J_v);
  const QGram det = fx::mul<QGram>(G(0, 0), G(1, 1)) - fx::mul<QGram>(G(0, 1), G(1, 0));
  fx::Mat<2, 2, Q30> G_inv;
  G_inv(0, 0) = fx::div<Q30>(G(1, 1), det);
  G_inv(1, 1) = fx::div<Q30>(G(0, 0), det);
  G_inv(0, 1) = -fx::div<Q30>(G(0, 1), det);
  G_inv(1, 0) = G_inv(0, 1);
  const fx::Mat<6, 2, QJac> K = fx::matmul<QJac>(J_v, G_inv);
  NullSpaceFilter S = fx::matmul_transposed<Q30>(K, J_v);
  for (std::size_t i = 0; i < S.e.size(); ++i) {
    S.e[i] = -S.e[i];
  }
  for (std::size_t i = 0; i < 6; ++i) {
    S(i, i) += Q30::one();
  }
  return S;
}

}  // namespace haptos::tools::torus
