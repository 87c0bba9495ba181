// build_servo_model: the options it refuses, and the limits it derives for each robot from the
// generated model (URDF joint and velocity limits, drive torque limits) and its stated constants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <ostream>
#include <string>

#include "haptos/fx/status.hpp"

#include "haptos/app/servo_config.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/wall_tool.hpp"

namespace haptos::app {
namespace {

// One Q28 / Q24 LSB and the rounding of a from_double: 1e-7 in rad, rad/s or N·m.
constexpr double kFormatTol = 1e-7;
// One LSB of the torque format (Q19, safety/formats.hpp): a limit computed in it rounds to that.
constexpr double kTorqueLsb_Nm = 1.0 / (1 << 19);
constexpr double kSoftMargin_rad = 0.1;

TEST(ServoConfig, RefusesBadOptions) {
  runtime::ServoModel m;
  EXPECT_FALSE(build_servo_model({RobotId::kPuma560, 999, 1, 1}, m));
  EXPECT_FALSE(build_servo_model({RobotId::kPuma560, 4001, 1, 1}, m));
  EXPECT_FALSE(build_servo_model({RobotId::kPuma560, 1000, 0, 1}, m));
  EXPECT_FALSE(build_servo_model({RobotId::kPuma560, 1000, 1, 0}, m));
  EXPECT_FALSE(build_servo_model({RobotId::kPuma560, 1000, 1, 99}, m));
  for (const std::uint32_t rate : {1000U, 2500U, 4000U}) {
    EXPECT_TRUE(build_servo_model({RobotId::kPuma560, rate, 1, 1}, m)) << rate;
    EXPECT_EQ(m.limits.period_ns, 1'000'000'000U / rate);
    EXPECT_EQ(m.estimator.rate_Hz, rate);
  }
}

TEST(ServoConfig, ToolTableListsEveryToolOnceInIdOrder) {
  // The ids and CLI names the issues fix (brief item 6): idle 1, gravity 2, wall 3, torus 4,
  // shift 5, dumbbell 6, coupling 7, PHANToM free 8, contact 9, guidance 10.
  const char* const kNames[] = {"idle",     "gravity",      "wall",
                                "torus",    "shift",        "dumbbell",
                                "coupling", "phantom-free", "phantom-contact",
                                "phantom-guidance"};
  const runtime::ToolTable& t = tool_table();
  ASSERT_EQ(t.count, std::size(kNames));
  for (std::size_t i = 0; i < t.count; ++i) {
    EXPECT_EQ(t.entries[i].id, i + 1) << i;
    EXPECT_STREQ(t.entries[i].name, kNames[i]) << i;
    EXPECT_NE(t.entries[i].step, nullptr) << kNames[i];
    EXPECT_EQ(runtime::find_tool(t, t.entries[i].id), i) << kNames[i];
  }
  EXPECT_EQ(t.entries[1].id, tools::kGravityToolId);
  EXPECT_EQ(t.entries[2].id, tools::kWallToolId);
  runtime::ServoModel m;
  ASSERT_TRUE(build_servo_model({RobotId::kPuma560, 1000, 4, tools::kWallToolId}, m));
  EXPECT_EQ(m.initial_tool_id, tools::kWallToolId);
  EXPECT_EQ(m.telemetry_decimation, 4U);
}

struct RobotCase {
  RobotId id;
  const robot::RobotModel* model;
};

// How GoogleTest names a case in its messages.
void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.model->name; }

class ServoConfigLimits : public ::testing::TestWithParam<RobotCase> {};

TEST_P(ServoConfigLimits, JointLimitsComeFromTheModel) {
  const RobotCase c = GetParam();
  for (const std::uint32_t rate : {1000U, 4000U}) {
    runtime::ServoModel m;
    ASSERT_TRUE(build_servo_model({c.id, rate, 1, 1}, m));
    ASSERT_EQ(m.robot, c.model);
    ASSERT_EQ(m.limits.n_joints, c.model->n_joints);
    ASSERT_EQ(m.estimator.n_joints, c.model->n_joints);
    for (std::size_t j = 0; j < c.model->n_joints; ++j) {
      const safety::JointLimits& l = m.limits.joints[j];
      const robot::JointModel& jm = c.model->joints[j];
      EXPECT_EQ(l.q_hard_min_rad, jm.q_min);
      EXPECT_EQ(l.q_hard_max_rad, jm.q_max);
      EXPECT_NEAR(l.q_soft_min_rad.to_double(), jm.q_min.to_double() + kSoftMargin_rad, kFormatTol);
      EXPECT_NEAR(l.q_soft_max_rad.to_double(), jm.q_max.to_double() - kSoftMargin_rad, kFormatTol);
      EXPECT_EQ(l.qd_max_rad_per_s, jm.qd_max);
      if (c.id == RobotId::kPhantom10a) {
        // The device's own force limit at its longest moment arm caps the drive's (6 N x
        // (l1 + l2): servo_config.cpp phantom_limits).
        const double device_Nm =
            tools::phantom::kPhantomMaxForce_N * (tools::phantom::kL1_m + tools::phantom::kL2_m);
        EXPECT_NEAR(l.tau_max_Nm.to_double(),
                    std::min(c.model->drives[j].torque_limit_Nm.to_double(), device_Nm),
                    kTorqueLsb_Nm);
      } else {
        EXPECT_EQ(l.tau_max_Nm, c.model->drives[j].torque_limit_Nm);
      }
      // Encoder plausibility: 4 periods at the velocity limit.
      EXPECT_NEAR(l.encoder_step_max_rad.to_double(), jm.qd_max.to_double() * 4.0 / rate, kFormatTol);
      // The field's spring gives half the torque limit at the hard limit.
      EXPECT_NEAR(l.soft_stiffness_Nm_per_rad.to_double() * kSoftMargin_rad,
                  0.5 * c.model->drives[j].torque_limit_Nm.to_double(), 1e-3);
      EXPECT_GT(l.tau_rate_max_Nm_per_s.raw, 0);
    }
    EXPECT_GT(m.estimator.velocity_alpha.raw, 0);
    EXPECT_GT(m.estimator.ft_alpha.raw, 0);
    // A faster loop filters with a smaller step per sample.
    runtime::ServoModel slow;
    ASSERT_TRUE(build_servo_model({c.id, 1000, 1, 1}, slow));
    if (rate > 1000U) {
      EXPECT_LT(m.estimator.velocity_alpha, slow.estimator.velocity_alpha);
      EXPECT_LT(m.estimator.ft_alpha, slow.estimator.ft_alpha);
    }
    EXPECT_EQ(m.limits.period_jitter_max_ns, m.limits.period_ns / 4);
    EXPECT_LT(m.limits.compute_max_ns, m.limits.period_ns);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ServoConfigLimits,
                         ::testing::Values(RobotCase{RobotId::kPuma560, &robot::models::kPuma560},
                                           RobotCase{RobotId::kUr5e, &robot::models::kUr5e},
                                           RobotCase{RobotId::kPhantom10a,
                                                     &robot::models::kPhantom10a}),
                         [](const ::testing::TestParamInfo<RobotCase>& info) {
                           return std::string(info.param.model->name);
                         });

// Deriving the limits stays inside every format: no saturation or division flag, for every robot
// at both ends of the rate range.
TEST(ServoConfig, BuildingRaisesNoFixedPointFlag) {
  for (const RobotId id : {RobotId::kPuma560, RobotId::kUr5e, RobotId::kPhantom10a}) {
    for (const std::uint32_t rate : {kRateMin_Hz, kRateMax_Hz}) {
      fx::clear_sticky();
      runtime::ServoModel m;
      ASSERT_TRUE(build_servo_model({id, rate, 1, 1}, m));
      EXPECT_EQ(fx::sticky(), fx::Status::kNone) << static_cast<int>(id) << " at " << rate;
    }
  }
}

TEST(ServoConfig, PumaHasTheAtiRangesTheWorkspaceBoxAndThreeSingularities) {
  runtime::ServoModel m;
  ASSERT_TRUE(build_servo_model({RobotId::kPuma560, 1000, 1, 1}, m));
  EXPECT_TRUE(m.limits.ft_checked);
  EXPECT_NEAR(m.limits.ft_force_max_N[0].to_double(), 133.0, 1e-4);  // seed 000 §6.3
  EXPECT_NEAR(m.limits.ft_force_max_N[2].to_double(), 266.0, 1e-4);
  EXPECT_NEAR(m.limits.ft_torque_max_Nm[1].to_double(), 11.3, 1e-4);
  EXPECT_TRUE(m.limits.workspace_checked);
  EXPECT_EQ(m.singularities.wrist_joint, 4U);
  EXPECT_EQ(m.singularities.elbow_joint, 2U);
  EXPECT_TRUE(m.singularities.shoulder);
  for (const safety::SingularityLimit& s : m.limits.singularity) {
    EXPECT_GT(s.soft, s.hard);
    EXPECT_GT(s.hard.raw, 0);
    EXPECT_GT(s.gain_Nm.raw, 0);
  }
}

TEST(ServoConfig, PhantomHasNoSingularityOrWorkspaceChecks) {
  runtime::ServoModel m;
  ASSERT_TRUE(build_servo_model({RobotId::kPhantom10a, 1000, 1, 1}, m));
  EXPECT_EQ(m.limits.n_joints, 3U);
  EXPECT_FALSE(m.limits.workspace_checked);
  EXPECT_FALSE(m.singularities.shoulder);
  EXPECT_EQ(m.singularities.wrist_joint, runtime::kNoSingularityJoint);
}

}  // namespace
}  // namespace haptos::app
