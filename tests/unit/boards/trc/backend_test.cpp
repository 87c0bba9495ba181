// The real-card backends refuse clearly, naming the device; the factory refuses bad combinations.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "haptos/boards/trc/factory.hpp"

namespace haptos::boards::trc {
namespace {

// We run as root here, so /dev/port itself would open: a missing path stands in for the refusal.
TEST(TrcBackends, DevPortRefusalNamesTheDevice) {
  DevPortBackend port(0x2BC, DeadmanSpec{}, "/nonexistent/haptos-port");
  EXPECT_EQ(port.open(), IoResult::kError);
  EXPECT_EQ(std::string(port.last_error()),
            "trc: cannot open /nonexistent/haptos-port: No such file or directory");
  TrcBoard board(port, {});
  EXPECT_EQ(board.open(), IoResult::kError);
  EXPECT_EQ(std::string(board.last_error()), std::string(port.last_error()));
}

TEST(TrcBackends, DevMemRefusalNamesTheDevice) {
  DevMemBackend mem(0xD0000, "/nonexistent/haptos-mem");
  EXPECT_EQ(mem.open(), IoResult::kError);
  EXPECT_EQ(std::string(mem.last_error()),
            "trc: cannot open /nonexistent/haptos-mem: No such file or directory");
  DevMemBackend misaligned(0xD0010, "/nonexistent/haptos-mem");
  EXPECT_EQ(misaligned.open(), IoResult::kError);
  EXPECT_EQ(std::string(misaligned.last_error()), "trc: /dev/mem base 0xD0010 is not page aligned");
}

// A regular file stands in for /dev/port and /dev/mem: same pread/pwrite and mmap paths, so the
// byte order, the base offset and the dead-man bit are checked without hardware.
struct TempFile {
  std::string path;
  explicit TempFile(std::size_t size_B) {
    char name[] = "/tmp/haptos-trc-XXXXXX";
    const int fd = ::mkstemp(name);
    EXPECT_GE(fd, 0);
    EXPECT_EQ(::ftruncate(fd, static_cast<off_t>(size_B)), 0);
    ::close(fd);
    path = name;
  }
  ~TempFile() { std::remove(path.c_str()); }
  std::vector<unsigned char> bytes() const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void poke(std::size_t at, unsigned char v) const {
    std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(static_cast<std::streamoff>(at));
    f.put(static_cast<char>(v));
  }
};

TEST(TrcBackends, DevPortAccessesBasePlusOffsetLittleEndian) {
  constexpr std::uint16_t kBase = 0x2BC;
  constexpr std::size_t kIoSpace_B = 0x10000;
  TempFile io(kIoSpace_B);
  io.poke(kBase + kStatusReg, 0x40);  // STATUS = 0x8040: power on, calibrated
  io.poke(kBase + kStatusReg + 1, 0x80);
  io.poke(0x379, 0x80);  // LPT status bit 7 set: dead-man held
  DeadmanSpec deadman{};
  SpecError err{};
  ASSERT_TRUE(parse_deadman_spec("lpt@0x379:7", deadman, err));
  DevPortBackend port(kBase, deadman, io.path.c_str());
  ASSERT_EQ(port.open(), IoResult::kOk) << port.last_error();
  ASSERT_EQ(port.begin_cycle(), IoResult::kOk);
  EXPECT_EQ(port.read16(kStatusReg), 0x8040);
  port.write16(dac_offset(2), 0x0ABC);
  EXPECT_EQ(port.end_cycle(), IoResult::kOk);
  TrcAuxInputs aux{};
  port.aux_inputs(aux);
  EXPECT_TRUE(aux.have_din);
  EXPECT_EQ(aux.din, wire::kDinDeadmanHeld);
  port.close();
  const auto b = io.bytes();
  EXPECT_EQ(b[kBase + dac_offset(2)], 0xBC) << "low byte first";
  EXPECT_EQ(b[kBase + dac_offset(2) + 1], 0x0A);
}

TEST(TrcBackends, DevMemMapsTheWindowAsWords) {
  constexpr std::uint64_t kPhys = 0x2000;
  TempFile mem(3 * kPageSize_B);
  mem.poke(kPhys + enc_count_offset(1), 0x34);
  mem.poke(kPhys + enc_count_offset(1) + 1, 0x12);
  DevMemBackend port(kPhys, mem.path.c_str());
  ASSERT_EQ(port.open(), IoResult::kOk) << port.last_error();
  ASSERT_EQ(port.begin_cycle(), IoResult::kOk);
  EXPECT_EQ(port.read16(enc_count_offset(1)), 0x1234);
  port.write16(kDiscreteReg, kDiscretePower);
  EXPECT_EQ(port.end_cycle(), IoResult::kOk);
  port.close();
  EXPECT_EQ(mem.bytes()[kPhys + kDiscreteReg], 0x01);
}

TEST(TrcBackends, SimLinkWithoutSimBoardIsClosed) {
  SimLinkConfig c{};
  c.udp_port = 9;  // discard port: nobody answers on loopback
  SimLinkBackend link(c);
  const IoResult r = link.open();
  EXPECT_TRUE(r == IoResult::kClosed) << static_cast<int>(r);
  EXPECT_NE(std::string(link.last_error()).find("trc: sim link 127.0.0.1:9"), std::string::npos)
      << link.last_error();
}

TEST(TrcBackends, FactoryBuildsAndRefuses) {
  static TrcBoardStorage storage;
  SpecError err{};
  TrcBoardSpec spec{};
  SpecError perr{};
  ASSERT_TRUE(parse_trc_board_spec("trc:sim@127.0.0.1:47100", spec, perr));
  TrcBoardOptions options{};
  options.lockstep = true;
  Board* b = make_trc_board(spec, options, storage, err);
  ASSERT_NE(b, nullptr) << err.text;
  EXPECT_TRUE(b->lockstep());
  ASSERT_TRUE(parse_trc_board_spec("trc:port@0x2BC", spec, perr));
  EXPECT_EQ(make_trc_board(spec, options, storage, err), nullptr);
  EXPECT_STREQ(err.text,
               "trc: --lockstep needs the sim board (trc:sim@HOST:PORT), not a real card");
  options.lockstep = false;
  b = make_trc_board(spec, options, storage, err);
  ASSERT_NE(b, nullptr);
  EXPECT_FALSE(b->lockstep());
  ASSERT_TRUE(parse_trc_board_spec("trc:sim@127.0.0.1:47100", spec, perr));
  ASSERT_TRUE(parse_deadman_spec("lpt@0x379:7", options.deadman, perr));
  EXPECT_EQ(make_trc_board(spec, options, storage, err), nullptr);
  EXPECT_STREQ(err.text, "trc: --deadman is for a real card; the sim board supplies the switches");
}

}  // namespace
}  // namespace haptos::boards::trc
