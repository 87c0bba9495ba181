// The motor thermal model in fixed point against its double twin, and the vendor's limiting.
#include "haptos/boards/phantom/thermal.hpp"

#include <gtest/gtest.h>

#include "haptos/twins/phantom/card_emulator.hpp"

namespace haptos::boards::phantom {
namespace {

constexpr std::uint32_t kRate_Hz = 1000;
constexpr double kDt_s = 1.0 / kRate_Hz;

ActuatorArray<QCurrent> currents(double a, double b, double c) {
  return {QCurrent::from_double(a), QCurrent::from_double(b), QCurrent::from_double(c)};
}

TEST(PhantomThermal, MatchesTheDoubleTwinOverAMinute) {
  const ThermalModel m = thermal_model(kRate_Hz);
  ThermalState s;
  twins::phantom::ThermalTwin twin;
  const Eigen::Vector3d i(kContinuousCurrent_A, 3.0, 0.5);
  double worst_K = 0.0;
  for (int k = 0; k < 60 * static_cast<int>(kRate_Hz); ++k) {
    thermal_step(m, s, currents(i[0], i[1], i[2]));
    twin.step(i, kDt_s);
    for (std::size_t j = 0; j < kPhantomJoints; ++j) {
      worst_K = std::max(worst_K, std::abs(s.winding_K[j].to_double() - twin.winding_K[j]));
    }
  }
  // Per step each update rounds to 0.5 LSB of Q20 (4.8e-7 K) and the coefficients are Q30: over
  // 6e4 steps the drift is bounded by 6e4 × 1e-6 K = 0.06 K; the measured worst is far below.
  EXPECT_LT(worst_K, 0.06);
  // 3 A in a 2.18 Ω winding is 19.6 W; after 60 s the winding has risen well past its 12 s
  // time constant: the twin's value, within 1 %.
  EXPECT_NEAR(s.theta_max.to_double(), twin.theta_max, 0.01 * twin.theta_max);
  RecordProperty("worst_winding_error_K", std::to_string(worst_K));
}

TEST(PhantomThermal, StallCurrentLimitsThenFaults) {
  const ThermalModel m = thermal_model(kRate_Hz);
  ThermalState s;
  double t_limit_s = -1.0;
  double t_fault_s = -1.0;
  for (int k = 0; k < 30 * static_cast<int>(kRate_Hz) && t_fault_s < 0.0; ++k) {
    thermal_step(m, s, currents(kStallCurrent_A, 0.0, 0.0));
    if (t_limit_s < 0.0 && s.limiting) {
      t_limit_s = k * kDt_s;
    }
    if (s.overheated) {
      t_fault_s = k * kDt_s;
    }
  }
  // 66 W into C_w = 3.87 J/K heats the winding by ~17 K/s at first: 0.7 (70 K) after ~4.5 s,
  // 1.0 after ~7 s (the housing path slows it); the limiter ramped the scale down meanwhile.
  EXPECT_GT(t_limit_s, 3.0);
  EXPECT_LT(t_limit_s, 6.0);
  EXPECT_GT(t_fault_s, t_limit_s);
  EXPECT_LT(s.scale.to_double(), 0.5);
  EXPECT_GE(s.scale.to_double(), kContinuousFraction - 1e-6);
}

TEST(PhantomThermal, ReleasesBelowHalfAndRecovers) {
  const ThermalModel m = thermal_model(kRate_Hz);
  ThermalState s;
  s.winding_K = {QTemperatureK::from_double(80.0), QTemperatureK::zero(), QTemperatureK::zero()};
  s.housing_K = s.winding_K;
  thermal_step(m, s, currents(0.0, 0.0, 0.0));
  EXPECT_TRUE(s.limiting);
  for (int k = 0; k < 600 * static_cast<int>(kRate_Hz) && s.limiting; ++k) {
    thermal_step(m, s, currents(0.0, 0.0, 0.0));
  }
  EXPECT_FALSE(s.limiting);
  EXPECT_LT(s.theta_max.to_double(), kWarmLimitOff);
  for (int k = 0; k < 5 * static_cast<int>(kRate_Hz); ++k) {
    thermal_step(m, s, currents(0.0, 0.0, 0.0));
  }
  EXPECT_GT(s.scale.to_double(), 0.99);  // 5 time constants of the 1 s recovery
}

}  // namespace
}  // namespace haptos::boards::phantom
