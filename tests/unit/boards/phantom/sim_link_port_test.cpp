// The PhantomBoard over SimLinkPort against the emulated card served on the sim link
// (sim/devices/phantom): the board's open() handshake and id check, counters → joint angles after
// the inkwell calibration at kSimInkwellJoint_rad, torques through the DACs back to the card's
// joint torques, lost samples, and the spec parser's one-line errors. The firmware side runs in a
// thread, as haptos-fw would in its own process.
#include "haptos/boards/phantom/sim_link_port.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "haptos/sim/devices/phantom/phantom_link.hpp"
#include "haptos/twins/phantom/card_emulator.hpp"

namespace haptos::boards::phantom {
namespace {

namespace link = sim::devices::phantom;
constexpr auto kWait = std::chrono::seconds(5);
constexpr std::uint64_t kPeriod_ns = 1'000'000;
constexpr double kMicro = 1e6;
constexpr int kCycles = 6;
// One encoder count of the coarsest axis (joint 2/3: 2π / (4096 · 11.2) rad) bounds the angle
// error; the DAC's 16 bits over ±10 V at 0.55 A/V and 23.4 mN·m/A · 13.3 bound the torque's.
constexpr double kAngleTol_rad = 1.4e-4;
constexpr double kTorqueTol_Nm = 1e-3;

std::string spec_for(const link::SimLinkServer& server) {
  return std::string(kSimBoardPrefix) + "127.0.0.1:" + std::to_string(server.port());
}

TEST(PhantomSimLinkPort, OpensCalibratesInTheInkwellAndClosesTheLoop) {
  twins::phantom::CardOptions options;
  options.counter_offset = {1234, -777, 42};  // power-up leaves the counters anywhere
  twins::phantom::PhantomCardEmulator card(options);
  link::SimLinkServer server;
  const Eigen::Vector3d q_ink(kSimInkwellJoint_rad[0], kSimInkwellJoint_rad[1],
                              kSimInkwellJoint_rad[2]);
  const Eigen::Vector3d q_out = q_ink + Eigen::Vector3d(0.05, -0.03, 0.02);
  const Eigen::Vector3d tau_cmd(0.12, -0.08, 0.05);

  SimBoardStorage storage;
  sim_link::ErrorText error;
  Board* board = make_sim_board(spec_for(server).c_str(), 1000, true, storage, error);
  ASSERT_NE(board, nullptr) << error.c_str();
  std::array<wire::SensorFrame, kCycles> seen{};
  IoResult opened = IoResult::kError;
  std::thread firmware([&] {
    opened = board->open();
    if (opened != IoResult::kOk) {
      return;
    }
    for (int k = 0; k < kCycles; ++k) {
      wire::SensorFrame s;
      if (board->read(s) != IoResult::kOk) {
        return;
      }
      seen[static_cast<std::size_t>(k)] = s;
      wire::CommandFrame c;
      c.mode = wire::CommandMode::kTorque;
      c.n_joints = 3;
      c.amp_enable_mask = 0b111;
      for (int j = 0; j < 3; ++j) {
        c.tau_uNm[static_cast<std::size_t>(j)] = static_cast<std::int32_t>(tau_cmd[j] * kMicro);
      }
      static_cast<void>(board->write(c));
    }
    board->close();
  });
  card.set_joint_angles(q_ink);
  card.set_switches(true, true);
  link::StepInputs in;
  ASSERT_EQ(link::accept_firmware(card, server, in, kWait), link::StepResult::kEndOfCycle);
  for (int k = 0; k < kCycles; ++k) {
    const bool docked = k < 2;  // two cycles in the inkwell, then out at q_out
    card.set_joint_angles(docked ? q_ink : q_out);
    card.set_switches(true, docked);
    in.t_sim_ns = static_cast<std::uint64_t>(k) * kPeriod_ns;
    in.sim_step = static_cast<std::uint32_t>(k);
    ASSERT_EQ(link::serve_step(card, server, in, kWait), link::StepResult::kEndOfCycle) << k;
    if (k == kCycles - 1) {
      // Out of the inkwell, calibrated, amps enabled: the DACs carry the command.
      const Eigen::Vector3d tau = card.joint_torques_Nm();
      EXPECT_TRUE(card.amps_on());
      EXPECT_LT((tau - tau_cmd).cwiseAbs().maxCoeff(), kTorqueTol_Nm) << tau.transpose();
    }
  }
  // close(): one more exchange, in which the board zeroes the DACs and drops the amplifiers.
  in.sim_step = kCycles;
  ASSERT_EQ(link::serve_step(card, server, in, kWait), link::StepResult::kEndOfCycle);
  EXPECT_FALSE(card.amps_on());
  firmware.join();
  ASSERT_EQ(opened, IoResult::kOk) << board->last_error();
  for (int j = 0; j < 3; ++j) {
    const double q = seen[kCycles - 1].q_urad[static_cast<std::size_t>(j)] / kMicro;
    EXPECT_NEAR(q, q_out[j], kAngleTol_rad) << "joint " << j;
  }
  EXPECT_NE(seen[0].din & wire::kDinInkwellClosed, 0U);
  EXPECT_EQ(seen[kCycles - 1].din & wire::kDinInkwellClosed, 0U);
  EXPECT_NE(seen[kCycles - 1].din & wire::kDinDeadmanHeld, 0U);
  EXPECT_NE(seen[kCycles - 1].board_status & wire::kBoardStatusLockstep, 0U);
  // Lockstep: the board's clock is the snapshot's simulated time.
  EXPECT_EQ(seen[kCycles - 1].t_ns, (kCycles - 1) * kPeriod_ns);
}

TEST(PhantomSimLinkPort, ADroppedSnapshotIsALostSample) {
  twins::phantom::PhantomCardEmulator card;
  link::SimLinkServer server;
  SimBoardStorage storage;
  sim_link::ErrorText error;
  Board* board = make_sim_board(spec_for(server).c_str(), 1000, true, storage, error);
  ASSERT_NE(board, nullptr);
  IoResult first = IoResult::kError;
  IoResult second = IoResult::kOk;
  std::thread firmware([&] {
    if (board->open() != IoResult::kOk) return;
    wire::SensorFrame s;
    first = board->read(s);
    static_cast<void>(board->write(wire::CommandFrame{}));
    second = board->read(s);  // the dropped one
    board->close();
  });
  link::StepInputs in;
  ASSERT_EQ(link::accept_firmware(card, server, in, kWait), link::StepResult::kEndOfCycle);
  ASSERT_EQ(link::serve_step(card, server, in, kWait), link::StepResult::kEndOfCycle);
  in.inject = wire::kInjectDropped;
  ASSERT_TRUE(server.send_snapshot(link::make_snapshot(card, in, true)));
  in.inject = 0;
  ASSERT_EQ(link::serve_step(card, server, in, kWait), link::StepResult::kEndOfCycle);  // close()
  firmware.join();
  EXPECT_EQ(first, IoResult::kOk);
  EXPECT_EQ(second, IoResult::kTimeout);
}

TEST(PhantomSimLinkPort, CardIgnoresWritesToReadOnlyRegisters) {
  twins::phantom::PhantomCardEmulator card;
  wire::PortWriteFrame w;
  ASSERT_TRUE(wire::port_write_push(w, offset(Reg::kId), 0x1111));
  ASSERT_TRUE(wire::port_write_push(w, offset(Reg::kStatus), 0xFFFF));
  ASSERT_TRUE(wire::port_write_push(w, enc_lo(0), 0x2222));
  ASSERT_TRUE(wire::port_write_push(w, dac(1), 0x9000));
  EXPECT_EQ(link::apply_writes(card, w), 3U);
  EXPECT_EQ(card.window()[offset(Reg::kId) / 2U], kCardId);
  EXPECT_EQ(card.window()[dac(1) / 2U], 0x9000);
}

TEST(PhantomSimLinkPort, BadSpecsGiveOneLineErrors) {
  SimBoardStorage storage;
  for (const char* spec : {"phantom:sim@", "phantom:sim@127.0.0.1", "phantom:sim@1.2.3:99999",
                           "phantom:card@0x300", "trc:sim@127.0.0.1:5000",
                           "phantom:sim@127.0.0.1:9,warm=1000", "phantom:sim@127.0.0.1:9,warm=",
                           "phantom:sim@127.0.0.1:9,warm=5x", "phantom:sim@127.0.0.1:9,limiting=2",
                           "phantom:sim@127.0.0.1:9,fast=1",
                           "phantom:sim@127.0.0.1:9,warm=1,limiting=1,warm=2"}) {
    sim_link::ErrorText error;
    EXPECT_EQ(make_sim_board(spec, 1000, true, storage, error), nullptr) << spec;
    const std::string text = error.c_str();
    EXPECT_FALSE(text.empty()) << spec;
    EXPECT_EQ(text.find('\n'), std::string::npos) << spec;
  }
}

TEST(PhantomSimLinkPort, OptionsSetTheThermalEstimate) {
  SimBoardStorage storage;
  sim_link::ErrorText error;
  ASSERT_NE(make_sim_board("phantom:sim@127.0.0.1:9,warm=650,limiting=0", 1000, true, storage,
                           error),
            nullptr)
      << error.c_str();
  EXPECT_NEAR(storage.board->config().thermal_theta0.to_double(), 0.65, 1e-8);
  EXPECT_FALSE(storage.board->config().thermal_limiting);
  ASSERT_NE(make_sim_board("phantom:sim@127.0.0.1:9", 1000, true, storage, error), nullptr);
  EXPECT_EQ(storage.board->config().thermal_theta0.raw, 0);
  EXPECT_TRUE(storage.board->config().thermal_limiting);
}

TEST(PhantomSimLinkPort, OpenWithoutASimBoardFailsWithinItsWait) {
  SimBoardStorage storage;
  sim_link::ErrorText error;
  // A port nobody serves (the kernel refuses the datagram or nothing answers).
  Board* board = make_sim_board("phantom:sim@127.0.0.1:9", 1000, true, storage, error);
  ASSERT_NE(board, nullptr) << error.c_str();
  EXPECT_NE(board->open(), IoResult::kOk);
  EXPECT_NE(std::string(board->last_error()).find("phantom: sim link"), std::string::npos);
}

}  // namespace
}  // namespace haptos::boards::phantom
