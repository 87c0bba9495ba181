// The default torus (torus.hpp) is reachable by the PUMA 560 away from its singularities over the
// patch θ1 ∈ ±40°, θ2 ∈ ±60° with the handle held at R_v R_vh (R_vh: the handle's orientation in
// R_v at the start pose q0 = (0.55, 0, -0.1, -0.5, -1.15, 0) rad, as the tool captures it).
// Double model (sim/model): damped Newton inverse kinematics of the full pose from the start pose,
// walking the patch in 5° steps (serpentine, each solve from its neighbour, as the arm moves).
// Bounds: the servo's fields (servo_config.cpp) begin at |q5| = 0.2 rad (wrist), 0.2 rad from the
// stretched elbow, 0.15 m wrist-centre radius (shoulder) and 0.1 rad inside each joint limit; the
// test asks for 0.1 rad / 0.1 m beyond each (measured: 0.634 rad, 0.512 rad, 0.396 m, 0.167 rad).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/tools/torus/torus.hpp"
#include "haptos/twins/torus/torus_twin.hpp"
#include "../../../firmware/tools/tool_twin_support.hpp"

namespace haptos::tools::torus {
namespace {

namespace tw = twins::torus;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kMmPerM = 1000.0;
constexpr double kPumaElbowStretched_rad = -1.5238184;  // servo_config.cpp
constexpr int kWristJoint = 4;
constexpr int kWristCentreLink = 4;
constexpr double kIkTol = 1e-10;
constexpr int kIkIterations = 300;
constexpr double kIkDamping = 1e-6;
constexpr double kIkStep = 0.5;

bool solve_pose(const model::RobotModelD& m, model::RobotDataD& d, model::JointVector& q,
                const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  for (int it = 0; it < kIkIterations; ++it) {
    model::jacobians(m, d, q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = p - d.T_base_tool.p;
    const Eigen::AngleAxisd aa(R * d.T_base_tool.R.transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < kIkTol) {
      return true;
    }
    const Eigen::Matrix<double, 6, 6> J = d.J_base_tool.leftCols(6);
    q += kIkStep * J.transpose() *
         (J * J.transpose() + kIkDamping * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
  }
  return false;
}

TEST(TorusReach, DefaultPatchIsReachableAwayFromSingularities) {
  const model::RobotModelD m = testing::load_twin("puma560");
  model::RobotDataD d = model::make_data(m);
  const TorusParams params = torus_default_params();
  tw::TorusGeometryD g;
  g.L1_m = params.geometry.L1_m.to_double();
  g.L2_m = params.geometry.L2_m.to_double();
  g.C_m = Eigen::Vector3d(params.geometry.C_m[0].to_double(), params.geometry.C_m[1].to_double(),
                          params.geometry.C_m[2].to_double());
  model::JointVector q(6);
  q << 0.55, 0.0, -0.1, -0.5, -1.15, 0.0;
  model::forward_kinematics(m, d, q);
  const tw::TorusClosestD c0 = tw::torus_closest(g, d.T_base_tool.p);
  // The start pose is on the torus at θ = 0 (the centre's 1 mm grid leaves 0.5 mm).
  EXPECT_LT(std::fabs(c0.distance_m) * kMmPerM, 1.0);
  EXPECT_LT(c0.theta_rad.norm(), 0.01);
  const Eigen::Matrix3d R_vh = tw::torus_point(g, c0.theta_rad).R_v.transpose() * d.T_base_tool.R;
  double q5_min = 10.0;
  double elbow_min = 10.0;
  double wrist_r_min = 10.0;
  double limit_min = 10.0;
  for (int a = -8; a <= 8; ++a) {
    for (int bb = -12; bb <= 12; ++bb) {
      const int b = (a % 2 == 0) ? bb : -bb;
      const Eigen::Vector2d th(5.0 * a * kDegToRad, 5.0 * b * kDegToRad);
      const tw::TorusPointD pt = tw::torus_point(g, th);
      ASSERT_TRUE(solve_pose(m, d, q, pt.E_m, pt.R_v * R_vh)) << "unreachable at " << a * 5
                                                              << "°, " << b * 5 << "°";
      model::forward_kinematics(m, d, q);
      q5_min = std::min(q5_min, std::fabs(q[kWristJoint]));
      elbow_min = std::min(elbow_min, std::fabs(q[2] - kPumaElbowStretched_rad));
      const Eigen::Vector3d wc = d.T_base_link[kWristCentreLink].p;
      wrist_r_min = std::min(wrist_r_min, std::hypot(wc.x(), wc.y()));
      for (int j = 0; j < 6; ++j) {
        const auto k = static_cast<std::size_t>(j);
        limit_min = std::min({limit_min, q[j] - m.joints[k].q_min, m.joints[k].q_max - q[j]});
      }
    }
  }
  RecordProperty("q5_min_rad", std::to_string(q5_min));
  RecordProperty("elbow_min_rad", std::to_string(elbow_min));
  RecordProperty("wrist_radius_min_m", std::to_string(wrist_r_min));
  RecordProperty("joint_limit_margin_min_rad", std::to_string(limit_min));
  EXPECT_GE(q5_min, 0.3);
  EXPECT_GE(elbow_min, 0.3);
  EXPECT_GE(wrist_r_min, 0.25);
  EXPECT_GE(limit_min, 0.15);
}

}  // namespace
}  // namespace haptos::tools::torus
