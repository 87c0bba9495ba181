// UDP endpoints on the loopback: ephemeral bind, peer learning, receive timeouts, drains, and wire
// frames (one per datagram) including corrupted and oversized datagrams.
#include <gtest/gtest.h>
#include <time.h>

#include <array>
#include <string>
#include <vector>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/frame_codec.hpp"

namespace haptos::boards::sim_link {
namespace {

constexpr std::uint64_t kNsPerMs = 1'000'000;
// A loaded 2-core CI machine may wake a poll() late by a scheduling quantum or more; the bound
// says only that a timeout does not hang.
constexpr std::uint64_t kWakeSlack_ns = 500 * kNsPerMs;

std::uint64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

UdpAddress loopback(std::uint16_t port) {
  UdpAddress a{};
  ErrorText error{};
  const std::string text = "127.0.0.1:" + std::to_string(port);
  EXPECT_TRUE(parse_host_port(text.c_str(), true, a, error)) << error.c_str();
  return a;
}

struct Pair {
  UdpSocket server{};
  UdpSocket client{};
  Pair() {
    EXPECT_EQ(udp_bind(server, loopback(0)), UdpResult::kOk) << server.error.c_str();
    EXPECT_NE(server.local.port, 0) << "an ephemeral port was bound and read back";
    EXPECT_EQ(udp_connect(client, loopback(server.local.port)), UdpResult::kOk)
        << client.error.c_str();
  }
  ~Pair() {
    udp_close(server);
    udp_close(client);
  }
};

TEST(UdpSocket, ServerLearnsThePeerAndReplies) {
  Pair p;
  const std::array<std::uint8_t, 3> hello = {1, 2, 3};
  ASSERT_EQ(udp_send(p.client, hello.data(), hello.size()), UdpResult::kOk);
  std::array<std::uint8_t, 16> buf{};
  std::size_t n_B = 0;
  ASSERT_EQ(udp_recv(p.server, buf.data(), buf.size(), 100 * kNsPerMs, n_B), UdpResult::kOk);
  EXPECT_EQ(n_B, hello.size());
  EXPECT_EQ(buf[2], 3);
  EXPECT_TRUE(p.server.has_peer);
  EXPECT_EQ(p.server.peer_port, p.client.local.port);

  const std::array<std::uint8_t, 2> reply = {9, 8};
  ASSERT_EQ(udp_send(p.server, reply.data(), reply.size()), UdpResult::kOk);
  ASSERT_EQ(udp_recv(p.client, buf.data(), buf.size(), 100 * kNsPerMs, n_B), UdpResult::kOk);
  EXPECT_EQ(n_B, reply.size());
  EXPECT_EQ(buf[0], 9);
}

TEST(UdpSocket, ReceiveTimesOutAfterTheTimeout) {
  Pair p;
  constexpr std::uint64_t kTimeout_ns = 30 * kNsPerMs;
  std::array<std::uint8_t, 16> buf{};
  std::size_t n_B = 0;
  const std::uint64_t start_ns = now_ns();
  EXPECT_EQ(udp_recv(p.server, buf.data(), buf.size(), kTimeout_ns, n_B), UdpResult::kTimeout);
  const std::uint64_t waited_ns = now_ns() - start_ns;
  EXPECT_GE(waited_ns, kTimeout_ns);
  EXPECT_LT(waited_ns, kTimeout_ns + kWakeSlack_ns);
}

TEST(UdpSocket, ZeroTimeoutDoesNotWait) {
  Pair p;
  std::array<std::uint8_t, 16> buf{};
  std::size_t n_B = 0;
  const std::uint64_t start_ns = now_ns();
  EXPECT_EQ(udp_recv(p.server, buf.data(), buf.size(), 0, n_B), UdpResult::kTimeout);
  EXPECT_LT(now_ns() - start_ns, kWakeSlack_ns);
}

TEST(UdpSocket, SendWithoutPeerIsAnError) {
  UdpSocket server{};
  ASSERT_EQ(udp_bind(server, loopback(0)), UdpResult::kOk);
  const std::uint8_t byte = 0;
  EXPECT_EQ(udp_send(server, &byte, 1), UdpResult::kError);
  EXPECT_NE(std::string(server.error.c_str()).find("no peer yet"), std::string::npos);
  udp_close(server);
}

TEST(UdpSocket, BindingATakenPortNamesIt) {
  Pair p;
  UdpSocket second{};
  EXPECT_EQ(udp_bind(second, loopback(p.server.local.port)), UdpResult::kError);
  const std::string error = second.error.c_str();
  EXPECT_NE(error.find("udp bind 127.0.0.1:" + std::to_string(p.server.local.port)),
            std::string::npos)
      << error;
  EXPECT_EQ(second.fd, -1);
}

TEST(UdpSocket, DrainDiscardsEverythingQueued) {
  Pair p;
  constexpr std::size_t kQueued = 5;
  const std::uint8_t byte = 7;
  for (std::size_t i = 0; i < kQueued; ++i) {
    ASSERT_EQ(udp_send(p.client, &byte, 1), UdpResult::kOk);
  }
  EXPECT_EQ(udp_drain(p.server), kQueued);
  EXPECT_EQ(udp_drain(p.server), 0U);
}

TEST(UdpFrames, ControlFrameRoundTrip) {
  Pair p;
  wire::ControlFrame sent{};
  sent.seq = 42;
  sent.t_ns = 123456789;
  sent.command = wire::ControlCommand::kSelectTool;
  sent.tool_id = 3;
  ASSERT_EQ(send_frame(p.client, sent), UdpResult::kOk);
  wire::AnyFrame got{};
  const FrameRecv r = recv_any_frame(p.server, 100 * kNsPerMs, got);
  ASSERT_EQ(r.io, UdpResult::kOk);
  ASSERT_EQ(r.decode, wire::DecodeReason::kOk);
  EXPECT_EQ(r.n_B, wire::kFrameSize_B<wire::ControlFrame>);
  ASSERT_EQ(got.kind, wire::FrameKind::kControl);
  EXPECT_EQ(got.control, sent);
}

TEST(UdpFrames, EncoderRefusalIsNotSent) {
  Pair p;
  const wire::ControlFrame invalid{};  // command 0 is not a command
  EXPECT_EQ(send_frame(p.client, invalid), UdpResult::kError);
  EXPECT_EQ(udp_drain(p.server), 0U);
}

TEST(UdpFrames, CorruptedDatagramIsConsumedAndReported) {
  Pair p;
  wire::ControlFrame f{};
  f.command = wire::ControlCommand::kArm;
  std::array<std::uint8_t, wire::kFrameSize_B<wire::ControlFrame>> bytes{};
  ASSERT_EQ(wire::encode(f, bytes.data(), bytes.size()), bytes.size());
  bytes[20] ^= 0x01;  // one payload bit: the CRC-32C catches it (wire README, CRC)
  ASSERT_EQ(udp_send(p.client, bytes.data(), bytes.size()), UdpResult::kOk);
  wire::AnyFrame got{};
  const FrameRecv r = recv_any_frame(p.server, 100 * kNsPerMs, got);
  EXPECT_EQ(r.io, UdpResult::kOk);
  EXPECT_EQ(r.decode, wire::DecodeReason::kBadCrc);
  EXPECT_EQ(udp_drain(p.server), 0U) << "the bad datagram was consumed";
}

TEST(UdpFrames, OversizedDatagramIsTooLong) {
  Pair p;
  const std::vector<std::uint8_t> big(kRecvBuffer_B + 100, 0x48);
  ASSERT_EQ(udp_send(p.client, big.data(), big.size()), UdpResult::kOk);
  wire::AnyFrame got{};
  const FrameRecv r = recv_any_frame(p.server, 100 * kNsPerMs, got);
  EXPECT_EQ(r.io, UdpResult::kOk);
  EXPECT_EQ(r.n_B, big.size()) << "the real size, not the buffer's";
  EXPECT_EQ(r.decode, wire::DecodeReason::kTooLong);
}

}  // namespace
}  // namespace haptos::boards::sim_link
