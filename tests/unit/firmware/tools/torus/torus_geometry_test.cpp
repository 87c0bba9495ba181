// Torus kinematics and the closest-point map (seed 000 eq. 3.114-3.143) in fixed point.
// Tolerances: positions are Q28 (3.7e-9 m) products of Q30 sines (1 LSB = 9.3e-10, trig.hpp:
// <= 2 LSB) and lengths <= 1.5 m, so E is within ~1e-8 m of exact; 1e-7 m leaves room. The
// closest point's angles come from atan2 (<= 1 LSB of Q29) of Q28 differences: 1e-7 rad.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "haptos/tools/torus/torus.hpp"

namespace haptos::tools::torus {
namespace {

constexpr double kPosTol_m = 1e-7;
constexpr double kUnitTol = 1e-8;
constexpr int kRandomPoints = 100'000;
constexpr std::uint64_t kSeed = 5;
constexpr double kPi = 3.14159265358979323846;

TorusGeometry geometry(double L1, double L2, double cx, double cy, double cz) {
  TorusGeometry g;
  g.L1_m = QPos::from_double(L1);
  g.L2_m = QPos::from_double(L2);
  g.C_m = Vec3<QPos>{{QPos::from_double(cx), QPos::from_double(cy), QPos::from_double(cz)}};
  return g;
}

TorusAngles angles(double t1, double t2) {
  return TorusAngles{QTheta::from_double(t1), QTheta::from_double(t2)};
}

struct PointD {
  double x, y, z;
};

// E in double (eq. 3.115): the reference of these tests.
PointD e_ref(double L1, double L2, const PointD& C, double t1, double t2) {
  const double r = L1 + L2 * std::cos(t2);
  return PointD{C.x + std::sin(t1) * r, C.y - L2 * std::sin(t2), C.z + std::cos(t1) * r};
}

double dist(const PointD& a, const PointD& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

TEST(TorusPoint, FrameIsOrthonormalAndEMatchesEq3115) {
  const TorusGeometry g = geometry(0.2, 0.1, 0.648, 0.141, 0.85);
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int i = 0; i < 2000; ++i) {
    const double t1 = u(rng);
    const double t2 = u(rng);
    const TorusPoint pt = torus_point(g, angles(t1, t2));
    const PointD e = e_ref(0.2, 0.1, PointD{0.648, 0.141, 0.85}, t1, t2);
    EXPECT_NEAR(pt.E_m[0].to_double(), e.x, kPosTol_m);
    EXPECT_NEAR(pt.E_m[1].to_double(), e.y, kPosTol_m);
    EXPECT_NEAR(pt.E_m[2].to_double(), e.z, kPosTol_m);
    // R_vᵀ R_v = I and det = +1 (n = t1 x t2, eq. 3.120).
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b < 3; ++b) {
        double s = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
          s += pt.R_v(k, a).to_double() * pt.R_v(k, b).to_double();
        }
        EXPECT_NEAR(s, a == b ? 1.0 : 0.0, kUnitTol);
      }
    }
    const double cx = pt.t1[1].to_double() * pt.t2[2].to_double() - pt.t1[2].to_double() * pt.t2[1].to_double();
    EXPECT_NEAR(cx, pt.n[0].to_double(), kUnitTol);
    // J_E = dE/dθ: central differences of the double E (step 1e-6 rad: truncation 1e-13 m).
    constexpr double kStep = 1e-6;
    const PointD e1p = e_ref(0.2, 0.1, PointD{0.648, 0.141, 0.85}, t1 + kStep, t2);
    const PointD e1m = e_ref(0.2, 0.1, PointD{0.648, 0.141, 0.85}, t1 - kStep, t2);
    const PointD e2p = e_ref(0.2, 0.1, PointD{0.648, 0.141, 0.85}, t1, t2 + kStep);
    const PointD e2m = e_ref(0.2, 0.1, PointD{0.648, 0.141, 0.85}, t1, t2 - kStep);
    EXPECT_NEAR(pt.J_E(0, 0).to_double(), (e1p.x - e1m.x) / (2 * kStep), 1e-6);
    EXPECT_NEAR(pt.J_E(2, 0).to_double(), (e1p.z - e1m.z) / (2 * kStep), 1e-6);
    EXPECT_NEAR(pt.J_E(1, 1).to_double(), (e2p.y - e2m.y) / (2 * kStep), 1e-6);
    EXPECT_NEAR(pt.J_E(0, 1).to_double(), (e2p.x - e2m.x) / (2 * kStep), 1e-6);
    // The normal points away from the tube's centre circle (outward).
    const double r_c = 0.2;
    const PointD c_circle{0.648 + std::sin(t1) * r_c, 0.141, 0.85 + std::cos(t1) * r_c};
    const double out = (e.x - c_circle.x) * pt.n[0].to_double() +
                       (e.y - c_circle.y) * pt.n[1].to_double() +
                       (e.z - c_circle.z) * pt.n[2].to_double();
    EXPECT_NEAR(out, 0.1, kPosTol_m);
  }
}

