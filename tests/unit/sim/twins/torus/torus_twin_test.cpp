// The fixed-point torus (firmware/tools/torus) against its double twin (sim/twins/torus): the
// kernels one by one, then the tool's joint torques on the PUMA 560.
// Bounds and where they come from: E is Q28 products of Q30 sines (<= 2 LSB, trig.hpp) and
// lengths <= 1 m: 1e-7 m; R_v entries are Q30 products: 1e-8; θ from atan2 (<= 1 LSB of Q29) of
// differences of the point rounded to Q28 (1.9e-9 m per coordinate, 3.3e-9 m in the plane) over
// >= 2 cm: 2e-7 rad; the signed distance 1e-7 m; dθ/dp is Q20 (9.5e-7): 1e-5 rad/m; S: see
// torus_filter_test.cpp, 5e-8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/tools/torus/torus.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/twins/torus/torus_twin.hpp"
#include "../../../firmware/tools/tool_twin_support.hpp"

namespace haptos::tools::torus {
namespace {

namespace tw = twins::torus;
constexpr double kPi = 3.14159265358979323846;
constexpr double kPosTol_m = 1e-7;
constexpr double kUnitTol = 1e-8;
constexpr double kAngleTol_rad = 2e-7;
constexpr double kAngleJacTol = 1e-5;
constexpr double kFilterTol = 5e-8;
constexpr double kMilli = 1e-3;
constexpr double kMicro = 1e-6;

tw::TorusGeometryD twin_geometry(const TorusGeometry& g) {
  tw::TorusGeometryD d;
  d.L1_m = g.L1_m.to_double();
  d.L2_m = g.L2_m.to_double();
  d.C_m = Eigen::Vector3d(g.C_m[0].to_double(), g.C_m[1].to_double(), g.C_m[2].to_double());
  return d;
}

Vec3<QPos> fixed_point(const Eigen::Vector3d& p) {
  return Vec3<QPos>{{QPos::from_double(p.x()), QPos::from_double(p.y()), QPos::from_double(p.z())}};
}

TEST(TorusTwin, KernelsMatchTheDoubleTwin) {
  const TorusGeometry g = torus_default_params().geometry;
  const tw::TorusGeometryD gd = twin_geometry(g);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> ua(-kPi, kPi);
  std::uniform_real_distribution<double> up(-0.4, 0.4);
  double worst_E = 0.0;
  double worst_R = 0.0;
  double worst_theta = 0.0;
  double worst_J = 0.0;
  double worst_S = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector2d th(ua(rng), ua(rng));
    const TorusAngles thf{QTheta::from_double(th[0]), QTheta::from_double(th[1])};
    const TorusPoint pt = torus_point(g, thf);
    const tw::TorusPointD ptd = tw::torus_point(gd, Eigen::Vector2d(thf.theta1_rad.to_double(),
                                                                    thf.theta2_rad.to_double()));
    for (std::size_t r = 0; r < 3; ++r) {
      worst_E = std::max(worst_E, std::fabs(pt.E_m[r].to_double() - ptd.E_m[static_cast<int>(r)]));
      for (std::size_t c = 0; c < 3; ++c) {
        worst_R = std::max(worst_R, std::fabs(pt.R_v(r, c).to_double() -
                                              ptd.R_v(static_cast<int>(r), static_cast<int>(c))));
      }
    }
    const NullSpaceFilter S = null_space_filter(torus_virtual_jacobian(g, thf));
    const Eigen::Matrix<double, 6, 6> Sd = tw::null_space_filter(
        tw::torus_virtual_jacobian(gd, Eigen::Vector2d(thf.theta1_rad.to_double(),
                                                       thf.theta2_rad.to_double())));
    for (std::size_t r = 0; r < 6; ++r) {
      for (std::size_t c = 0; c < 6; ++c) {
        worst_S = std::max(worst_S, std::fabs(S(r, c).to_double() -
                                              Sd(static_cast<int>(r), static_cast<int>(c))));
      }
    }
    const Eigen::Vector3d p = gd.C_m + Eigen::Vector3d(up(rng), up(rng), 0.3 + up(rng));
    const TorusClosest c = torus_closest(g, fixed_point(p));
    const tw::TorusClosestD cd = tw::torus_closest(gd, p);
    ASSERT_EQ(c.flags, cd.flags);
    if (c.flags != 0U || std::fabs(cd.distance_m + gd.L2_m) < 0.02 ||
        std::hypot(p.x() - gd.C_m.x(), p.z() - gd.C_m.z()) < 0.02) {
      continue;  // near a degenerate point θ is ill-conditioned (TorusClosest tests cover it)
    }
    worst_theta = std::max({worst_theta, std::fabs(c.theta.theta1_rad.to_double() - cd.theta_rad[0]),
                            std::fabs(c.theta.theta2_rad.to_double() - cd.theta_rad[1])});
    worst_E = std::max(worst_E, std::fabs(c.distance_m.to_double() - cd.distance_m));
    const auto J = torus_angle_jacobian(g, fixed_point(p), c);
    const Eigen::Matrix<double, 2, 3> Jd = tw::torus_angle_jacobian(gd, p, cd);
    for (std::size_t r = 0; r < 2; ++r) {
      for (std::size_t k = 0; k < 3; ++k) {
        worst_J = std::max(worst_J, std::fabs(J(r, k).to_double() -
                                              Jd(static_cast<int>(r), static_cast<int>(k))));
      }
    }
  }
  EXPECT_LE(worst_E, kPosTol_m);
  EXPECT_LE(worst_R, kUnitTol);
  EXPECT_LE(worst_theta, kAngleTol_rad);
  EXPECT_LE(worst_J, kAngleJacTol);
  EXPECT_LE(worst_S, kFilterTol);
}

// The torus tool's torques against the twin's on the PUMA, handle within 30 mm of the torus, q
// within 0.25 rad of the default start pose, q̇ at a hand's pace (<= 0.3 rad/s). The memory
// (handle offset) is taken at the start pose by both, then each state is one step, so the wrist
// PD acts on real orientation errors. Reference: twin torque + g(q) + friction twin (the tool's
// torque directs the Coulomb level, gravity_tool.hpp). Bound: |Δτ| <= 5e-3 N·m + 1e-5 |τ|:
// the compensation's 0.01 N·m bound of issue 3 is not needed here since both share the gravity
// tool's twin formula; what remains is the force's error (1e-7 m x 16000 N/m = 1.6e-3 N through
// J <= 1 m), the wrist's damped solve (relative 1e-6 of its torque) and g(q)'s 1e-3 N·m.
TEST(TorusTwin, ToolTorquesMatchTheTwin) {
  const robot::RobotModel& m = robot::models::kPuma560;
  const model::RobotModelD twin = testing::load_twin("puma560");
  runtime::ToolState state;
  reset_tool_state(kTorusTool, state);
  const TorusParams params = torus_params(state.params);
  tw::TorusParamsD pd;
  pd.stiffness_N_per_m = params.stiffness_N_per_m.to_double();
  pd.damping_N_s_per_m = params.damping_N_s_per_m.to_double();
  pd.geometry = twin_geometry(params.geometry);
  pd.orient_kp_Nm_per_rad = params.orient_kp_Nm_per_rad.to_double();
  pd.orient_kd_Nm_s_per_rad = params.orient_kd_Nm_s_per_rad.to_double();
  model::JointVector q0(6);
  q0 << 0.55, 0.0, -0.1, -0.5, -1.15, 0.0;
  const model::JointVector zero = model::JointVector::Zero(6);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> uq(-0.25, 0.25);
  std::uniform_real_distribution<double> uqd(-0.3, 0.3);
  double worst = 0.0;
  int used = 0;
  for (int s = 0; s < 400; ++s) {
    // Capture the handle offset at q0 on both sides.
    tw::TorusMemoryD mem_d;
    tw::TorusOutD out_d;
    (void)tw::torus_torque(pd, twin, q0, zero, mem_d, out_d);
    state.memory = {};
    {
      testing::FixedState fs0 = testing::fixed_state(m, q0, zero);
      runtime::JointArray<runtime::QTorque> tau0{};
      torus_tool_step(fs0.input(m, 1000), state, tau0);
    }
    model::JointVector q = q0;
    model::JointVector qd(6);
    for (int j = 0; j < 6; ++j) {
      q[j] += uq(rng);
      qd[j] = uqd(rng);
    }
    const model::JointVector tau_t = tw::torus_torque(pd, twin, q, qd, mem_d, out_d);
    if (std::fabs(out_d.closest.distance_m) > 0.03) {
      continue;
    }
    model::RobotDataD gdat = model::make_data(twin);
    const model::JointVector grav = model::gravity_torque(twin, gdat, q);
    testing::FixedState fs = testing::fixed_state(m, q, qd);
    runtime::JointArray<runtime::QTorque> tau{};
    torus_tool_step(fs.input(m, 1000), state, tau);
    for (int j = 0; j < 6; ++j) {
      const model::DriveD& dr = twin.drives[static_cast<std::size_t>(j)];
      const double ref = tau_t[j] + grav[j] +
                         testing::friction_twin(dr, qd[j], kCoulombBandDefault_urad_per_s * kMicro,
                                                tau_t[j], kFrictionPermilleDefault * kMilli);
      const double err = std::fabs(tau[static_cast<std::size_t>(j)].to_double() - ref);
      worst = std::max(worst, err / (5e-3 + 1e-5 * std::fabs(ref)));
    }
    ++used;
  }
  EXPECT_GT(used, 50);
  EXPECT_LE(worst, 1.0) << "worst torque error over its bound";
}

}  // namespace
}  // namespace haptos::tools::torus
