// The emulated controller's RTDE server against ../shared/ref/rtde.md, byte by byte, from a raw
// TCP client: version negotiation (§3.1), controller version (§3.2), output setup with
// NOT_FOUND and the frequency rule (§3.4, §5), input setup with distinct ids, NOT_FOUND and
// IN_USE between connections (§3.5), start/pause (§3.6), data packages (§3.7), errors as text
// messages, a bad size closing the connection, and a client that stops reading (§1).
#include <gtest/gtest.h>

#include <chrono>

#include "server_fixture.hpp"

namespace rt = haptos::sim::devices::rtde;
using rt::testing::ascii;
using rt::testing::Bytes;
using rt::testing::cat;
using rt::testing::f64;
using rt::testing::i32;
using rt::testing::RawClient;
using rt::testing::ServerThread;

namespace {

Bytes pkg(char type, const Bytes& payload) {
  Bytes b{static_cast<std::uint8_t>((payload.size() + 3) >> 8),
          static_cast<std::uint8_t>((payload.size() + 3) & 0xFF), static_cast<std::uint8_t>(type)};
  return cat(b, payload);
}

// V(2) then O(f, names) then the O reply.
Bytes setup_outputs(RawClient& c, double f_Hz, const std::string& names) {
  c.send(pkg('V', {0, 2}));
  EXPECT_EQ(c.receive_type('V'), (Bytes{0, 4, 'V', 1}));
  c.send_package('O', cat(f64(f_Hz), ascii(names)));
  return c.receive_type('O');
}

TEST(RtdeConformance, NegotiatesVersionTwoAndRefusesThree) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  c.send({0, 5, 'V', 0, 3});
  EXPECT_EQ(c.receive(), (Bytes{0, 4, 'V', 0}));
  c.send({0, 5, 'V', 0, 2});  // rtde.md §3.1 [VERIFIED] bytes of the Python client
  EXPECT_EQ(c.receive(), (Bytes{0, 4, 'V', 1}));
}

TEST(RtdeConformance, ReportsTheControllerVersionInNineteenBytes) {
  rt::ControllerOptions options;
  options.version = {5, 23, 1, 4321};
  ServerThread s(rt::ServerOptions{.port = 0}, options);
  RawClient c(s.port());
  c.send({0, 3, 'v'});
  EXPECT_EQ(c.receive(), (Bytes{0, 19, 'v', 0, 0, 0, 5, 0, 0, 0, 23, 0, 0, 0, 1, 0, 0, 0x10, 0xE1}));
}

TEST(RtdeConformance, OutputSetupAnswersTypesAndNotFoundInOrder) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  // ur_rtde's trailing comma is tolerated (rtde.md §3.4).
  EXPECT_EQ(setup_outputs(c, 125.0, "timestamp,actual_q,no_such_thing,robot_mode,"),
            pkg('O', cat({1}, ascii("DOUBLE,VECTOR6D,NOT_FOUND,INT32"))));
  // The recipe is invalid: start is refused (0) with an ERROR text message.
  c.send({0, 3, 'S'});
  EXPECT_EQ(c.receive_type('S'), (Bytes{0, 4, 'S', 0}));
}

TEST(RtdeConformance, RejectsAnUnsupportedFrequencyWithNotFoundAndAnError) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  c.send(pkg('V', {0, 2}));
  ASSERT_EQ(c.receive(), (Bytes{0, 4, 'V', 1}));
  c.send_package('O', cat(f64(1000.0), ascii("timestamp,actual_q")));
  const Bytes text = c.receive();
  ASSERT_GE(text.size(), 4U);
  EXPECT_EQ(text[2], 'M');
  EXPECT_EQ(text.back(), 1U);  // level ERROR
  EXPECT_EQ(c.receive(), pkg('O', cat({1}, ascii("NOT_FOUND,NOT_FOUND"))));
}

TEST(RtdeConformance, StartStreamsSixtyBytePackagesAtTheRequestedRate) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  ASSERT_EQ(setup_outputs(c, 125.0, "timestamp,actual_q"),
            pkg('O', cat({1}, ascii("DOUBLE,VECTOR6D"))));
  c.send({0, 3, 'S'});
  EXPECT_EQ(c.receive(), (Bytes{0, 4, 'S', 1}));  // the reply before the first data package
  std::vector<double> t;
  for (int i = 0; i < 6; ++i) {
    const Bytes d = c.receive();
    ASSERT_EQ(d.size(), 60U);
    EXPECT_EQ((Bytes{d[0], d[1], d[2], d[3]}), (Bytes{0x00, 0x3C, 'U', 0x01}));
    std::uint64_t u = 0;
    for (int k = 0; k < 8; ++k) {
      u = (u << 8) | d[4 + static_cast<std::size_t>(k)];
    }
    double v = 0.0;
    std::memcpy(&v, &u, sizeof v);
    t.push_back(v);
  }
  // 125 Hz = every floor(500 / 125) = 4th cycle of 2 ms (rtde.md §5), on the controller's clock.
  for (std::size_t i = 1; i < t.size(); ++i) {
    EXPECT_NEAR(t[i] - t[i - 1], 0.008, 1e-9);
  }
  EXPECT_GT(t[0], 40.0);  // URCL's booted check (rtde.md §3.6)
  c.send({0, 3, 'P'});
  EXPECT_EQ(c.receive_type('P'), (Bytes{0, 4, 'P', 1}));
}

