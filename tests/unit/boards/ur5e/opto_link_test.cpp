// Ur5eBoard's OptoForce link (boards/ur5e opto_link.hpp) against a scripted DAQ on loopback UDP:
// the config command it sends (500 Hz, sensor filter off, no tare), the reply it needs, the
// offset from the first 100 frames at a fixed pose, a later frame's wrench (one count: 0.1 N,
// 1 mN·m, seed 002 Table 5.2's sensitivity), overload at the nominal-capacity count, and a link
// that goes quiet turning into kFault.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <string>
#include <thread>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/boards/ur5e/opto_link.hpp"

namespace haptos::boards::ur5e {
namespace {

namespace ft = boards::ft;
namespace sl = boards::sim_link;

constexpr std::uint32_t kLoopback = 0x7F000001U;
constexpr std::uint64_t kWait_ns = 2'000'000'000ULL;
const std::array<std::int32_t, 6> kPose_urad = {0, -1900000, 1400000, -1070000, -785000, 0};

struct FakeDaq {
  sl::UdpSocket socket{};
  ft::OptoConfigCommand received{};
  bool got_config = false;
  std::uint16_t counter = 0;

  FakeDaq() {
    sl::UdpAddress a{};
    sl::ErrorText e{};
    EXPECT_TRUE(sl::parse_udp_url("udp://127.0.0.1:0", true, a, e));
    EXPECT_EQ(sl::udp_bind(socket, a), sl::UdpResult::kOk);
  }
  ~FakeDaq() { sl::udp_close(socket); }

  // Answers one config command (in a thread while the link waits for the reply).
  void answer(std::uint8_t err) {
    std::array<std::uint8_t, 64> buf{};
    std::size_t n = 0;
    if (sl::udp_recv(socket, buf.data(), buf.size(), kWait_ns, n) == sl::UdpResult::kOk) {
      got_config = ft::decode_opto_config(buf.data(), n, received);
      std::array<std::uint8_t, ft::kOptoReply_B> reply{};
      ft::encode_opto_reply(err, reply);
      static_cast<void>(sl::udp_send(socket, reply.data(), reply.size()));
    }
  }
  void send(const std::array<std::int16_t, ft::kOptoAxes>& counts, std::uint16_t status = 0) {
    ft::OptoFrame f;
    f.counter = counter++;
    f.status = status;
    f.counts = counts;
    std::array<std::uint8_t, ft::kOptoFrame_B> bytes{};
    ft::encode_opto_frame(f, bytes);
    ASSERT_EQ(sl::udp_send(socket, bytes.data(), bytes.size()), sl::UdpResult::kOk);
  }
};

bool open_link(OptoLink& link, FakeDaq& daq, std::uint8_t err, std::string& error) {
  std::thread t([&] { daq.answer(err); });
  char text[160] = {};
  const bool ok = opto_link_open(link, kLoopback, daq.socket.local.port, text, sizeof text);
  t.join();
  error = text;
  return ok;
}

TEST(OptoLink, SendsTheConfigAndReadsTheWrenchAfterTheOffset) {
  FakeDaq daq;
  auto link = std::make_unique<OptoLink>();
  std::string error;
  ASSERT_TRUE(open_link(*link, daq, 0, error)) << error;
  ASSERT_TRUE(daq.got_config);
  EXPECT_EQ(daq.received.speed, ft::opto_speed_code(kOptoRate_Hz));
  EXPECT_EQ(daq.received.filter, kOptoFilterOff);
  EXPECT_EQ(daq.received.zero, ft::kOptoZeroRemove);

  // The offset: 100 frames of a constant reading (whatever the load's weight adds at this pose).
  const std::array<std::int16_t, ft::kOptoAxes> rest = {12, -7, 30, 5, -4, 2};
  wire::SensorFrame out{};
  for (std::uint32_t i = 0; i < ft::kOptoBiasSamples; ++i) {
    daq.send(rest);
    opto_link_poll(*link, kPose_urad, out);
    EXPECT_EQ(out.ft_status, wire::FtStatus::kAbsent) << i;
  }
  // 10 N along x (100 counts), 0.05 N·m about z (50 counts) on top of the rest reading.
  std::array<std::int16_t, ft::kOptoAxes> push = rest;
  push[0] = static_cast<std::int16_t>(push[0] + 100);
  push[5] = static_cast<std::int16_t>(push[5] + 50);
  daq.send(push);
  opto_link_poll(*link, kPose_urad, out);
  EXPECT_EQ(out.ft_status, wire::FtStatus::kOk);
  // Exact in counts; the driver's gravity model at the same orientation cancels to 1 mN.
  EXPECT_NEAR(out.force_sensor_mN[0], 10000, 1);
  EXPECT_NEAR(out.force_sensor_mN[1], 0, 1);
  EXPECT_NEAR(out.torque_sensor_uNm[2], 50000, 1000);
  EXPECT_EQ(link->stats.frames, ft::kOptoBiasSamples + 1U);

  // A channel at its nominal capacity (2000 counts = 200 N): kSaturated.
  std::array<std::int16_t, ft::kOptoAxes> over = rest;
  over[2] = 2000;
  daq.send(over);
  opto_link_poll(*link, kPose_urad, out);
  EXPECT_EQ(out.ft_status, wire::FtStatus::kSaturated);

  // Quiet for more than kOptoStaleFrames packages: kFault.
  for (std::uint32_t i = 0; i <= kOptoStaleFrames; ++i) {
    opto_link_poll(*link, kPose_urad, out);
  }
  EXPECT_EQ(out.ft_status, wire::FtStatus::kFault);
  opto_link_close(*link);
}

TEST(OptoLink, ARefusedConfigIsOneLine) {
  FakeDaq daq;
  auto link = std::make_unique<OptoLink>();
  std::string error;
  EXPECT_FALSE(open_link(*link, daq, 1, error));
  EXPECT_EQ(error, "OptoForce link: the DAQ refused the config command (error 1)");
  EXPECT_FALSE(link->open);
}

}  // namespace
}  // namespace haptos::boards::ur5e
