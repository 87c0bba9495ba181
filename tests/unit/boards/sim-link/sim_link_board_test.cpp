// The generic sim-link board against a fake simulator socket: the safe command on open and
// close, one CommandFrame per SensorFrame, lockstep blocking vs real-time newest-frame reads, and
// foreign or broken datagrams on the link.
#include <gtest/gtest.h>

#include <string>

#include "haptos/boards/sim_link/sim_link_board.hpp"
#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/control_frame.hpp"

namespace haptos::boards::sim_link {
namespace {

constexpr std::uint64_t kWait_ns = 1'000'000'000ULL;  // the fake sim waits at most 1 s per frame
constexpr std::uint8_t kPumaJoints = 6;

struct FakeSim {
  UdpSocket sock{};
  FakeSim() {
    UdpAddress any{};
    ErrorText error{};
    EXPECT_TRUE(parse_host_port("127.0.0.1:0", true, any, error));
    EXPECT_EQ(udp_bind(sock, any), UdpResult::kOk) << sock.error.c_str();
  }
  ~FakeSim() { udp_close(sock); }

  SimLinkBoardConfig config(bool lockstep) const {
    SimLinkBoardConfig c{};
    ErrorText error{};
    const std::string text = "127.0.0.1:" + std::to_string(sock.local.port);
    EXPECT_TRUE(parse_host_port(text.c_str(), false, c.sim, error));
    c.lockstep = lockstep;
    c.n_joints = kPumaJoints;
    return c;
  }

  wire::CommandFrame expect_command() {
    wire::AnyFrame any{};
    const FrameRecv r = recv_any_frame(sock, kWait_ns, any);
    EXPECT_EQ(r.io, UdpResult::kOk);
    EXPECT_EQ(r.decode, wire::DecodeReason::kOk);
    EXPECT_EQ(any.kind, wire::FrameKind::kCommand);
    return any.command;
  }

  void send_sensor(std::uint32_t seq, std::uint64_t t_sim_ns) {
    wire::SensorFrame s{};
    s.seq = seq;
    s.t_ns = t_sim_ns;
    s.t_sim_ns = t_sim_ns;
    s.sim_step = seq;
    s.board_status = wire::kBoardStatusLockstep;
    ASSERT_EQ(send_frame(sock, s), UdpResult::kOk);
  }
};

void expect_safe(const wire::CommandFrame& c) {
  EXPECT_EQ(c.mode, wire::CommandMode::kZeroTorque);
  EXPECT_EQ(c.amp_enable_mask, 0);
  EXPECT_EQ(c.brake_release_mask, 0);
  EXPECT_EQ(c.n_joints, kPumaJoints);
  for (const std::int32_t tau : c.tau_uNm) {
    EXPECT_EQ(tau, 0);
  }
}

TEST(SimLinkBoard, LockstepExchange) {
  FakeSim sim;
  SimLinkBoard board(sim.config(true));
  ASSERT_EQ(board.open(), IoResult::kOk) << board.last_error();
  EXPECT_TRUE(board.lockstep());

  const wire::CommandFrame hello = sim.expect_command();
  EXPECT_EQ(hello.seq, 0U);
  EXPECT_EQ(hello.sensor_seq, 0U);
  expect_safe(hello);

  sim.send_sensor(1, 1'000'000);
  wire::SensorFrame s{};
  ASSERT_EQ(board.read(s), IoResult::kOk);
  EXPECT_EQ(s.seq, 1U);
  EXPECT_EQ(board.now_ns(), 1'000'000U) << "lockstep clock is the simulated time";

  wire::CommandFrame cmd{};
  cmd.seq = 1;
  cmd.sensor_seq = s.seq;
  cmd.n_joints = kPumaJoints;
  ASSERT_EQ(board.write(cmd), IoResult::kOk);
  EXPECT_EQ(sim.expect_command(), cmd);

  board.close();
  const wire::CommandFrame last = sim.expect_command();
  EXPECT_EQ(last.seq, 2U) << "continues the firmware's command numbering";
  EXPECT_EQ(last.sensor_seq, 1U);
  expect_safe(last);
  EXPECT_EQ(board.read(s), IoResult::kClosed);
  board.close();  // twice is safe
  EXPECT_EQ(udp_drain(sim.sock), 0U) << "the second close sent nothing";
}

TEST(SimLinkBoard, LockstepSkipsForeignDatagrams) {
  FakeSim sim;
  SimLinkBoard board(sim.config(true));
  ASSERT_EQ(board.open(), IoResult::kOk);
  sim.expect_command();
  wire::ControlFrame control{};
  control.command = wire::ControlCommand::kArm;
  ASSERT_EQ(send_frame(sim.sock, control), UdpResult::kOk);
  const std::uint8_t garbage[3] = {1, 2, 3};
  ASSERT_EQ(udp_send(sim.sock, garbage, sizeof(garbage)), UdpResult::kOk);
  sim.send_sensor(7, 7'000'000);
  wire::SensorFrame s{};
  ASSERT_EQ(board.read(s), IoResult::kOk);
  EXPECT_EQ(s.seq, 7U);
  EXPECT_EQ(board.rejected_frames(), 2U);
}

TEST(SimLinkBoard, RealTimeTakesTheNewestFrame) {
  FakeSim sim;
  SimLinkBoard board(sim.config(false));
  ASSERT_EQ(board.open(), IoResult::kOk);
  sim.expect_command();
  wire::SensorFrame s{};
  s.seq = 99;
  EXPECT_EQ(board.read(s), IoResult::kTimeout) << "nothing queued: no wait in real time";
  EXPECT_EQ(s.seq, 99U) << "kTimeout leaves the frame as it was";
  for (std::uint32_t seq = 1; seq <= 3; ++seq) {
    sim.send_sensor(seq, seq * 1000);
  }
  ASSERT_EQ(board.read(s), IoResult::kOk);
  EXPECT_EQ(s.seq, 3U);
  EXPECT_EQ(board.skipped_frames(), 2U);
}

TEST(SimLinkBoard, TooManyJointsIsAnError) {
  FakeSim sim;
  SimLinkBoardConfig config = sim.config(true);
  config.n_joints = wire::kWireMaxJoints + 1;
  SimLinkBoard board(config);
  EXPECT_EQ(board.open(), IoResult::kError);
  EXPECT_NE(std::string(board.last_error()).find("joints"), std::string::npos);
}

}  // namespace
}  // namespace haptos::boards::sim_link
