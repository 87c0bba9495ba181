// The firmware's TrcBoard against the register emulator, directly (no UDP): the counts the
// emulator makes from joint angles are the counts the driver turns back into the same angles, and
// the DAC codes the driver writes command the torques it was asked for (brief item 7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "emulator_port.hpp"
#include "haptos/boards/trc/access.hpp"
#include "haptos/boards/trc/trc_board.hpp"
#include "haptos/sim/devices/trc/trc004_emulator.hpp"

namespace haptos::sim::devices::trc {
namespace {

using namespace haptos::boards::trc;
using haptos::boards::IoResult;
using testing::EmulatorPort;

constexpr double kDeg = std::numbers::pi / 180.0;
const JointArray kReady = {0.0, -std::numbers::pi / 2, std::numbers::pi / 2, 0.0, 0.0, 0.0};
constexpr std::array<double, kTrcJoints> kScale = {1.0035e-4,  -7.3156e-5, 1.17e-4,
                                                   -8.2663e-5, -8.7376e-5, -1.6377e-4};
constexpr std::array<double, kTrcJoints> kMotorScale = {19.99,  -10.97, 22.65,
                                                        -84.80, -97.68, -95.00};
// PUMA 560 travel (trc.md §3 "Window fit"): J1 ±160°, J2/J3 encoder angle ±135° around the VAL
// offsets, J4 −110…170°, J5 ±100°, J6 ±266°.
constexpr std::array<double, kTrcJoints> kLo = {-160, -225, -45, -110, -100, -266};
constexpr std::array<double, kTrcJoints> kHi = {160, 45, 225, 170, 100, 266};

// Encoder angles and exact (real-valued) counts of the §3 inverse.
std::array<double, kTrcJoints> exact_counts(const JointArray& q) {
  JointArray th = q;
  th[1] = q[1] + std::numbers::pi / 2;
  th[2] = q[2] - std::numbers::pi / 2;
  th[4] = q[4] + 0.0139037 * q[3];
  th[5] = q[5] - 0.0130401 * q[3] + 0.180556 * th[4];
  std::array<double, kTrcJoints> c{};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    c[j] = th[j] / kScale[j] + kEncOffset_counts[j];
  }
  return c;
}

TEST(DriverEmulator, EncoderRoundTripWithinOneCountOverPumaTravel) {
  Trc004Emulator em;
  EmulatorPort port(em);
  TrcBoard board(port, {});
  em.set_joint_angles(kReady);
  ASSERT_EQ(board.open(), IoResult::kOk);
  std::mt19937 rng(7);
  JointArray q = kReady;
  wire::SensorFrame f{};
  // Joint-space tolerance of one count per joint, propagated through the wrist coupling, plus
  // 2 µrad of fixed-point rounding.
  const std::array<double, kTrcJoints> tol = {
      std::abs(kScale[0]),
      std::abs(kScale[1]),
      std::abs(kScale[2]),
      std::abs(kScale[3]),
      std::abs(kScale[4]) + 0.0139037 * std::abs(kScale[3]),
      std::abs(kScale[5]) + 0.0130401 * std::abs(kScale[3]) + 0.180556 * std::abs(kScale[4])};
  constexpr int kTargets = 200;
  constexpr int kStepsPerMove = 2000;  // ≤ 4.7 mrad per 1 ms read: a plausible speed, no glitch
  for (int t = 0; t < kTargets; ++t) {
    JointArray target{};
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      target[j] = std::uniform_real_distribution<double>(kLo[j], kHi[j])(rng) * kDeg;
    }
    for (int s = 1; s <= kStepsPerMove; ++s) {
      JointArray p{};
      for (std::size_t j = 0; j < kTrcJoints; ++j) {
        p[j] = q[j] + (target[j] - q[j]) * s / kStepsPerMove;
      }
      em.set_joint_angles(p);
      ASSERT_EQ(board.read(f), IoResult::kOk);
    }
    q = target;
    const auto exact = exact_counts(q);
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      ASSERT_LE(std::abs(f.enc_counts[j] - exact[j]), 0.5 + 1e-6)
          << "J" << j + 1 << " target " << t;
      ASSERT_NEAR(f.q_urad[j] * 1e-6, q[j], tol[j] + 2e-6) << "J" << j + 1 << " target " << t;
    }
    EXPECT_EQ(f.board_status & wire::kBoardFaultEncoder, 0U) << "smooth motion is no glitch";
  }
}

