// Ur5eBoard (boards/ur5e) against the emulated controller over loopback TCP: setup, lockstep
// cycles whose SensorFrames match the plant, torques reaching the plant, the controller's
// protective stop reaching the frame, refusals (IN_USE, too old) and the URScript upload.
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/boards/ur5e/ur5e_board.hpp"
#include "server_fixture.hpp"

namespace rt = haptos::sim::devices::rtde;
namespace ur = haptos::boards::ur5e;
namespace wire = haptos::wire;
using haptos::boards::IoResult;
using rt::testing::ServerThread;

namespace {

constexpr std::uint32_t kLoopback = 0x7F000001;

ur::Ur5eBoardConfig board_config(std::uint16_t port, bool lockstep) {
  ur::Ur5eBoardConfig c{};
  c.ipv4 = kLoopback;
  c.port = port;
  c.lockstep = lockstep;
  c.rate_Hz = 1000;
  return c;
}

// One firmware cycle: read, then a command with `tau` (torque mode when enable).
wire::SensorFrame cycle(ur::Ur5eBoard& board, const std::array<std::int32_t, 6>& tau_uNm,
                        bool enable) {
  wire::SensorFrame f{};
  EXPECT_EQ(board.read(f), IoResult::kOk) << board.last_error();
  wire::CommandFrame c{};
  c.n_joints = 6;
  c.mode = enable ? wire::CommandMode::kTorque : wire::CommandMode::kZeroTorque;
  c.amp_enable_mask = enable ? 0x3F : 0;
  for (std::size_t j = 0; j < 6; ++j) {
    c.tau_uNm[j] = tau_uNm[j];
  }
  EXPECT_EQ(board.write(c), IoResult::kOk) << board.last_error();
  return f;
}

TEST(RtdeInterop, LockstepFramesFollowThePlantPackageByPackage) {
  rt::ServerOptions options{.port = 0};
  options.lockstep = true;
  rt::ControllerOptions controller;
  ServerThread s(options, controller);
  ur::Ur5eBoard board(board_config(s.port(), true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  std::uint32_t last_seq = 0;
  wire::SensorFrame f{};
  // 0.2 s: the base turned by +2 N·m (the controller compensates gravity).
  for (int i = 0; i < 200; ++i) {
    f = cycle(board, {2'000'000, 0, 0, 0, 0, 0}, true);
    ASSERT_EQ(f.seq, last_seq + 1U) << "cycle " << i;  // lockstep: nothing missed
    last_seq = f.seq;
  }
  EXPECT_EQ(f.t_ns, 199'000'000U);
  EXPECT_EQ(board.stats().missed, 0U);
  EXPECT_EQ(board.stats().packages, 100U);
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kArmed);  // the program echoes our counter
  EXPECT_EQ((f.din >> wire::kDinAmpOkShift) & 0x3FU, 0x3FU);
  EXPECT_NE(f.din & wire::kDinDeadmanHeld, 0U);
  board.close();
  s.stop_and_join();
  const rt::Ur5eController& c = s.server().controller();
  // 2 N·m on the base's ≈ 1-3 kg·m² for 0.2 s: a few centiradians.
  EXPECT_GT(c.state.q_rad[0] - controller.q0_rad[0], 0.005);
  EXPECT_EQ(c.protective_stops, 0U);
  // One package per two firmware cycles and one input per package, in lockstep.
  EXPECT_EQ(s.server().stats().inputs_received, 101U);  // 100 + the zero input of close()
}

TEST(RtdeInterop, TheFramesQuantiseThePlantToOneMicroradian) {
  rt::ServerOptions options{.port = 0};
  options.lockstep = true;
  rt::ControllerOptions controller;
  controller.q0_rad = {0.3, -1.2, 1.1, -0.4, 0.9, -0.7};
  ServerThread s(options, controller);
  ur::Ur5eBoard board(board_config(s.port(), true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  const wire::SensorFrame f = cycle(board, {}, false);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(f.q_urad[j] * 1e-6, controller.q0_rad[j], 0.5e-6) << "joint " << j;
  }
}

TEST(RtdeInterop, AProtectiveStopReachesTheSensorFrame) {
  rt::ServerOptions options{.port = 0};
  options.lockstep = true;
  ServerThread s(options);
  ur::Ur5eBoard board(board_config(s.port(), true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  cycle(board, {}, false);
  cycle(board, {}, false);
  // 30 N·m in both sub-cycles of a package (the board sends their mean) > the wrist's 28 N·m.
  cycle(board, {0, 0, 0, 0, 30'000'000, 0}, true);
  cycle(board, {0, 0, 0, 0, 30'000'000, 0}, true);
  wire::SensorFrame f{};
  for (int i = 0; i < 4; ++i) {
    f = cycle(board, {}, false);
  }
  EXPECT_NE(f.board_status & wire::kBoardFaultProtectiveStop, 0U);
  EXPECT_EQ((f.din >> wire::kDinAmpOkShift) & 0x3FU, 0U);
}

// Real time: the firmware goes quiet (reads, never writes) and the program's RTDE watchdog stops
// the arm within its 20 ms; the board reports the protective stop and the missing echo.
TEST(RtdeInterop, AQuietFirmwareTripsTheWatchdogInRealTime) {
  ServerThread s(rt::ServerOptions{.port = 0});
  ur::Ur5eBoard board(board_config(s.port(), false));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  // Twenty answered cycles. On a loaded machine a read may time out (3 ms, real time); it answers
  // nothing and leaves the sub-cycle as it was, so go on until the last frame was a package's
  // second sub-cycle (even seq): the reads below must each wait for a package.
  wire::SensorFrame w{};
  int answered = 0;
  constexpr int kMaxWarmupReads = 200;
  for (int i = 0; i < kMaxWarmupReads && (answered < 20 || w.seq % 2U != 0U); ++i) {
    if (board.read(w) == IoResult::kOk) {
      ++answered;
    }
    wire::CommandFrame c{};
    c.n_joints = 6;
    c.mode = wire::CommandMode::kTorque;
    c.amp_enable_mask = 0x3F;
    ASSERT_EQ(board.write(c), IoResult::kOk) << board.last_error();
  }
  ASSERT_GE(answered, 20);
  ASSERT_EQ(w.seq % 2U, 0U);
  wire::SensorFrame f{};
  int packages = 0;
  for (; packages < 100 && (f.board_status & wire::kBoardFaultProtectiveStop) == 0U; ++packages) {
    static_cast<void>(board.read(f));  // a late package is a timeout here, not an error
  }
  EXPECT_NE(f.board_status & wire::kBoardFaultProtectiveStop, 0U);
  // 10 quiet cycles + the one that notices, on a loaded machine a few more.
  EXPECT_LT(packages, 100);
  board.close();
  s.stop_and_join();
  EXPECT_NE(s.server().controller().stop_reason.find("RTDE watchdog"), std::string::npos);
}

TEST(RtdeInterop, ASecondBoardIsRefusedWithInUse) {
  ServerThread s(rt::ServerOptions{.port = 0});
  ur::Ur5eBoard first(board_config(s.port(), false));
  ASSERT_EQ(first.open(), IoResult::kOk) << first.last_error();
  ur::Ur5eBoard second(board_config(s.port(), false));
  EXPECT_EQ(second.open(), IoResult::kError);
  EXPECT_STREQ(second.last_error(),
               "ur5e board: input variable 'input_double_register_24' is IN_USE (another RTDE "
               "client or a fieldbus owns it; try base=N)");
}

TEST(RtdeInterop, AnOldControllerIsRefused) {
  rt::ControllerOptions controller;
  controller.version = {5, 21, 3, 0};
  ServerThread s(rt::ServerOptions{.port = 0}, controller);
  ur::Ur5eBoard board(board_config(s.port(), false));
  EXPECT_EQ(board.open(), IoResult::kError);
  EXPECT_NE(std::string(board.last_error()).find("5.21.3.0 is too old"), std::string::npos);
}

TEST(RtdeInterop, TheUploadedProgramStartsTheTorqueLoop) {
  rt::ServerOptions options{.port = 0};
  options.primary_port = 0;
  options.lockstep = true;
  rt::ControllerOptions controller;
  controller.program_playing = false;
  // Ask the OS for a free script port by binding one first.
  options.primary_port = [] {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
  }();
  ServerThread s(options, controller);
  ur::Ur5eBoardConfig config = board_config(s.port(), true);
  config.upload_port = s.server().primary_port();
  ur::Ur5eBoard board(config);
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  wire::SensorFrame f{};
  for (int i = 0; i < 40; ++i) {
    f = cycle(board, {}, true);
  }
  EXPECT_EQ(f.watchdog, wire::BoardWatchdog::kArmed);
  board.close();
  s.stop_and_join();
  EXPECT_EQ(s.server().stats().scripts_received, 1U);
  EXPECT_EQ(s.server().controller().runtime_state, ur::RuntimeState::kPlaying);
}

}  // namespace
