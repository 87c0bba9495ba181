// TrcBoard's register traffic and status inference against a recording fake port.
#include "haptos/boards/trc/trc_board.hpp"

#include <gtest/gtest.h>

#include "fake_port.hpp"
#include "haptos/wire/frame_codec.hpp"

namespace haptos::boards::trc {
namespace {

using testing::FakePort;
using Write = std::pair<std::uint8_t, std::uint16_t>;

wire::CommandFrame torque_cmd(std::uint32_t kick, std::int32_t tau_uNm, std::uint8_t mask = 0x3F) {
  wire::CommandFrame c{};
  c.wdog_kick = kick;
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = kTrcJoints;
  c.amp_enable_mask = mask;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    c.tau_uNm[j] = tau_uNm;
  }
  return c;
}

// ROBOT.C system_init on a card that is not calibrated (trc.md §2 "Init").
TEST(TrcBoard, InitOnUncalibratedCardPresetsCounters) {
  FakePort port;
  port.set(kStatusReg, 0xC000 | kStatusIndexFlagsAll);  // power + A/D bits set: the odd shift
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  ASSERT_GE(port.writes.size(), 8U);
  EXPECT_EQ(port.writes[0], (Write{kDiscreteReg, 0x00C0})) << "(STATUS & 0xC000) >> 8";
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_EQ(port.writes[1 + j],
              (Write{enc_load_offset(j), static_cast<std::uint16_t>(kEncOffset_counts[j])}));
  }
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_EQ(port.last_write(dac_offset(j)), kDacZeroCode);
  }
  EXPECT_EQ(port.last_write(kDiscreteReg), 0U) << "DISCRETE = 0: power off, nothing armed";
  EXPECT_EQ(port.ends, 1) << "the init exchange is one cycle";
}

TEST(TrcBoard, InitOnCalibratedCardKeepsCounters) {
  FakePort port;
  port.set(kStatusReg, kStatusCalib | kStatusIndexFlagsAll);
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  for (const Write& w : port.writes) {
    EXPECT_FALSE(w.first >= kEncLoadBase && w.first < kAdcMuxSelect) << "no preset when calibrated";
  }
  EXPECT_EQ(port.last_write(kDiscreteReg), kDiscreteCalib);
}

TEST(TrcBoard, ReadBuildsAValidSensorFrame) {
  FakePort port;
  port.set(kStatusReg, kStatusIndexFlagsAll);
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  port.set(enc_count_offset(0), 1000);  // +0.10035 rad on J1
  port.set(enc_count_offset(3), 8000);
  port.aux.have_din = true;
  port.aux.din = wire::kDinDeadmanHeld;
  port.aux.t_sim_ns = 7000000;
  port.aux.sim_step = 7;
  wire::SensorFrame f{};
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_TRUE(wire::fields_valid(f));
  EXPECT_EQ(f.n_joints, kTrcJoints);
  EXPECT_EQ(f.valid, wire::kSensorValidEncoder | wire::kSensorValidPosition);
  EXPECT_EQ(f.enc_counts[0], 1000);
  EXPECT_EQ(f.q_urad[0], 100350);
  EXPECT_EQ(f.q_urad[1], -kHalfPi_urad);
  EXPECT_EQ(f.t_ns, 7000000U) << "lockstep: t_ns is the simulated time";
  EXPECT_EQ(f.sim_step, 7U);
  EXPECT_NE(f.board_status & wire::kBoardStatusLockstep, 0U);
  EXPECT_NE(f.din & wire::kDinDeadmanHeld, 0U);
  EXPECT_EQ(f.ft_status, wire::FtStatus::kAbsent);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kDisarmed);
  EXPECT_EQ(board.now_ns(), 7000000U);
}

TEST(TrcBoard, WriteConvertsTorquesAndGatesPower) {
  FakePort port;
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  ASSERT_EQ(board.write(torque_cmd(1, 1000000)), IoResult::kOk);  // 1 N·m on every joint
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_EQ(port.last_write(dac_offset(j)), dac_code(j, 1000000)) << j;
  }
  EXPECT_EQ(port.last_write(dac_offset(0)), 0x800 + 19);
  EXPECT_EQ(port.last_write(dac_offset(3)), 0x800 - 84);
  EXPECT_NE(port.last_write(kDiscreteReg) & kDiscretePower, 0U);

  ASSERT_EQ(board.write(torque_cmd(2, 1000000, 0x01)), IoResult::kOk);  // only J1 enabled
  EXPECT_EQ(port.last_write(dac_offset(0)), 0x800 + 19);
  EXPECT_EQ(port.last_write(dac_offset(1)), kDacZeroCode);

  wire::CommandFrame zero = torque_cmd(3, 1000000);
  zero.mode = wire::CommandMode::kZeroTorque;
  ASSERT_EQ(board.write(zero), IoResult::kOk);
  EXPECT_EQ(port.last_write(dac_offset(0)), kDacZeroCode);
  EXPECT_NE(port.last_write(kDiscreteReg) & kDiscretePower, 0U) << "amps stay on in zero torque";

  ASSERT_EQ(board.write(torque_cmd(4, 1000000, 0)), IoResult::kOk);
  EXPECT_EQ(port.last_write(kDiscreteReg) & kDiscretePower, 0U) << "no amp enabled: power off";
  board.close();
  board.close();
  EXPECT_TRUE(port.closed);
  EXPECT_EQ(port.last_write(kDiscreteReg) & kDiscretePower, 0U);
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_EQ(port.last_write(dac_offset(j)), kDacZeroCode);
  }
}

