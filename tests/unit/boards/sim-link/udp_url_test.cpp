// udp://HOST:PORT and HOST:PORT parsing: accepted forms and the one-line error for each kind of
// bad input (the flags of haptos-fw, haptos-simboard and haptos-record use these).
#include <gtest/gtest.h>

#include <string>

#include "haptos/boards/sim_link/udp.hpp"

namespace haptos::boards::sim_link {
namespace {

struct Parsed {
  bool ok = false;
  UdpAddress address{};
  std::string error;
};

Parsed url(const char* text, bool allow_zero = false) {
  Parsed p;
  ErrorText error{};
  p.ok = parse_udp_url(text, allow_zero, p.address, error);
  p.error = error.c_str();
  return p;
}

TEST(UdpUrl, DottedQuadAndPort) {
  const Parsed p = url("udp://127.0.0.1:47100");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.address.ipv4, 0x7F000001U);
  EXPECT_EQ(p.address.port, 47100);
  EXPECT_STREQ(p.address.host.data(), "127.0.0.1");
}

TEST(UdpUrl, LocalhostIsLoopback) {
  const Parsed p = url("udp://localhost:9");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.address.ipv4, 0x7F000001U);
}

TEST(UdpUrl, ExtremesOfTheRanges) {
  const Parsed p = url("udp://255.255.255.255:65535");
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(p.address.ipv4, 0xFFFFFFFFU);
  EXPECT_EQ(p.address.port, 65535);
  EXPECT_TRUE(url("udp://0.0.0.0:0", true).ok);
}

TEST(UdpUrl, EachBadInputHasItsMessage) {
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"tcp://127.0.0.1:5", "expected udp://HOST:PORT, got 'tcp://127.0.0.1:5'"},
      {"udp://127.0.0.1", "missing ':PORT' in 'udp://127.0.0.1'"},
      {"udp://:5", "missing host before ':PORT' in 'udp://:5'"},
      {"udp://1.2.3:5", "host is not an IPv4 address (a.b.c.d or localhost) in 'udp://1.2.3:5'"},
      {"udp://1.2.3.4.5:5", "host is not an IPv4 address"},
      {"udp://256.0.0.1:5", "host is not an IPv4 address"},
      {"udp://example.org:5", "host is not an IPv4 address"},
      {"udp://127.0.0.1:65536", "port is not a number 0..65535 in 'udp://127.0.0.1:65536'"},
      {"udp://127.0.0.1:12a", "port is not a number 0..65535"},
      {"udp://127.0.0.1:", "port is not a number 0..65535"},
      {"udp://127.0.0.1:0", "port 0 is not allowed here in 'udp://127.0.0.1:0'"},
      {"udp://", "empty address"},
  };
  for (const Case& c : cases) {
    const Parsed p = url(c.text);
    EXPECT_FALSE(p.ok) << c.text;
    EXPECT_NE(p.error.find(c.message), std::string::npos) << c.text << " -> " << p.error;
    EXPECT_EQ(p.error.find('\n'), std::string::npos) << "one line: " << p.error;
  }
}

TEST(UdpUrl, FailureLeavesTheOutputUntouched) {
  UdpAddress address{};
  address.port = 1234;
  ErrorText error{};
  EXPECT_FALSE(parse_udp_url("udp://1.2.3.4:99999", false, address, error));
  EXPECT_EQ(address.port, 1234);
}

TEST(HostPort, BoardSpecForm) {
  UdpAddress address{};
  ErrorText error{};
  ASSERT_TRUE(parse_host_port("10.0.0.2:47100", false, address, error)) << error.c_str();
  EXPECT_EQ(address.ipv4, 0x0A000002U);
  EXPECT_EQ(address.port, 47100);
  EXPECT_FALSE(parse_host_port("10.0.0.2", false, address, error));
  EXPECT_STREQ(error.c_str(), "missing ':PORT' in '10.0.0.2'");
  EXPECT_FALSE(parse_host_port(nullptr, false, address, error));
}

TEST(HostPort, OverlongHostIsRejected) {
  const std::string host(kHostMax_chars + 1, '1');
  UdpAddress address{};
  ErrorText error{};
  EXPECT_FALSE(parse_host_port((host + ":5").c_str(), false, address, error));
  EXPECT_NE(std::string(error.c_str()).find("host too long"), std::string::npos);
}

}  // namespace
}  // namespace haptos::boards::sim_link