TEST(RtdeConformance, InputRecipesGetDistinctIdsAndInvalidOnesIdZero) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient a(s.port());
  a.send(pkg('V', {0, 2}));
  ASSERT_EQ(a.receive(), (Bytes{0, 4, 'V', 1}));
  a.send_package('I', ascii("input_double_register_24,input_double_register_25"));
  EXPECT_EQ(a.receive(), pkg('I', cat({1}, ascii("DOUBLE,DOUBLE"))));
  a.send_package('I', ascii("input_int_register_24"));
  EXPECT_EQ(a.receive(), pkg('I', cat({2}, ascii("INT32"))));
  // Overlap within one connection is allowed (ur_rtde reuses registers, rtde.md §3.5).
  a.send_package('I', ascii("input_int_register_24,input_double_register_26"));
  EXPECT_EQ(a.receive(), pkg('I', cat({3}, ascii("INT32,DOUBLE"))));
  a.send_package('I', ascii("input_int_register_48,no_input"));
  EXPECT_EQ(a.receive(), pkg('I', cat({0}, ascii("NOT_FOUND,NOT_FOUND"))));

  // A second connection asking for a register the first owns: IN_USE, recipe id 0.
  RawClient b(s.port());
  b.send(pkg('V', {0, 2}));
  ASSERT_EQ(b.receive(), (Bytes{0, 4, 'V', 1}));
  b.send_package('I', ascii("input_int_register_25,input_int_register_24"));
  EXPECT_EQ(b.receive(), pkg('I', cat({0}, ascii("INT32,IN_USE"))));
}

TEST(RtdeConformance, InputVariablesAreFreedWhenTheOwnerDisconnects) {
  ServerThread s(rt::ServerOptions{.port = 0});
  {
    RawClient a(s.port());
    a.send_package('I', ascii("input_int_register_30"));
    ASSERT_EQ(a.receive(), pkg('I', cat({1}, ascii("INT32"))));
  }
  RawClient b(s.port());
  Bytes reply;
  for (int i = 0; i < 50; ++i) {  // the server notices the close within a poll round
    b.send_package('I', ascii("input_int_register_30"));
    reply = b.receive();
    if (reply.size() > 3 && reply[3] != 0) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(reply[3] != 0 ? Bytes(reply.begin() + 4, reply.end()) : Bytes{}, ascii("INT32"));
}

TEST(RtdeConformance, BadInputPackagesAreDroppedWithAnErrorText) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  ASSERT_EQ(setup_outputs(c, 10.0, "timestamp"), pkg('O', cat({1}, ascii("DOUBLE"))));
  c.send_package('I', ascii("input_int_register_24"));
  ASSERT_EQ(c.receive_type('I'), pkg('I', cat({1}, ascii("INT32"))));
  c.send({0, 3, 'S'});
  ASSERT_EQ(c.receive_type('S'), (Bytes{0, 4, 'S', 1}));
  c.send_package('U', cat({7}, i32(5)));  // unknown recipe id
  Bytes m = c.receive_type('M');
  ASSERT_GT(m.size(), 4U);
  EXPECT_NE(std::string(m.begin() + 4, m.begin() + 4 + m[3]).find("recipe id is not set up"),
            std::string::npos);
  c.send_package('U', {1, 0, 0});  // short
  m = c.receive_type('M');
  ASSERT_GT(m.size(), 4U);
  EXPECT_NE(std::string(m.begin() + 4, m.begin() + 4 + m[3]).find("payload length"),
            std::string::npos);
  c.send_package('U', cat({1}, i32(77)));  // good
  c.send({0, 3, 'P'});
  EXPECT_EQ(c.receive_type('P'), (Bytes{0, 4, 'P', 1}));
  s.stop_and_join();
  EXPECT_EQ(s.server().controller().input_int[24], 77);
  EXPECT_EQ(s.server().stats().bad_packages, 2U);
}

TEST(RtdeConformance, ASizeBelowTheHeaderClosesTheConnection) {
  ServerThread s(rt::ServerOptions{.port = 0});
  RawClient c(s.port());
  c.send({0, 2, 'V'});
  const Bytes m = c.receive();
  ASSERT_GE(m.size(), 3U);
  EXPECT_EQ(m[2], 'M');
  EXPECT_TRUE(c.receive().empty());
  EXPECT_TRUE(c.eof());
}

TEST(RtdeConformance, AClientThatStopsReadingIsDroppedAndOthersKeepStreaming) {
  rt::ServerOptions options{.port = 0};
  options.send_queue_B = 4096;
  options.socket_send_buffer_B = 4096;
  ServerThread s(options);
  RawClient lazy(s.port(), 2048);
  ASSERT_FALSE(setup_outputs(lazy, 500.0, "timestamp,actual_q,actual_qd,target_moment").empty());
  lazy.send({0, 3, 'S'});
  RawClient reader(s.port());
  ASSERT_FALSE(setup_outputs(reader, 500.0, "timestamp").empty());
  reader.send({0, 3, 'S'});
  ASSERT_EQ(reader.receive_type('S'), (Bytes{0, 4, 'S', 1}));
  // ~150 bytes per package at 500 Hz fill 2 + 4 + 4 KiB (+ kernel slack) within a few seconds.
  int received = 0;
  for (int i = 0; i < 5000 && s.server().stats().dropped_not_reading == 0; ++i) {
    received += reader.receive().empty() ? 0 : 1;
  }
  EXPECT_EQ(s.server().stats().dropped_not_reading, 1U);
  const int before = received;
  for (int i = 0; i < 20; ++i) {
    received += reader.receive().empty() ? 0 : 1;
  }
  EXPECT_EQ(received - before, 20);
}

}  // namespace
