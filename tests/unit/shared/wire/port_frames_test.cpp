// The TRC sim-link frames (PortSnapshotFrame, PortWriteFrame): what the decoder rejects, what the
// helpers do, and that a corrupted snapshot never decodes. Round trips of random frames are in
// frame_codec_test.cpp with the other kinds.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "haptos/wire/wire.hpp"
#include "wire_random.hpp"

namespace haptos::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Encodes without the range check, as a faulty sender would.
template <class F>
Bytes encode_unchecked(const F& f) {
  Bytes out(kFrameSize_B<F>);
  const FrameHeader h{kWireMagic,
                      kWireVersion,
                      static_cast<std::uint8_t>(F::kKind),
                      static_cast<std::uint16_t>(F::kPayload_B),
                      f.seq,
                      f.t_ns};
  ByteWriter w{out.data()};
  fields(w, h);
  fields(w, f);
  w.put(crc32c(out.data(), w.pos_B));
  return out;
}

template <class F>
DecodeReason decode_unchecked(const F& f) {
  const Bytes b = encode_unchecked(f);
  F out{};
  return decode(b.data(), b.size(), out);
}

TEST(PortFrames, SnapshotOutOfRangeFieldsAreBadField) {
  PortSnapshotFrame s{};
  ASSERT_EQ(decode_unchecked(s), DecodeReason::kOk);
  s.flags = 0x02;
  EXPECT_EQ(decode_unchecked(s), DecodeReason::kBadField) << "undefined flag";
  s = PortSnapshotFrame{};
  s.ft_valid = 2;
  EXPECT_EQ(decode_unchecked(s), DecodeReason::kBadField) << "ft_valid 2";
  s = PortSnapshotFrame{};
  s.ft_rdt[7] = 1;  // a record without ft_valid
  EXPECT_EQ(decode_unchecked(s), DecodeReason::kBadField) << "record bytes without a sensor";
  s = PortSnapshotFrame{};
  s.din = 1U << 3U;  // no switch is defined at bit 3
  EXPECT_EQ(decode_unchecked(s), DecodeReason::kBadField) << "undefined din bit";
  s = PortSnapshotFrame{};
  s.inject = 0xFFFFFFFFU;  // the injector's bits are opaque: all accepted
  EXPECT_EQ(decode_unchecked(s), DecodeReason::kOk);
}

TEST(PortFrames, WriteOutOfRangeFieldsAreBadField) {
  PortWriteFrame w{};
  w.n_writes = kPortWriteMax + 1;
  EXPECT_EQ(decode_unchecked(w), DecodeReason::kBadField) << "n_writes 25";
  w = PortWriteFrame{};
  w.n_writes = 1;
  w.write_offset[0] = 0x2F;  // odd: not a word register
  EXPECT_EQ(decode_unchecked(w), DecodeReason::kBadField) << "odd offset";
  w.write_offset[0] = kPortWindow_B;  // outside the 0x40-byte window
  EXPECT_EQ(decode_unchecked(w), DecodeReason::kBadField) << "offset 0x40";
  w = PortWriteFrame{};
  w.n_writes = 1;
  w.write_value[1] = 5;  // a value past n_writes
  EXPECT_EQ(decode_unchecked(w), DecodeReason::kBadField) << "stray value";
  w = PortWriteFrame{};
  w.flags = 0x04;
  EXPECT_EQ(decode_unchecked(w), DecodeReason::kBadField) << "undefined flag";
}

TEST(PortFrames, PushFillsInOrderAndRefusesWhenFull) {
  PortWriteFrame w{};
  for (std::size_t k = 0; k < kPortWriteMax; ++k) {
    ASSERT_TRUE(port_write_push(w, static_cast<std::uint8_t>(0x30 + 2 * (k % 6)),
                                static_cast<std::uint16_t>(k)));
  }
  EXPECT_EQ(w.n_writes, kPortWriteMax);
  const PortWriteFrame full = w;
  EXPECT_FALSE(port_write_push(w, 0x2E, 1));
  EXPECT_EQ(w, full) << "a refused push must not change the frame";
  PortWriteFrame v{};
  EXPECT_FALSE(port_write_push(v, 0x2F, 1));
  EXPECT_FALSE(port_write_push(v, 0x40, 1));
  EXPECT_EQ(v.n_writes, 0U);
  EXPECT_EQ(w.write_value[23], 23U);
}

TEST(PortFrames, SnapshotRegisterIndexIsOffsetOverTwo) {
  PortSnapshotFrame s{};
  for (std::size_t k = 0; k < kTrcRegWords; ++k) {
    s.trc_regs[k] = static_cast<std::uint16_t>(0x100 + k);
  }
  EXPECT_EQ(snapshot_reg(s, 0x00), 0x100);
  EXPECT_EQ(snapshot_reg(s, 0x0C), 0x106);  // STATUS
  EXPECT_EQ(snapshot_reg(s, 0x3E), 0x11F);
}

// Any single flipped payload byte of a snapshot is caught (the sim board's corrupt-sample
// injection relies on this): CRC-32C detects every error burst up to 32 bits.
TEST(PortFrames, EveryCorruptedSnapshotByteIsRejected) {
  testing::Rng rng(21);
  for (int i = 0; i < 50; ++i) {
    const Bytes good = testing::encoded(testing::random_port_snapshot(rng));
    for (std::size_t at = kHeader_B; at < good.size(); ++at) {
      Bytes bad = good;
      bad[at] ^= 0xFFU;
      PortSnapshotFrame out{};
      ASSERT_EQ(decode(bad.data(), bad.size(), out), DecodeReason::kBadCrc) << "byte " << at;
    }
  }
}

TEST(PortFrames, OldVersionIsRejected) {
  Bytes b = testing::encoded(PortWriteFrame{});
  b[2] = 1;  // a version-1 decoder's frame
  ByteWriter w{b.data(), b.size() - kCrc_B};
  w.put(crc32c(b.data(), b.size() - kCrc_B));
  PortWriteFrame out{};
  EXPECT_EQ(decode(b.data(), b.size(), out), DecodeReason::kBadVersion);
}

}  // namespace
}  // namespace haptos::wire
