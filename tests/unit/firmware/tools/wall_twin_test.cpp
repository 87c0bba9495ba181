// The wall tool's joint torques on the PUMA 560 against the double twin: with the tool point
// inside the wall, τ = J_linᵀ (max(0, k x + b ẋ) n) + g(q) + friction(q̇, τ_wall) (the wall's
// torque directs the Coulomb level inside the band, gravity_tool.hpp), x = d - n·p and
// ẋ = -n·J_lin q̇ from the twin's FK and Jacobian. Bound: the gravity tool's (0.01 N·m, issue 3)
// plus the wall force's error (the twin's and firmware's p agree to 10 µm, issue 3: 10 µm × k =
// 0.02 N at 2000 N/m, times |J| <= 1.1 m/rad: 0.022 N·m) → 0.04 N·m.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "haptos/model/drive_torques.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/tools/wall_tool.hpp"
#include "tool_twin_support.hpp"

namespace haptos::tools {
namespace {

constexpr double kTorqueBound_Nm = 0.04;
constexpr std::uint32_t kRate_Hz = 1000;
constexpr int kStates = 500;
constexpr std::uint64_t kSeed = 77;
constexpr double kMilli = 1e-3;
constexpr double kMicro = 1e-6;

TEST(WallTwin, PumaTorqueIsJTransposeForcePlusCompensation) {
  const robot::RobotModel& m = robot::models::kPuma560;
  const model::RobotModelD twin = testing::load_twin("puma560");
  std::mt19937_64 rng(kSeed);
  // A tilted wall: n ∝ (300, -200, 900) ‰.
  runtime::ToolState state;
  reset_tool_state(kWallTool, state);
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamNormalX_permille, 300, kRate_Hz));
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamNormalY_permille, -200, kRate_Hz));
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamNormalZ_permille, 900, kRate_Hz));
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  const double k = kStiffnessDefault_N_per_m;
  const double b = kDampingDefault_N_s_per_m;
  int inside = 0;
  int outside = 0;
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    model::JointVector q;
    model::JointVector qd;
    testing::random_state(twin, rng, q, qd);
    qd *= 0.2;  // a hand's pace
    model::RobotDataD d = model::make_data(twin);
    model::jacobians(twin, d, q);
    const Eigen::Vector3d p = d.T_base_tool.p;
    // Put the wall 0 .. 20 mm into the tool point half of the time, 1 .. 50 mm away otherwise.
    const double depth_m = (s % 2 == 0) ? 0.02 * (s % 10) / 10.0 : -0.001 - 0.049 * (s % 7) / 7.0;
    const int offset_mm = static_cast<int>(std::lround((n.dot(p) + depth_m) / kMilli));
    ASSERT_TRUE(set_tool_param(kWallTool, state, kParamOffset_mm, offset_mm, kRate_Hz));
    const double x = offset_mm * kMilli - n.dot(p);
    const Eigen::Vector3d v = d.J_base_tool.topRows<3>() * qd;
    const double f = x > 0 ? std::max(0.0, k * x - b * n.dot(v)) : 0.0;
    model::JointVector tau_ref = d.J_base_tool.topRows<3>().transpose() * (f * n);
    model::RobotDataD g = model::make_data(twin);
    const model::JointVector grav = model::gravity_torque(twin, g, q);
    const double band = kCoulombBandDefault_urad_per_s * kMicro;
    for (int j = 0; j < twin.n_joints; ++j) {
      const model::DriveD& dr = twin.drives[static_cast<std::size_t>(j)];
      // The wall's torque drives the joint: it sets the direction of the Coulomb level inside
      // the band (no hand force: the fixed state has no F/T sensor reading).
      tau_ref[j] = tau_ref[j] + grav[j] +
                   testing::friction_twin(dr, qd[j], band, tau_ref[j],
                                          kFrictionPermilleDefault * kMilli);
    }

    testing::FixedState fs = testing::fixed_state(m, q, qd);
    runtime::JointArray<runtime::QTorque> tau{};
    wall_tool_step(fs.input(m, kRate_Hz), state, tau);
    for (int j = 0; j < twin.n_joints; ++j) {
      const double err = std::fabs(tau[static_cast<std::size_t>(j)].to_double() - tau_ref[j]);
      worst = std::max(worst, err);
      ASSERT_LE(err, kTorqueBound_Nm) << "state " << s << " joint " << j << " x " << x;
    }
    if (x > 1e-5) {
      ++inside;
      EXPECT_EQ(state.words[kWallStateContact], 1);
      EXPECT_NEAR(state.words[kWallStatePenetration_um] * kMicro, x, 2e-5);
      EXPECT_NEAR(state.words[kWallStateForce_mN] * kMilli, f, 0.05);
    } else if (x < -1e-5) {
      ++outside;
      EXPECT_EQ(state.words[kWallStateContact], 0);
      EXPECT_EQ(state.words[kWallStateForce_mN], 0);
    }
  }
  EXPECT_GT(inside, kStates / 4);
  EXPECT_GT(outside, kStates / 4);
  std::printf("[ measured ] wall tool worst |τ - twin| = %.3g N·m (%d inside, %d outside)\n", worst,
              inside, outside);
}

