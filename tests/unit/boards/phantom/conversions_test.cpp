// The PHANToM drive chain: the tables agree with shared/models/phantom10a.drive.toml (the plant's
// source), counts → angles and torques → DAC codes agree with the double formulas.
#include "haptos/boards/phantom/conversions.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "haptos/model/load_robot.hpp"

namespace haptos::boards::phantom {
namespace {

constexpr double kTwoPi = 6.283185307179586;

TEST(PhantomTables, AgreeWithTheDriveFile) {
  const model::RobotModelD robot =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  ASSERT_EQ(robot.n_joints, static_cast<int>(kPhantomJoints));
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    const model::DriveD& d = robot.drives[i];
    EXPECT_DOUBLE_EQ(d.gear_ratio, kCableRatio[i]) << i;
    EXPECT_DOUBLE_EQ(d.torque_constant_Nm_per_A, kTorqueConstant_Nm_per_A) << i;
    EXPECT_EQ(d.encoder_counts_per_motor_rev, kCountsPerMotorRev) << i;
    // The drive file's joint scale 2π / (4096 η), printed to 9 digits.
    EXPECT_NEAR(std::abs(d.encoder_rad_per_count), rad_per_count(i), 1e-12) << i;
    // Its torque limit is the stall torque × η, to the file's 4 decimals.
    EXPECT_NEAR(d.torque_limit_Nm, kStallTorque_Nm * kCableRatio[i], 1e-4) << i;
  }
}

TEST(PhantomConversions, CountsToAnglesWithinScaleRounding) {
  constexpr DriveScales s = drive_scales(kDefaultAmpGain_A_per_V);
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    for (const std::int32_t counts : {0, 1, -1, 1234, -7300, 20000, -20000}) {
      const double want = kDirection[i] * counts * kTwoPi / (kCountsPerMotorRev * kCableRatio[i]);
      // Q31 scale: 0.5 LSB (2.3e-10 rad) per count, plus the Q28 result's 0.5 LSB.
      const double bound = std::abs(counts) * std::ldexp(0.5, -31) + std::ldexp(0.5, -28);
      EXPECT_NEAR(actuator_angle(s, i, counts).to_double(), want, bound) << i << " " << counts;
      EXPECT_EQ(counts_at(s, i, actuator_angle(s, i, counts)), counts);
    }
  }
}

TEST(PhantomConversions, CouplingAndItsTransposeConservePower) {
  const ActuatorArray<QJointPos> theta = {QJointPos::from_double(0.3), QJointPos::from_double(-0.2),
                                          QJointPos::from_double(0.5)};
  const ActuatorArray<QJointPos> q = joints_from_actuators(theta);
  EXPECT_NEAR(q[2].to_double(), 0.7, 1e-8);  // q3 − q2
  const ActuatorArray<QTorque> tau = {QTorque::from_double(0.1), QTorque::from_double(0.4),
                                      QTorque::from_double(-0.3)};
  const ActuatorArray<QTorque> tau_a = actuator_torques(tau);
  // τᵀ q̇ = τ_aᵀ θ̇ for θ̇ = (1, 2, 3): q̇ = (1, 2, 1).
  const double joint_power = 0.1 * 1 + 0.4 * 2 + -0.3 * 1;
  const double actuator_power =
      tau_a[0].to_double() * 1 + tau_a[1].to_double() * 2 + tau_a[2].to_double() * 3;
  EXPECT_NEAR(actuator_power, joint_power, 1e-5);
}

TEST(PhantomConversions, DacCodeIsTheNearestCodeAndSaturates) {
  constexpr DriveScales s = drive_scales(kDefaultAmpGain_A_per_V);
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    for (const double tau : {0.0, 0.01, -0.05, 0.3, -1.0}) {
      const double want =
          kDacZeroCode + kDirection[i] * tau * dac_codes_per_Nm(i, kDefaultAmpGain_A_per_V);
      const std::uint16_t code = dac_code(s, i, QTorque::from_double(tau), QFraction::one());
      // One rounding (0.5 code) plus the Q19 torque and Q16 scale: below 0.51 code.
      EXPECT_NEAR(code, want, 0.51) << i << " " << tau;
      // Current back from the code: within one code's current (1.7e-4 A).
      const double i_want =
          (code - kDacZeroCode) * kDacFullScale_V / kDacHalfRange_codes * kDefaultAmpGain_A_per_V;
      EXPECT_NEAR(motor_current(s, code).to_double(), i_want, 1e-6);
    }
    EXPECT_EQ(dac_code(s, i, QTorque::from_double(50.0), QFraction::one()),
              kDirection[i] > 0 ? kDacCodeMax : kDacCodeMin);
    // The thermal scale halves the code offset.
    const std::uint16_t half =
        dac_code(s, i, QTorque::from_double(0.2), QFraction::from_double(0.5));
    const std::uint16_t full = dac_code(s, i, QTorque::from_double(0.1), QFraction::one());
    EXPECT_NEAR(half, full, 1);
  }
}

}  // namespace
}  // namespace haptos::boards::phantom
