// The OptoForce serial stream framer (boards/ft optoforce_stream.hpp) on byte streams built from
// devices.md §2.2-2.3: frames split across reads, a config reply between data frames, the 16- and
// 34-byte 3-axis frames, garbage before a header, and a corrupted frame whose bad checksum is
// counted while the next frame is still found.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "haptos/boards/ft/optoforce_stream.hpp"

namespace haptos::boards::ft {
namespace {

std::vector<std::uint8_t> six_axis(std::uint16_t counter, std::int16_t fx) {
  OptoFrame f;
  f.counter = counter;
  f.counts = {fx, 0, 0, 0, 0, 0};
  std::array<std::uint8_t, kOptoFrame_B> b{};
  encode_opto_frame(f, b);
  return {b.begin(), b.end()};
}

// A 3-axis frame of N = size - 6 payload bytes (all zero), with its checksum.
std::vector<std::uint8_t> three_axis(std::size_t size_B) {
  std::vector<std::uint8_t> b(size_B, 0);
  b[0] = 0xAA;
  b[1] = 0x07;
  b[2] = 0x08;
  b[3] = static_cast<std::uint8_t>(size_B - 6U);
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 2 < size_B; ++i) {
    sum += b[i];
  }
  b[size_B - 2] = static_cast<std::uint8_t>(sum >> 8U);
  b[size_B - 1] = static_cast<std::uint8_t>(sum);
  return b;
}

std::vector<std::uint8_t> reply(std::uint8_t err) {
  std::array<std::uint8_t, kOptoReply_B> b{};
  encode_opto_reply(err, b);
  return {b.begin(), b.end()};
}

std::vector<OptoItem> drain(OptoStream& s, std::vector<std::vector<std::uint8_t>>* items = nullptr) {
  std::vector<OptoItem> out;
  std::array<std::uint8_t, kOptoMaxFrame_B> item{};
  std::size_t n = 0;
  for (OptoItem k = opto_stream_next(s, item, n); k != OptoItem::kNone;
       k = opto_stream_next(s, item, n)) {
    out.push_back(k);
    if (items != nullptr) {
      items->emplace_back(item.begin(), item.begin() + static_cast<std::ptrdiff_t>(n));
    }
  }
  return out;
}

void append(OptoStream& s, const std::vector<std::uint8_t>& b) {
  ASSERT_EQ(opto_stream_append(s, b.data(), b.size()), b.size());
}

TEST(OptoStream, FramesSplitAcrossReadsComeWhole) {
  OptoStream s;
  const std::vector<std::uint8_t> f = six_axis(7, 123);
  const std::size_t cut = 9;
  ASSERT_EQ(opto_stream_append(s, f.data(), cut), cut);
  EXPECT_TRUE(drain(s).empty());
  ASSERT_EQ(opto_stream_append(s, f.data() + cut, f.size() - cut), f.size() - cut);
  std::vector<std::vector<std::uint8_t>> items;
  ASSERT_EQ(drain(s, &items), std::vector<OptoItem>{OptoItem::kSixAxis});
  EXPECT_EQ(items[0], f);
  EXPECT_EQ(s.n_B, 0U);
  EXPECT_EQ(s.skipped_B, 0U);
}

TEST(OptoStream, AReplyBetweenDataFramesAndEverySize) {
  OptoStream s;
  append(s, six_axis(1, 1));
  append(s, reply(0));
  append(s, three_axis(kOpto3AxisFrame_B));
  append(s, three_axis(kOpto4ChannelFrame_B));
  append(s, six_axis(2, 2));
  const std::vector<OptoItem> want = {OptoItem::kSixAxis, OptoItem::kReply, OptoItem::kThreeAxis,
                                      OptoItem::kFourChannel, OptoItem::kSixAxis};
  EXPECT_EQ(drain(s), want);
  EXPECT_EQ(s.bad_checksums, 0U);
}

// Text before the first header is skipped byte by byte; a stray 0xAA that starts no known header
// costs one byte too.
TEST(OptoStream, GarbageBeforeAHeaderIsSkipped) {
  OptoStream s;
  const std::vector<std::uint8_t> junk = {'h', 'i', 0xAA, 0x01, 0x02, 0x03, '\r', '\n'};
  append(s, junk);
  append(s, six_axis(3, 3));
  EXPECT_EQ(drain(s), std::vector<OptoItem>{OptoItem::kSixAxis});
  EXPECT_EQ(s.skipped_B, junk.size());
}

// One flipped bit: the frame is dropped and counted; the next frame, right behind it, is found.
TEST(OptoStream, ABadChecksumIsCountedAndTheNextFrameFound) {
  OptoStream s;
  std::vector<std::uint8_t> bad = six_axis(4, 4);
  bad[10] ^= 0x01U;
  append(s, bad);
  const std::vector<std::uint8_t> good = six_axis(5, 5);
  append(s, good);
  std::vector<std::vector<std::uint8_t>> items;
  EXPECT_EQ(drain(s, &items), std::vector<OptoItem>{OptoItem::kSixAxis});
  ASSERT_EQ(items.size(), 1U);
  EXPECT_EQ(items[0], good);
  EXPECT_EQ(s.bad_checksums, 1U);
  EXPECT_EQ(s.skipped_B, bad.size() - 1U);  // the bad header's first byte went as the checksum failure
}

TEST(OptoStream, AFullBufferTakesOnlyWhatFits) {
  OptoStream s;
  std::vector<std::uint8_t> many;
  for (std::uint16_t k = 0; k < 20; ++k) {
    const std::vector<std::uint8_t> f = six_axis(k, 0);
    many.insert(many.end(), f.begin(), f.end());
  }
  const std::size_t taken = opto_stream_append(s, many.data(), many.size());
  EXPECT_EQ(taken, kOptoStream_B);
  EXPECT_EQ(opto_stream_space(s), 0U);
  EXPECT_EQ(drain(s).size(), kOptoStream_B / kOptoFrame_B);
  EXPECT_EQ(opto_stream_space(s), kOptoStream_B);
}

}  // namespace
}  // namespace haptos::boards::ft