// A calibrated card (the emulator's default) keeps its counters through the driver's init, so the
// driver reads the plant's pose whatever it is; a fresh card is zeroed with the arm taken as READY.
TEST(DriverEmulator, InitKeepsACalibratedCardAndZeroesAFreshOneAtReady) {
  const JointArray q0 = {0.0, -0.5, 0.5, 0.0, 0.3, 0.0};
  for (const bool calibrated : {true, false}) {
    Trc004Config config{};
    config.calibrated_at_power_up = calibrated;
    Trc004Emulator em(config);
    em.set_joint_angles(q0);
    EmulatorPort port(em);
    TrcBoard board(port, {});
    ASSERT_EQ(board.open(), IoResult::kOk);
    wire::SensorFrame f{};
    ASSERT_EQ(board.read(f), IoResult::kOk);
    const JointArray& expected = calibrated ? q0 : kReady;
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      EXPECT_NEAR(f.q_urad[j] * 1e-6, expected[j], 2 * std::abs(kScale[j]) + 2e-6)
          << (calibrated ? "calibrated" : "fresh") << " J" << j + 1;
    }
    EXPECT_EQ((em.status() & kStatusCalib) != 0U, calibrated);
  }
}

TEST(DriverEmulator, DacRoundTripWithinOneLsb) {
  Trc004Emulator em;
  EmulatorPort port(em);
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  std::mt19937 rng(8);
  wire::CommandFrame c{};
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = kTrcJoints;
  c.amp_enable_mask = 0x3F;
  for (std::uint32_t k = 0; k < 2000; ++k) {
    c.wdog_kick = k;
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      const double limit_Nm = 2047.0 / std::abs(kMotorScale[j]);  // inside DAC saturation
      c.tau_uNm[j] = static_cast<std::int32_t>(
          std::uniform_real_distribution<double>(-limit_Nm, limit_Nm)(rng) * 1e6);
    }
    ASSERT_EQ(board.write(c), IoResult::kOk);
    ASSERT_TRUE(em.power_on());
    const JointArray tau = em.dac_torques_Nm();
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      ASSERT_NEAR(tau[j], c.tau_uNm[j] * 1e-6, 1.0 / std::abs(kMotorScale[j]))
          << "J" << j + 1 << " one DAC LSB = 1/|motorScale| N·m";
    }
  }
  board.close();
  EXPECT_FALSE(em.power_on());
  EXPECT_EQ(em.dac_codes(),
            (std::array<std::uint16_t, kTrcJoints>{0x800, 0x800, 0x800, 0x800, 0x800, 0x800}));
}

TEST(DriverEmulator, PotReadAndIndexRearmThroughTheDriverSequences) {
  Trc004Config config{};
  config.adc_busy_polls = 5;
  Trc004Emulator em(config);
  EmulatorPort port(em);
  JointArray q = kReady;
  q[1] = -1.0;
  em.set_joint_angles(q);
  std::uint16_t shadow = 0;
  std::uint16_t raw = 0;
  ASSERT_TRUE(pot_read(port, shadow, 1, raw));
  EXPECT_NEAR(raw, config.pot_raw_at_zero[1] - config.pot_raw_per_rad[1], 16.0);
  EXPECT_EQ(shadow & kDiscreteAdcMask, 0U) << "the mask bit is cleared after the read";
  index_rearm(port, shadow, 0x3F);
  EXPECT_EQ(em.discrete() & kDiscreteIndexEnableAll, kDiscreteIndexEnableAll);
  q[0] = 0.02;  // J1 through its index at 70 counts (≈ 0.007 rad)
  em.set_joint_angles(q);
  EXPECT_TRUE(index_captured(port.read16(kStatusReg), 0));
  EXPECT_FALSE(index_captured(port.read16(kStatusReg), 1));
}

// The card's watchdog drops power while the firmware still requests it: the board reports
// kBoardFaultAmp and watchdog kExpired (trc_board.hpp), and the emulator's DACs are at 0x800.
TEST(DriverEmulator, CardWatchdogTripIsReportedAsExpired) {
  Trc004Config config{};
  config.watchdog_timeout_ns = 3000000;
  Trc004Emulator em(config);
  EmulatorPort port(em);
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::CommandFrame c{};
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = kTrcJoints;
  c.amp_enable_mask = 0x3F;
  c.tau_uNm[2] = 3000000;
  wire::SensorFrame f{};
  std::uint64_t t = 0;
  for (std::uint32_t k = 0; k < 5; ++k) {
    em.set_time_ns(t += 1000000);
    ASSERT_EQ(board.read(f), IoResult::kOk);
    c.wdog_kick = k;
    ASSERT_EQ(board.write(c), IoResult::kOk);
  }
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kArmed);
  em.set_time_ns(t += 4000000);  // the firmware stalled 4 ms: no end-of-cycle
  EXPECT_TRUE(em.watchdog_tripped());
  EXPECT_EQ(em.dac_codes()[2], kDacZeroCode);
  c.wdog_kick = 99;
  ASSERT_EQ(board.write(c), IoResult::kOk);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kExpired);
  EXPECT_NE(f.board_status & wire::kBoardFaultAmp, 0U);
  EXPECT_FALSE(em.power_on());
}

}  // namespace
}  // namespace haptos::sim::devices::trc
