// NetFtClient against a UDP socket on loopback playing the Net F/T box.
#include "haptos/boards/ft/netft_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace haptos::boards::ft {
namespace {

TEST(NetFtRequest, BytesAreBigEndianWithHeader) {
  const auto r = rdt_request(kRdtCmdSetBias, 0x01020304U);
  const std::array<std::uint8_t, kRdtRequest_B> expected = {0x12, 0x34, 0x00, 0x42,
                                                            0x01, 0x02, 0x03, 0x04};
  EXPECT_EQ(r, expected);
}

struct FakeBox {
  int fd = -1;
  std::uint16_t port = 0;
  sockaddr_in client{};

  FakeBox() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
    port = ntohs(a.sin_port);
  }
  ~FakeBox() { ::close(fd); }

  std::array<std::uint8_t, kRdtRequest_B> receive() {
    std::array<std::uint8_t, kRdtRequest_B> b{};
    pollfd p{fd, POLLIN, 0};
    EXPECT_EQ(::poll(&p, 1, 2000), 1);
    socklen_t len = sizeof client;
    EXPECT_EQ(::recvfrom(fd, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&client), &len),
              static_cast<ssize_t>(kRdtRequest_B));
    return b;
  }
  void send_record(std::uint32_t seq) {
    RdtRecord r{};
    r.rdt_sequence = seq;
    std::array<std::uint8_t, kRdtRecord_B> b{};
    encode_rdt(r, b);
    ::sendto(fd, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&client), sizeof client);
  }
};

TEST(NetFtClient, StreamsBiasesStopsAndKeepsTheNewestRecord) {
  FakeBox box;
  NetFtClient client;
  ASSERT_TRUE(client.open("127.0.0.1", box.port)) << client.last_error();
  ASSERT_TRUE(client.start_streaming());
  EXPECT_EQ(box.receive(), rdt_request(kRdtCmdStartRealtime, 0));
  std::array<std::uint8_t, kRdtRecord_B> bytes{};
  EXPECT_FALSE(client.poll_newest(bytes)) << "nothing sent yet: must not block or invent data";
  for (std::uint32_t s = 1; s <= 3; ++s) {
    box.send_record(s);
  }
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  ::sendto(box.fd, junk, sizeof junk, 0, reinterpret_cast<sockaddr*>(&box.client),
           sizeof box.client);
  ::usleep(50000);  // loopback delivery
  ASSERT_TRUE(client.poll_newest(bytes));
  RdtRecord r{};
  ASSERT_TRUE(decode_rdt(bytes.data(), bytes.size(), r));
  EXPECT_EQ(r.rdt_sequence, 3U) << "the newest of the three records";
  ASSERT_TRUE(client.bias());
  EXPECT_EQ(box.receive(), rdt_request(kRdtCmdSetBias, 0));
  ASSERT_TRUE(client.stop());
  EXPECT_EQ(box.receive(), rdt_request(kRdtCmdStop, 0));
}

TEST(NetFtClient, BadAddressIsAOneLineError) {
  NetFtClient client;
  EXPECT_FALSE(client.open("192.168.1"));
  EXPECT_EQ(client.last_error(), "netft: bad IPv4 address '192.168.1'");
  EXPECT_FALSE(client.start_streaming());
}

}  // namespace
}  // namespace haptos::boards::ft