// The box: pushed out through its nearest face, against the same formula in double.
TEST(WallTwin, PumaBoxPushesOutThroughTheNearestFace) {
  const robot::RobotModel& m = robot::models::kPuma560;
  const model::RobotModelD twin = testing::load_twin("puma560");
  std::mt19937_64 rng(kSeed + 1);
  std::uniform_real_distribution<double> offset_m(-0.12, 0.12);
  runtime::ToolState state;
  reset_tool_state(kWallTool, state);
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamShape, kWallShapeBox, kRate_Hz));
  const Eigen::Vector3d half_m(0.1, 0.08, 0.06);
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamBoxHalfX_mm, 100, kRate_Hz));
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamBoxHalfY_mm, 80, kRate_Hz));
  ASSERT_TRUE(set_tool_param(kWallTool, state, kParamBoxHalfZ_mm, 60, kRate_Hz));
  const double k = kStiffnessDefault_N_per_m;
  const double b = kDampingDefault_N_s_per_m;
  int inside = 0;
  double worst = 0.0;
  for (int s = 0; s < kStates; ++s) {
    model::JointVector q;
    model::JointVector qd;
    testing::random_state(twin, rng, q, qd);
    qd *= 0.2;
    model::RobotDataD d = model::make_data(twin);
    model::jacobians(twin, d, q);
    const Eigen::Vector3d p = d.T_base_tool.p;
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a) {
      const int c_mm = static_cast<int>(std::lround((p[a] + offset_m(rng)) / kMilli));
      ASSERT_TRUE(set_tool_param(kWallTool, state, static_cast<std::uint16_t>(kParamBoxCentreX_mm + a),
                                 c_mm, kRate_Hz));
      c[a] = c_mm * kMilli;
    }
    int nearest = 0;
    double x = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double depth = half_m[a] - std::fabs(p[a] - c[a]);
      if (a == 0 || depth < x) {
        x = depth;
        nearest = a;
      }
    }
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[nearest] = p[nearest] - c[nearest] < 0 ? -1.0 : 1.0;
    const Eigen::Vector3d v = d.J_base_tool.topRows<3>() * qd;
    const double f = x > 0 ? std::clamp(k * std::min(x, kPenetrationMax_m) - b * n.dot(v), 0.0,
                                        kWallForceMax_N)
                           : 0.0;
    model::JointVector tau_ref = d.J_base_tool.topRows<3>().transpose() * (f * n);
    model::RobotDataD g = model::make_data(twin);
    const model::JointVector grav = model::gravity_torque(twin, g, q);
    const double band = kCoulombBandDefault_urad_per_s * kMicro;
    for (int j = 0; j < twin.n_joints; ++j) {
      const model::DriveD& dr = twin.drives[static_cast<std::size_t>(j)];
      // The wall's torque drives the joint: it sets the direction of the Coulomb level inside
      // the band (no hand force: the fixed state has no F/T sensor reading).
      tau_ref[j] = tau_ref[j] + grav[j] +
                   testing::friction_twin(dr, qd[j], band, tau_ref[j],
                                          kFrictionPermilleDefault * kMilli);
    }
    testing::FixedState fs = testing::fixed_state(m, q, qd);
    runtime::JointArray<runtime::QTorque> tau{};
    wall_tool_step(fs.input(m, kRate_Hz), state, tau);
    // Near a face switch (two depths within 1e-5 m) the two sides may pick different faces.
    std::array<double, 3> depths{};
    for (int a = 0; a < 3; ++a) depths[static_cast<std::size_t>(a)] = half_m[a] - std::fabs(p[a] - c[a]);
    std::sort(depths.begin(), depths.end());
    if (depths[1] - depths[0] < 1e-5) {
      continue;
    }
    for (int j = 0; j < twin.n_joints; ++j) {
      const double err = std::fabs(tau[static_cast<std::size_t>(j)].to_double() - tau_ref[j]);
      worst = std::max(worst, err);
      ASSERT_LE(err, kTorqueBound_Nm) << "state " << s << " joint " << j << " x " << x;
    }
    if (x > 1e-5) {
      ++inside;
      EXPECT_EQ(state.words[kWallStateContact], 1);
    } else if (x < -1e-5) {
      EXPECT_EQ(state.words[kWallStateContact], 0);
    }
  }
  EXPECT_GT(inside, kStates / 10);
  std::printf("[ measured ] wall box worst |τ - twin| = %.3g N·m (%d inside)\n", worst, inside);
}

}  // namespace
}  // namespace haptos::tools
