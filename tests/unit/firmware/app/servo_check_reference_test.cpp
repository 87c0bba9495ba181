// The servo check's expected torques (firmware/selftest servo_check.hpp) are the double twin's
// g(q) at the check's pose: recomputed here from the URDF and drive file, to the µN·m the
// constants are written in (rounding: 0.5 µN·m).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/load_robot.hpp"
#include "haptos/model/robot_data.hpp"
#include "haptos/selftest/servo_check.hpp"

namespace haptos::selftest {
namespace {

constexpr double kRoundingTol_uNm = 0.5;

TEST(ServoCheckReference, ExpectedTorquesAreTheTwinsGravityAtThePose) {
  const model::RobotModelD twin =
      model::load_robot(std::string(HAPTOS_MODELS_DIR) + "/puma560.drive.toml");
  ASSERT_EQ(static_cast<std::size_t>(twin.n_joints), kServoCheckJoints);
  model::RobotDataD d = model::make_data(twin);
  model::JointVector q(twin.n_joints);
  for (int j = 0; j < twin.n_joints; ++j) {
    q[j] = kServoCheckPose_urad[static_cast<std::size_t>(j)] * 1e-6;
  }
  const model::JointVector g = model::gravity_torque(twin, d, q);
  for (int j = 0; j < twin.n_joints; ++j) {
    EXPECT_NEAR(kServoCheckExpected_uNm[static_cast<std::size_t>(j)], g[j] * 1e6, kRoundingTol_uNm)
        << "joint " << j;
  }
}

}  // namespace
}  // namespace haptos::selftest
