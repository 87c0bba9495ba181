// The whole TRC sim link over real loopback UDP: the firmware side (TrcBoard on SimLinkBackend)
// in the test thread, the sim board side (SimLinkServer + Trc004Emulator + a scripted plant) in a
// second thread, in lockstep, with a dropped and a corrupted snapshot injected.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "haptos/boards/ft/rdt_record.hpp"
#include "haptos/boards/trc/access.hpp"
#include "haptos/boards/trc/sim_link_backend.hpp"
#include "haptos/boards/trc/trc_board.hpp"
#include "haptos/sim/devices/trc/sim_link_server.hpp"

namespace haptos::sim::devices::trc {
namespace {

using namespace haptos::boards::trc;
using namespace std::chrono_literals;
using haptos::boards::IoResult;

constexpr std::uint64_t kPeriod_ns = 1000000;  // 1 kHz
constexpr std::uint32_t kSteps = 300;
constexpr std::uint32_t kDroppedStep = 100;
constexpr std::uint32_t kCorruptStep = 200;
constexpr std::uint32_t kPotStep = 150;

JointArray plant_q(std::uint32_t step) {
  const double t = step * 1e-3;
  return {0.3 * std::sin(2 * t),
          -std::numbers::pi / 2 + 0.2 * t,
          std::numbers::pi / 2 - 0.1 * t,
          0.5 * t,
          -0.4 * t,
          1.0 * std::sin(3 * t)};
}

std::array<std::uint8_t, wire::kFtRdtRecord_B> ft_record(std::uint32_t step) {
  boards::ft::RdtRecord r{};
  r.rdt_sequence = step + 1;
  r.force_counts = {2000000 + static_cast<std::int32_t>(step) * 1000, 0, -500000};
  r.torque_counts = {0, 0, 250000};
  std::array<std::uint8_t, wire::kFtRdtRecord_B> b{};
  boards::ft::encode_rdt(r, b);
  return b;
}

struct SimBoardThread {
  SimLinkServer server;
  Trc004Emulator emulator;
  std::vector<JointArray> tau_after_step;
  std::atomic<bool> ok{true};
  std::thread thread;

