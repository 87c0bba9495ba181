// Counts <-> angles and torque -> DAC against the double-precision formulas of trc.md §3–4.
#include "haptos/boards/trc/conversions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace haptos::boards::trc {
namespace {

constexpr std::array<double, kTrcJoints> kScale = {1.0035e-4,  -7.3156e-5, 1.17e-4,
                                                   -8.2663e-5, -8.7376e-5, -1.6377e-4};
constexpr std::array<double, kTrcJoints> kMotorScale = {19.99,  -10.97, 22.65,
                                                        -84.80, -97.68, -95.00};

// All counts at their offsets is the READY pose (0, −π/2, +π/2, 0, 0, 0) (trc.md §3).
TEST(TrcConversions, OffsetsGiveReady) {
  std::array<std::int32_t, kTrcJoints> counts = kEncOffset_counts;
  const auto q = joint_angles_urad(TrcRevision::kRevE, counts);
  const std::array<std::int32_t, kTrcJoints> ready = {0, -kHalfPi_urad, kHalfPi_urad, 0, 0, 0};
  EXPECT_EQ(q, ready);
}

// The fixed-point path against ROBOT.C's formula in double: within 1 µrad (the Q16 scales and Q30
// coupling factors round at < 0.3 µrad over ±40000 counts; the outputs round once more).
TEST(TrcConversions, AnglesMatchTheDoubleFormula) {
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::int32_t> counts_dist(-40000, 40000);
  for (int i = 0; i < 20000; ++i) {
    std::array<std::int32_t, kTrcJoints> c{};
    std::array<double, kTrcJoints> th{};
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      c[j] = counts_dist(rng);
      th[j] = kScale[j] * (c[j] - kEncOffset_counts[j]);
    }
    const auto q = joint_angles_urad(TrcRevision::kRevE, c);
    const std::array<double, kTrcJoints> ref = {
        th[0], th[1] - std::numbers::pi / 2, th[2] + std::numbers::pi / 2,
        th[3], th[4] - 0.0139037 * th[3],    th[5] - (-0.0130401 * th[3] + 0.180556 * th[4])};
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      ASSERT_NEAR(q[j] * 1e-6, ref[j], 1.5e-6) << "joint " << j + 1;
    }
  }
}

TEST(TrcConversions, RevDHalvesJoint6Scale) {
  EXPECT_EQ(encoder_angle_urad(TrcRevision::kRevE, 5, 1000), -163770);
  EXPECT_EQ(encoder_angle_urad(TrcRevision::kRevD, 5, 1000), -81885);
  EXPECT_EQ(encoder_angle_urad(TrcRevision::kRevD, 0, 1000),
            encoder_angle_urad(TrcRevision::kRevE, 0, 1000));
}

// The counters wrap mod 2^16; the unwrap follows any motion below 2^15 counts per read.
TEST(TrcConversions, UnwrapFollowsAcrossTheSixteenBitWrap) {
  EncoderUnwrap u{};
  std::array<std::uint16_t, kTrcJoints> raw{};
  raw.fill(32760);
  unwrap_update(u, raw);
  EXPECT_EQ(u.counts[0], 32760);
  for (int step = 0; step < 100; ++step) {  // +20 counts per read, through 32767 -> -32768
    for (auto& r : raw) {
      r = static_cast<std::uint16_t>(r + 20);
    }
    const auto moved = unwrap_update(u, raw);
    ASSERT_EQ(moved[3], 20);
  }
  EXPECT_EQ(u.counts[0], 32760 + 2000) << "no fold at the wrap";
  for (int step = 0; step < 4000; ++step) {  // back down through 0 and the wrap again
    for (auto& r : raw) {
      r = static_cast<std::uint16_t>(r - 20);
    }
    unwrap_update(u, raw);
  }
  EXPECT_EQ(u.counts[5], 32760 + 2000 - 80000);
  unwrap_preset(u, 2, 8000);
  raw[2] = 8005;
  unwrap_update(u, raw);
  EXPECT_EQ(u.counts[2], 8005);
}

TEST(TrcConversions, PresetPathIsTruncatedInverseWithOffset) {
  // θ = 0.5 rad on J4: trunc(0.5 / −8.2663e-5) + 8000 = −6048 + 8000.
  EXPECT_EQ(preset_counts(TrcRevision::kRevE, 3, 500000), static_cast<std::uint16_t>(8000 - 6048));
  EXPECT_EQ(preset_counts(TrcRevision::kRevE, 0, 0), 0);
}

// trunc(τ·motorScale) + 0x800 exactly as ROBOT.C computes it in double (truncation before the
// offset), and clamped.
TEST(TrcConversions, DacCodeIsRobotCFormula) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<std::int32_t> tau_dist(-250000000, 250000000);
  for (int i = 0; i < 50000; ++i) {
    const std::size_t j = static_cast<std::size_t>(i) % kTrcJoints;
    const std::int32_t tau_uNm = tau_dist(rng);
    const double ref = std::clamp(std::trunc(tau_uNm * 1e-6 * kMotorScale[j]) + 0x800, 0.0, 4095.0);
    ASSERT_EQ(dac_code(j, tau_uNm), static_cast<std::uint16_t>(ref))
        << "j " << j << " tau " << tau_uNm;
  }
  EXPECT_EQ(dac_code(0, 0), kDacZeroCode);
  EXPECT_EQ(dac_code(0, 200000000), kDacMaxCode);
  EXPECT_EQ(dac_code(0, -200000000), 0);
}

// τ -> code -> τ within one DAC LSB (1/|motorScale| N·m): the DAC's own resolution.
TEST(TrcConversions, DacRoundTripWithinOneLsb) {
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    const double lsb_uNm = 1e6 / std::abs(kMotorScale[j]);
    const double limit_uNm = 2047 * lsb_uNm;
    for (double tau = -limit_uNm; tau <= limit_uNm; tau += limit_uNm / 997) {
      const auto tau_uNm = static_cast<std::int32_t>(tau);
      const std::int32_t back = dac_torque_uNm(j, dac_code(j, tau_uNm));
      ASSERT_LE(std::abs(back - tau_uNm), lsb_uNm + 1) << "joint " << j + 1 << " tau " << tau_uNm;
    }
  }
}

}  // namespace
}  // namespace haptos::boards::trc