TEST(TrcBoard, PowerThatNeverComesIsAnAmpFault) {
  FakePort port;
  TrcBoardConfig config{};
  config.power_on_timeout_cycles = 5;
  TrcBoard board(port, config);
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::SensorFrame f{};
  for (std::uint32_t k = 0; k < config.power_on_timeout_cycles; ++k) {
    ASSERT_EQ(board.write(torque_cmd(k, 0)), IoResult::kOk);
    ASSERT_EQ(board.read(f), IoResult::kOk);
    EXPECT_EQ(f.board_status & wire::kBoardFaultAmp, 0U)
        << "cycle " << k << " is within the timeout";
  }
  ASSERT_EQ(board.write(torque_cmd(99, 0)), IoResult::kOk);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_NE(f.board_status & wire::kBoardFaultAmp, 0U);
  EXPECT_EQ(f.din & (0x3FU << wire::kDinAmpOkShift), 0U) << "amp-ok bits drop with the fault";
}

TEST(TrcBoard, PowerDroppedUnderUsExpiresTheWatchdog) {
  FakePort port;
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::SensorFrame f{};
  ASSERT_EQ(board.write(torque_cmd(1, 2000000)), IoResult::kOk);
  port.set(kStatusReg, kStatusPowerOn);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kArmed);
  EXPECT_NE(f.din & (1U << wire::kDinBrakeReleasedShift), 0U) << "brakes follow arm power";
  ASSERT_EQ(board.write(torque_cmd(2, 2000000)), IoResult::kOk);
  port.set(kStatusReg, 0);  // the card dropped power (its watchdog, the E-stop chain)
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kExpired);
  EXPECT_NE(f.board_status & wire::kBoardFaultAmp, 0U);
  ASSERT_EQ(board.write(torque_cmd(3, 2000000)), IoResult::kOk);
  EXPECT_EQ(port.last_write(dac_offset(0)), kDacZeroCode) << "no torque after power loss";
  ASSERT_EQ(board.write(torque_cmd(4, 0, 0)), IoResult::kOk);  // firmware drops the amps
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kDisarmed) << "the latch clears with POWER_BIT";
}

TEST(TrcBoard, StuckKickCutsTorqueAndPower) {
  FakePort port;
  TrcBoardConfig config{};
  config.kick_stuck_limit_cycles = 3;
  TrcBoard board(port, config);
  ASSERT_EQ(board.open(), IoResult::kOk);
  for (int k = 0; k < 4; ++k) {
    ASSERT_EQ(board.write(torque_cmd(9, 1000000)), IoResult::kOk);
    EXPECT_NE(port.last_write(dac_offset(0)), kDacZeroCode) << "repeat " << k << " within limit";
  }
  ASSERT_EQ(board.write(torque_cmd(9, 1000000)), IoResult::kOk);
  EXPECT_EQ(port.last_write(dac_offset(0)), kDacZeroCode);
  EXPECT_EQ(port.last_write(kDiscreteReg) & kDiscretePower, 0U);
  wire::SensorFrame f{};
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kExpired);
}

TEST(TrcBoard, EncoderJumpIsAGlitch) {
  FakePort port;
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::SensorFrame f{};
  port.set(enc_count_offset(2), 50);  // 50 counts in 1 ms on J3 = 5.9 rad/s: plausible
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.board_status & wire::kBoardFaultEncoder, 0U);
  port.set(enc_count_offset(2), 50 + 500);  // 58 rad/s: a glitch
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_NE(f.board_status & wire::kBoardFaultEncoder, 0U);
  EXPECT_EQ(f.enc_counts[2], 550) << "the counts are still reported as read";
}

// The plausible motion scales with the time since the last read: after a 50 ms stall the arm may
// have moved 50 periods' worth.
TEST(TrcBoard, GlitchThresholdScalesWithElapsedTime) {
  FakePort port;
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::SensorFrame f{};
  port.aux.t_sim_ns = 1000000;
  ASSERT_EQ(board.read(f), IoResult::kOk);
  port.aux.t_sim_ns = 51000000;             // 50 periods later
  port.set(enc_count_offset(2), 50 * 50);  // 5.9 rad/s for 50 ms
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.board_status & wire::kBoardFaultEncoder, 0U);
  port.aux.t_sim_ns = 52000000;  // one period, the same jump again
  port.set(enc_count_offset(2), 2 * 50 * 50);
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_NE(f.board_status & wire::kBoardFaultEncoder, 0U);
}

TEST(TrcBoard, TimeoutKeepsTheFrameAndTheLoopGoesOn) {
  FakePort port;
  TrcBoard board(port, {});
  ASSERT_EQ(board.open(), IoResult::kOk);
  wire::SensorFrame f{};
  f.seq = 1234;
  port.next_begin = IoResult::kTimeout;
  EXPECT_EQ(board.read(f), IoResult::kTimeout);
  EXPECT_EQ(f.seq, 1234U) << "out untouched";
  const int ends = port.ends;
  port.next_begin = IoResult::kOk;
  ASSERT_EQ(board.read(f), IoResult::kOk);  // no write() in between
  EXPECT_EQ(port.ends, ends + 1) << "the unwritten cycle is ended so a lockstep sim can step";
  EXPECT_EQ(f.seq, 1U);
}

}  // namespace
}  // namespace haptos::boards::trc