  void run() {
    StepInputs in{};
    in.din = wire::kDinDeadmanHeld;
    in.ft_valid = true;
    emulator.set_joint_angles(plant_q(0));
    in.ft_rdt = ft_record(0);
    if (accept_firmware(emulator, server, in, 5s) != StepResult::kEndOfCycle) {
      ok = false;
      return;
    }
    for (std::uint32_t step = 0; step < kSteps; ++step) {
      in.sim_step = step;
      in.t_sim_ns = step * kPeriod_ns;
      emulator.set_time_ns(in.t_sim_ns);
      emulator.set_joint_angles(plant_q(step));
      in.ft_rdt = ft_record(step);
      in.inject = step == kDroppedStep ? wire::kInjectDropped : 0U;
      in.corrupt = step == kCorruptStep;
      if (serve_step(emulator, server, in, 5s) != StepResult::kEndOfCycle) {
        ok = false;
        return;
      }
      tau_after_step.push_back(emulator.dac_torques_Nm());
    }
    // close(): the firmware's last writes (DACs 0x800, power off), with no cycle flag.
    wire::PortWriteFrame last{};
    if (server.receive_write(last, 5s)) {
      emulator.apply(last);
    }
  }
};

TEST(SimLinkLoop, LockstepLoopOverLoopbackUdp) {
  SimBoardThread sim;
  sim.thread = std::thread([&sim] { sim.run(); });

  SimLinkConfig link{};
  link.udp_port = sim.server.port();
  link.lockstep = true;
  SimLinkBackend backend(link);
  // The tare from one record: the records here ramp by 1 N a step, so the default mean of the
  // first records would tare somewhere in the ramp.
  TrcBoardConfig config{};
  config.ft.bias_average_records = 1;
  TrcBoard board(backend, config);
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();

  wire::CommandFrame cmd{};
  cmd.mode = wire::CommandMode::kTorque;
  cmd.n_joints = kTrcJoints;
  cmd.amp_enable_mask = 0x3F;
  wire::SensorFrame f{};
  int timeouts = 0;
  std::uint16_t pot_raw = 0;
  for (std::uint32_t step = 0; step < kSteps; ++step) {
    const IoResult r = board.read(f);
    if (step == kDroppedStep || step == kCorruptStep) {
      EXPECT_EQ(r, IoResult::kTimeout) << "step " << step;
      ++timeouts;
    } else {
      ASSERT_EQ(r, IoResult::kOk) << "step " << step << ": " << board.last_error();
      EXPECT_EQ(f.sim_step, step);
      EXPECT_EQ(f.t_ns, step * kPeriod_ns) << "lockstep: t_ns is the simulated time";
      const JointArray q = plant_q(step);
      for (std::size_t j = 0; j < kTrcJoints; ++j) {
        // One count of J6 (1.6e-4 rad) plus the J5 coupling: the worst joint's tolerance.
        ASSERT_NEAR(f.q_urad[j] * 1e-6, q[j], 2.5e-4) << "J" << j + 1 << " step " << step;
      }
      EXPECT_NE(f.din & wire::kDinDeadmanHeld, 0U);
      EXPECT_EQ(f.ft_status, wire::FtStatus::kOk);
      // Tared at the first record (2 N): step k reads k·1000 counts = k mN.
      EXPECT_EQ(f.force_sensor_mN[0], static_cast<std::int32_t>(step)) << "step " << step;
    }
    if (step == kPotStep) {  // mid-cycle A/D polling: the plant must not step meanwhile
      std::uint16_t shadow = board.discrete_shadow();
      ASSERT_TRUE(pot_read(backend, shadow, 0, pot_raw));
    }
    cmd.wdog_kick = step;
    for (std::size_t j = 0; j < kTrcJoints; ++j) {
      cmd.tau_uNm[j] = static_cast<std::int32_t>((j + 1) * 500000);  // 0.5 .. 3 N·m
    }
    ASSERT_EQ(board.write(cmd), IoResult::kOk) << board.last_error();
  }
  board.close();
  sim.thread.join();
  ASSERT_TRUE(sim.ok) << "the sim board saw every step end";
  EXPECT_EQ(timeouts, 2);
  EXPECT_EQ(backend.dropped_snapshots(), 1U);
  EXPECT_EQ(backend.rejected_snapshots(), 1U);
  ASSERT_EQ(sim.tau_after_step.size(), kSteps);
  const JointArray& tau = sim.tau_after_step.back();
  constexpr std::array<double, kTrcJoints> kMotorScale = {19.99,  -10.97, 22.65,
                                                          -84.80, -97.68, -95.00};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_NEAR(tau[j], (j + 1) * 0.5, 1.0 / std::abs(kMotorScale[j])) << "J" << j + 1;
  }
  const Trc004Config c{};
  const double expected_pot = c.pot_raw_at_zero[0] + c.pot_raw_per_rad[0] * plant_q(kPotStep)[0];
  EXPECT_NEAR(pot_raw, expected_pot, 16.0) << "one 12-bit LSB";
  EXPECT_FALSE(sim.emulator.power_on()) << "close() dropped POWER_BIT";
}

// Real time: a missing snapshot costs one period and gives kTimeout, not kClosed; the loop goes
// on and picks up the next snapshot.
TEST(SimLinkLoop, RealTimeMissingSnapshotIsATimeout) {
  SimLinkServer server;
  Trc004Emulator emulator;
  std::atomic<bool> served{false};
  std::thread sim([&] {
    StepInputs in{};
    in.lockstep = false;
    if (accept_firmware(emulator, server, in, 5s) != StepResult::kEndOfCycle) {
      return;
    }
    in.sim_step = 1;
    served = serve_step(emulator, server, in, 5s) == StepResult::kEndOfCycle;
  });
  SimLinkConfig link{};
  link.udp_port = server.port();
  link.lockstep = false;
  link.rate_Hz = 1000;
  SimLinkBackend backend(link);
  TrcBoard board(backend, {});
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  EXPECT_FALSE(board.lockstep());
  wire::SensorFrame f{};
  ASSERT_EQ(board.read(f), IoResult::kOk);
  EXPECT_EQ(f.board_status & wire::kBoardStatusLockstep, 0U);
  EXPECT_EQ(f.sim_step, 0U) << "sim_step is a lockstep field";
  ASSERT_EQ(board.write(wire::CommandFrame{}), IoResult::kOk);
  sim.join();
  EXPECT_TRUE(served);
  EXPECT_EQ(board.read(f), IoResult::kTimeout) << "no sim board any more: one period, then timeout";
  board.close();
}

// Without a sim board, lockstep gives up after its wall-time limit with a clear error.
TEST(SimLinkLoop, SilentSimBoardIsClosed) {
  SimLinkServer server;  // bound but never answering
  SimLinkConfig link{};
  link.udp_port = server.port();
  SimLinkBackend backend(link);
  EXPECT_EQ(backend.open(), IoResult::kClosed);
  EXPECT_NE(std::string(backend.last_error()).find("no snapshot within 2 s"), std::string::npos)
      << backend.last_error();
}

}  // namespace
}  // namespace haptos::sim::devices::trc