// The closest-point property on 1e5 random points within 0.5 m of the torus's centre: no point
// of the torus is nearer than E(θ(p)). The reference minimum is found by a 16 x 16 grid over the
// whole torus followed by Gauss-Newton on the distance from the best grid node (the grid's
// 22.5° spacing leaves every node within the basin of the global minimum's neighbourhood; the
// refinement converges to 1e-12 m). Tolerance: 2e-7 m (E's 1e-7 m plus the angles' 1e-7 rad
// times the 0.3 m radius, 3e-8 m).
TEST(TorusClosest, NoTorusPointIsNearerOnRandomPoints) {
  const double L1 = 0.2;
  const double L2 = 0.1;
  const PointD C{0.648, 0.141, 0.85};
  const TorusGeometry g = geometry(L1, L2, C.x, C.y, C.z);
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  constexpr int kGrid = 16;
  constexpr int kNewtonSteps = 30;
  double worst_excess = 0.0;
  int checked = 0;
  for (int i = 0; i < kRandomPoints; ++i) {
    const PointD p{C.x + u(rng), C.y + u(rng), C.z + u(rng)};
    const TorusClosest c = torus_closest(g, Vec3<QPos>{{QPos::from_double(p.x),
                                                        QPos::from_double(p.y),
                                                        QPos::from_double(p.z)}});
    if (c.flags != 0U) {
      continue;  // not unique there; TorusClosest.Degenerate covers it
    }
    const PointD e = e_ref(L1, L2, C, c.theta.theta1_rad.to_double(), c.theta.theta2_rad.to_double());
    const double d_fx = dist(e, p);
    double best = std::numeric_limits<double>::max();
    double b1 = 0.0;
    double b2 = 0.0;
    for (int a = 0; a < kGrid; ++a) {
      for (int b = 0; b < kGrid; ++b) {
        const double t1 = -kPi + 2 * kPi * a / kGrid;
        const double t2 = -kPi + 2 * kPi * b / kGrid;
        const double d = dist(e_ref(L1, L2, C, t1, t2), p);
        if (d < best) {
          best = d;
          b1 = t1;
          b2 = t2;
        }
      }
    }
    // Gauss-Newton on r(θ) = E(θ) - p (J_E columns orthogonal: a diagonal normal matrix).
    for (int k = 0; k < kNewtonSteps; ++k) {
      const PointD e0 = e_ref(L1, L2, C, b1, b2);
      const double r = L1 + L2 * std::cos(b2);
      const double j1[3] = {std::cos(b1) * r, 0.0, -std::sin(b1) * r};
      const double j2[3] = {-std::sin(b1) * std::sin(b2) * L2, -std::cos(b2) * L2,
                            -std::cos(b1) * std::sin(b2) * L2};
      const double res[3] = {e0.x - p.x, e0.y - p.y, e0.z - p.z};
      const double g1 = j1[0] * res[0] + j1[2] * res[2];
      const double g2 = j2[0] * res[0] + j2[1] * res[1] + j2[2] * res[2];
      b1 -= g1 / (r * r);
      b2 -= g2 / (L2 * L2);
    }
    best = std::min(best, dist(e_ref(L1, L2, C, b1, b2), p));
    worst_excess = std::max(worst_excess, d_fx - best);
    // The signed distance agrees with |E - p| (outside the tube: +, inside: -).
    EXPECT_NEAR(std::fabs(c.distance_m.to_double()), d_fx, 2e-7);
    ++checked;
  }
  EXPECT_GT(checked, kRandomPoints * 99 / 100);
  EXPECT_LE(worst_excess, 2e-7) << "closest point is not the nearest by " << worst_excess << " m";
}

