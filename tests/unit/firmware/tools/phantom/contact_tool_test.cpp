// The PHANToM tools' firmware-only properties (no twin): the phase switching of seed 003 §5.3, the
// parameter checks (the device's renderable stiffness, sampled passivity, the sampled object), the
// Table-1 presets, the texture law, the free tool as the compensation alone, and the circle's
// inverse kinematics against the firmware's own forward kinematics.
#include "haptos/tools/phantom/contact_tool.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/surface.hpp"

namespace haptos::tools::phantom {
namespace {

using Params = std::array<std::int32_t, runtime::kMaxToolParams>;
constexpr std::uint32_t kRate_Hz = 1000;

Params defaults(const runtime::ToolEntry& tool) {
  Params p{};
  for (std::size_t i = 0; i < tool.n_params; ++i) {
    p[i] = tool.params[i].default_value;
  }
  return p;
}

std::size_t index_of(const runtime::ToolEntry& tool, std::uint16_t id) {
  for (std::size_t i = 0; i < tool.n_params; ++i) {
    if (tool.params[i].id == id) {
      return i;
    }
  }
  return tool.n_params;
}

TEST(PhantomContactTool, PhasesOfTheSwitchingAlgorithm) {
  const QPos eps = QPos::from_double(0.002);
  EXPECT_EQ(phase_of(QPos::from_double(0.0021), eps), Phase::kFree);
  EXPECT_EQ(phase_of(QPos::from_double(0.002), eps), Phase::kCollision);  // |φ| <= ε: b
  EXPECT_EQ(phase_of(QPos::from_double(0.0), eps), Phase::kCollision);
  EXPECT_EQ(phase_of(QPos::from_double(-0.002), eps), Phase::kCollision);
  EXPECT_EQ(phase_of(QPos::from_double(-0.0021), eps), Phase::kDeformation);
}

TEST(PhantomContactTool, ParamsRespectTheDeviceAndTheSampling) {
  Params p = defaults(kPhantomContactTool);
  EXPECT_TRUE(contact_params_ok(p, kRate_Hz));
  const std::size_t k = index_of(kPhantomContactTool, kParamStiffness_N_per_m);
  const std::size_t b = index_of(kPhantomContactTool, kParamDamping_mN_s_per_m);
  // Static: at most the 1000 N/m the device renders (devices.md §1.3), and B > K T / 2.
  p[k] = kPhantomMaxStiffness_N_per_m;
  p[b] = 501;  // 0.501 N·s/m > 1000 × 0.001 / 2
  EXPECT_TRUE(contact_params_ok(p, kRate_Hz));
  p[b] = 500;
  EXPECT_FALSE(contact_params_ok(p, kRate_Hz));
  p[b] = 2000;
  p[k] = kPhantomMaxStiffness_N_per_m + 1;
  EXPECT_FALSE(contact_params_ok(p, kRate_Hz));
  // Dynamic: 20 samples per period at least: √(k/m) ≤ 2π · 1000 / 20 = 314 rad/s at 1 kHz, so
  // k ≤ 4934.8 N/m for 50 g; 4 kHz allows 16×.
  p[index_of(kPhantomContactTool, kParamObject)] = 1;
  p[k] = 4934;
  EXPECT_TRUE(contact_params_ok(p, kRate_Hz));
  p[k] = 4936;
  EXPECT_FALSE(contact_params_ok(p, kRate_Hz));
  EXPECT_TRUE(contact_params_ok(p, 4 * kRate_Hz));
  // A plane needs a normal.
  p = defaults(kPhantomContactTool);
  p[index_of(kPhantomContactTool, kParamShape)] = static_cast<std::int32_t>(Shape::kPlane);
  p[index_of(kPhantomContactTool, kParamVecZ)] = 0;
  EXPECT_FALSE(contact_params_ok(p, kRate_Hz));
}

TEST(PhantomContactTool, PresetsAreTable1) {
  // Seed 003 Table 1: Amp, f, μ, R, f_R of experiments 1–4.
  const std::array<SurfacePreset, 4> table = {{{0, 0, 0, 0, 0},
                                               {150, 500, 15'000, 50'000, 500},
                                               {150, 1'500, 15'000, 50'000, 1'500},
                                               {150, 500, 15'000, 50'000, 500}}};
  for (std::size_t e = 0; e < table.size(); ++e) {
    const SurfacePreset& p = kSurfacePresets[e + 1];
    EXPECT_EQ(p.amp_mNm, table[e].amp_mNm);
    EXPECT_EQ(p.f_mHz, table[e].f_mHz);
    EXPECT_EQ(p.mu_ppm, table[e].mu_ppm);
    EXPECT_EQ(p.R_mN, table[e].R_mN);
    EXPECT_EQ(p.fR_mHz, table[e].fR_mHz);
  }
}

TEST(PhantomContactTool, TextureIsAmpTimesSinePlusOne) {
  const SurfaceParams s =
      surface_params(kSurfacePresets[3], -1, RoughnessLoad::kScripted, kRate_Hz);
  SurfacePhase phase;
  robot::RobotData data{};
  ConstraintEval e;
  e.J_phi = {{QJac::zero(), QJac::from_double(0.15), QJac::from_double(0.01)}};
  double worst = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    advance(s, phase);
    const SurfaceTorque t = surface_torque(s, phase, e, data, QForce::zero());
    const double want = 0.15 * (std::sin(2.0 * 3.141592653589793 * 1.5 * k * 1e-3) + 1.0);
    worst = std::max(worst, std::abs(t.texture_Nm.to_double() - want));
  }
  // Q30 phase (9.3e-10 turn per step of drift) and sine, Q19 torque: 1e-5 N·m.
  EXPECT_LT(worst, 1e-5);
}

TEST(PhantomContactTool, FreeToolIsTheCompensationAlone) {
  const robot::RobotModel& robot = robot::models::kPhantom10a;
  robot::RobotData rd{};
  rd.q = {QJointPos::from_double(0.2), QJointPos::from_double(0.3), QJointPos::from_double(-0.4)};
  robot::forward_kinematics(robot, rd);
  robot::jacobians(robot, rd);
  robot::gravity_torque(robot, rd);
  runtime::EstimatorData est{};
  est.q_rad = rd.q;
  runtime::ToolInput in;
  in.state = &est;
  in.robot = &robot;
  in.robot_data = &rd;
  in.rate_Hz = kRate_Hz;
  runtime::ToolState state;
  runtime::reset_tool_state(kPhantomFreeTool, state);
  JointArray<QTorque> tau{};
  kPhantomFreeTool.step(in, state, tau);
  for (std::size_t j = 0; j < kPhantomJoints; ++j) {
    EXPECT_EQ(tau[j].raw, rd.tau_gravity_Nm[j].raw) << j;  // at rest: g(q) exactly
  }
}

TEST(PhantomContactTool, CircleInverseKinematicsAgreesWithForwardKinematics) {
  const robot::RobotModel& robot = robot::models::kPhantom10a;
  double worst = 0.0;
  for (int k = 0; k < 64; ++k) {
    const fx::Vec<3, QPos> p =
        circle_point_m(QPos::from_double(kCircleRadius_m), fx::Q<30>::from_double(k / 64.0));
    robot::RobotData rd{};
    ASSERT_TRUE(phantom_ik(p, rd.q));
    robot::forward_kinematics(robot, rd);
    for (std::size_t a = 0; a < 3; ++a) {
      worst = std::max(worst, std::abs(rd.T_base_tool.p_m[a].to_double() - p[a].to_double()));
    }
  }
  // atan2 to Q28 rad (2e-9) and the model's link lengths in Q28: below 1e-7 m.
  EXPECT_LT(worst, 1e-7);
  fx::Vec<3, QPos> far{{QPos::from_double(0.3), QPos::zero(), QPos::zero()}};
  JointArray<QJointPos> q{};
  EXPECT_FALSE(phantom_ik(far, q));  // beyond l1 + l2
}

TEST(PhantomContactTool, ToolsSkipARobotOtherThanThePhantom) {
  const robot::RobotModel& robot = robot::models::kPuma560;
  robot::RobotData rd{};
  runtime::EstimatorData est{};
  runtime::ToolInput in;
  in.state = &est;
  in.robot = &robot;
  in.robot_data = &rd;
  in.rate_Hz = kRate_Hz;
  for (const runtime::ToolEntry* tool : {&kPhantomContactTool, &kPhantomGuidanceTool}) {
    runtime::ToolState state;
    runtime::reset_tool_state(*tool, state);
    JointArray<QTorque> tau{};
    tool->step(in, state, tau);
    for (const QTorque t : tau) {
      EXPECT_EQ(t.raw, 0);
    }
  }
}

}  // namespace
}  // namespace haptos::tools::phantom
