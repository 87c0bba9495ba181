// --board trc:... and --deadman lpt@... parsers: accepted forms and one-line errors.
#include "haptos/boards/trc/spec.hpp"

#include <gtest/gtest.h>

#include <string>

namespace haptos::boards::trc {
namespace {

TEST(TrcSpec, AcceptsTheThreeBackends) {
  TrcBoardSpec s{};
  SpecError e{};
  ASSERT_TRUE(parse_trc_board_spec("trc:sim@127.0.0.1:47100", s, e)) << e.text;
  EXPECT_EQ(s.kind, TrcBackendKind::kSimLink);
  EXPECT_STREQ(s.host, "127.0.0.1");
  EXPECT_EQ(s.udp_port, 47100);
  ASSERT_TRUE(parse_trc_board_spec("trc:port@0x2BC", s, e)) << e.text;
  EXPECT_EQ(s.kind, TrcBackendKind::kDevPort);
  EXPECT_EQ(s.base, 0x2BCU);
  ASSERT_TRUE(parse_trc_board_spec("trc:port@700", s, e)) << e.text;
  EXPECT_EQ(s.base, 700U);
  ASSERT_TRUE(parse_trc_board_spec("trc:mem@0xD0000", s, e)) << e.text;
  EXPECT_EQ(s.kind, TrcBackendKind::kDevMem);
  EXPECT_EQ(s.base, 0xD0000U);
}

struct Bad {
  const char* spec;
  const char* message;
};

TEST(TrcSpec, RejectsWithOneLineErrors) {
  const Bad cases[] = {
      {"trc:usb@1",
       "trc: board spec 'trc:usb@1': expected trc:sim@HOST:PORT, trc:port@BASE or trc:mem@BASE"},
      {"trc:sim@127.0.0.1",
       "trc: board spec 'trc:sim@127.0.0.1': expected a dotted IPv4 host and ':PORT'"},
      {"trc:sim@256.0.0.1:5",
       "trc: board spec 'trc:sim@256.0.0.1:5': expected a dotted IPv4 host and ':PORT'"},
      {"trc:sim@localhost:5",
       "trc: board spec 'trc:sim@localhost:5': expected a dotted IPv4 host and ':PORT'"},
      {"trc:sim@127.0.0.1:0", "trc: board spec 'trc:sim@127.0.0.1:0': UDP port must be 1..65535"},
      {"trc:sim@127.0.0.1:65536",
       "trc: board spec 'trc:sim@127.0.0.1:65536': UDP port must be 1..65535"},
      {"trc:sim@127.0.0.1:12x",
       "trc: board spec 'trc:sim@127.0.0.1:12x': UDP port must be 1..65535"},
      {"trc:port@0xFFF0",
       "trc: board spec 'trc:port@0xFFF0': I/O base must be a number with base + 0x40 <= 0x10000"},
      {"trc:port@",
       "trc: board spec 'trc:port@': I/O base must be a number with base + 0x40 <= 0x10000"},
      {"trc:mem@0xD0100",
       "trc: board spec 'trc:mem@0xD0100': physical base must be a non-zero multiple of 0x1000"},
      {"trc:mem@0",
       "trc: board spec 'trc:mem@0': physical base must be a non-zero multiple of 0x1000"},
      {"", "trc: board spec '': expected trc:sim@HOST:PORT, trc:port@BASE or trc:mem@BASE"},
  };
  for (const Bad& b : cases) {
    TrcBoardSpec s{};
    s.udp_port = 99;
    SpecError e{};
    EXPECT_FALSE(parse_trc_board_spec(b.spec, s, e)) << b.spec;
    EXPECT_EQ(std::string(e.text), b.message);
    EXPECT_EQ(s.udp_port, 99) << "output untouched on error";
    EXPECT_EQ(std::string(e.text).find('\n'), std::string::npos);
  }
  const std::string longer(200, 'x');
  TrcBoardSpec s{};
  SpecError e{};
  EXPECT_FALSE(parse_trc_board_spec(longer.c_str(), s, e));
  EXPECT_FALSE(parse_trc_board_spec(nullptr, s, e));
}

TEST(TrcSpec, DeadmanSpec) {
  DeadmanSpec d{};
  SpecError e{};
  ASSERT_TRUE(parse_deadman_spec("lpt@0x379:7", d, e)) << e.text;
  EXPECT_TRUE(d.present);
  EXPECT_EQ(d.io_port, 0x379);
  EXPECT_EQ(d.bit, 7);
  EXPECT_FALSE(d.active_low);
  ASSERT_TRUE(parse_deadman_spec("lpt@889:!3", d, e)) << e.text;
  EXPECT_EQ(d.io_port, 889);
  EXPECT_TRUE(d.active_low);
  EXPECT_FALSE(parse_deadman_spec("lpt@0x379:8", d, e));
  EXPECT_STREQ(e.text, "trc: dead-man spec 'lpt@0x379:8': BIT must be 0..7");
  EXPECT_FALSE(parse_deadman_spec("lpt@0x379", d, e));
  EXPECT_STREQ(e.text, "trc: dead-man spec 'lpt@0x379': I/O port must be 0..0xFFFF, then ':BIT'");
  EXPECT_FALSE(parse_deadman_spec("gpio@4:1", d, e));
  EXPECT_STREQ(e.text,
               "trc: dead-man spec 'gpio@4:1': expected lpt@PORT:BIT or lpt@PORT:!BIT (BIT 0..7)");
}

}  // namespace
}  // namespace haptos::boards::trc