// Degenerate points: every θ1 is nearest on the symmetry axis, every θ2 on the centre circle;
// the fallback angle is kept, the flag raised, and the point returned is still a nearest one.
TEST(TorusClosest, DegeneratePointsKeepTheFallback) {
  const TorusGeometry g = geometry(0.2, 0.1, 0.0, 0.0, 0.0);
  const TorusAngles fallback = angles(0.3, -0.4);
  // On the axis (y arbitrary): θ1 = fallback; the nearest distance is sqrt(L1² + y²) - L2.
  const TorusClosest on_axis =
      torus_closest(g, Vec3<QPos>{{QPos::zero(), QPos::from_double(0.05), QPos::zero()}}, fallback);
  EXPECT_EQ(on_axis.flags, kTorusOnAxis);
  EXPECT_EQ(on_axis.theta.theta1_rad, fallback.theta1_rad);
  EXPECT_NEAR(on_axis.distance_m.to_double(), std::hypot(0.2, 0.05) - 0.1, kPosTol_m);
  const double t2 = on_axis.theta.theta2_rad.to_double();
  EXPECT_NEAR(std::tan(t2), -0.05 / -0.2, 1e-6);  // atan2(y_c - y, 0 - L1)
  // On the centre circle: θ2 = fallback, distance -L2.
  const TorusClosest on_circle = torus_closest(
      g, Vec3<QPos>{{QPos::from_double(0.2 * std::sin(0.7)), QPos::zero(),
                     QPos::from_double(0.2 * std::cos(0.7))}},
      fallback);
  EXPECT_EQ(on_circle.flags, kTorusOnCentreCircle);
  EXPECT_EQ(on_circle.theta.theta2_rad, fallback.theta2_rad);
  EXPECT_NEAR(on_circle.theta.theta1_rad.to_double(), 0.7, 1e-7);
  EXPECT_NEAR(on_circle.distance_m.to_double(), -0.1, kPosTol_m);
  // Both at once: the centre C itself is on the axis; with the fallback θ1 it is L1 from the
  // circle, not on it.
  const TorusClosest centre = torus_closest(g, g.C_m, fallback);
  EXPECT_EQ(centre.flags, kTorusOnAxis);
  EXPECT_NEAR(centre.distance_m.to_double(), 0.2 - 0.1, kPosTol_m);
  // Their angle Jacobian rows are zero (no defined rate), the other rows are not.
  const auto J_axis = torus_angle_jacobian(
      g, Vec3<QPos>{{QPos::zero(), QPos::from_double(0.05), QPos::zero()}}, on_axis);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(J_axis(0, k).raw, 0);
  }
  EXPECT_NE(J_axis(1, 1).raw, 0);
}

// dθ/dp (eq. 3.136-3.143) against central differences of the closest-point map itself.
TEST(TorusClosest, AngleJacobianIsTheDerivativeOfTheMap) {
  const TorusGeometry g = geometry(0.2, 0.1, 0.648, 0.141, 0.85);
  std::mt19937_64 rng(kSeed + 2);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  constexpr double kStep_m = 1e-4;
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double p[3] = {0.648 + u(rng), 0.141 + u(rng), 0.85 + 0.3 + u(rng)};
    auto at = [&](int axis, double delta) {
      double q[3] = {p[0], p[1], p[2]};
      q[axis] += delta;
      return torus_closest(g, Vec3<QPos>{{QPos::from_double(q[0]), QPos::from_double(q[1]),
                                           QPos::from_double(q[2])}});
    };
    const TorusClosest c = at(0, 0.0);
    if (c.flags != 0U || std::fabs(c.distance_m.to_double() + 0.1) < 0.02) {
      continue;  // near a degenerate point the map bends faster than the difference step
    }
    const auto J = torus_angle_jacobian(
        g, Vec3<QPos>{{QPos::from_double(p[0]), QPos::from_double(p[1]), QPos::from_double(p[2])}}, c);
    for (int axis = 0; axis < 3; ++axis) {
      const TorusClosest cp = at(axis, kStep_m);
      const TorusClosest cm = at(axis, -kStep_m);
      const double d1 = (cp.theta.theta1_rad.to_double() - cm.theta.theta1_rad.to_double()) / (2 * kStep_m);
      const double d2 = (cp.theta.theta2_rad.to_double() - cm.theta.theta2_rad.to_double()) / (2 * kStep_m);
      worst = std::max({worst, std::fabs(J(0, static_cast<std::size_t>(axis)).to_double() - d1),
                        std::fabs(J(1, static_cast<std::size_t>(axis)).to_double() - d2)});
    }
  }
  // Truncation of the difference: |θ'''| h² / 6 <= (1/q³) h² ~ 1e-8 / 8e-6 ~ 1e-3 rad/m at q >=
  // 0.02 m; the Q20 entries' 1e-6. Bound 5e-3 rad/m against entries of 3 .. 50 rad/m.
  EXPECT_LE(worst, 5e-3);
}

}  // namespace
}  // namespace haptos::tools::torus
