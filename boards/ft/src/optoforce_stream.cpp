// The OptoForce General DAQ stream framer (optoforce_stream.hpp, devices.md §2.2-2.3).
#include "haptos/boards/ft/optoforce_stream.hpp"

namespace haptos::boards::ft {
namespace {

constexpr std::uint8_t kSync = 0xAA;
constexpr std::size_t kHeader_B = 4;
constexpr std::size_t kChecksum_B = 2;
constexpr unsigned kByteBits = 8;
// N (header byte 3) of the three data frame sizes: counter + status + data bytes.
constexpr std::uint8_t kLength3Axis = 0x0A;
constexpr std::uint8_t kLength6Axis = 0x10;
constexpr std::uint8_t kLength4Channel = 0x1C;
static_assert(kHeader_B + kLength3Axis + kChecksum_B == kOpto3AxisFrame_B);
static_assert(kHeader_B + kLength6Axis + kChecksum_B == kOptoFrame_B);
static_assert(kHeader_B + kLength4Channel + kChecksum_B == kOpto4ChannelFrame_B);

void drop_front(OptoStream& s, std::size_t k) {
  const std::size_t m = k < s.n_B ? k : s.n_B;
  for (std::size_t i = m; i < s.n_B; ++i) {
    s.bytes[i - m] = s.bytes[i];
  }
  s.n_B -= m;
}

// The item a header at p[0..4) starts and its size; kNone (size 0) for no known header.
OptoItem classify(const std::uint8_t* p, std::size_t& size_B) {
  size_B = 0;
  if (p[0] != kOptoDataHeader[0]) {
    return OptoItem::kNone;
  }
  if (p[1] == kOptoDataHeader[1] && p[2] == kOptoDataHeader[2]) {
    switch (p[3]) {
      case kLength3Axis: size_B = kOpto3AxisFrame_B; return OptoItem::kThreeAxis;
      case kLength6Axis: size_B = kOptoFrame_B; return OptoItem::kSixAxis;
      case kLength4Channel: size_B = kOpto4ChannelFrame_B; return OptoItem::kFourChannel;
      default: return OptoItem::kNone;
    }
  }
  if (p[1] == kOptoReplyHeader[1] && p[2] == kOptoReplyHeader[2] && p[3] == kOptoReplyHeader[3]) {
    size_B = kOptoReply_B;
    return OptoItem::kReply;
  }
  return OptoItem::kNone;
}

bool checksum_ok(const std::uint8_t* p, std::size_t size_B) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + kChecksum_B < size_B; ++i) {
    sum += p[i];
  }
  const auto want = static_cast<std::uint16_t>((std::uint16_t{p[size_B - 2]} << kByteBits) |
                                               p[size_B - 1]);
  return static_cast<std::uint16_t>(sum) == want;
}

}  // namespace

std::size_t opto_stream_space(const OptoStream& s) noexcept { return s.bytes.size() - s.n_B; }

std::size_t opto_stream_append(OptoStream& s, const std::uint8_t* p, std::size_t n) noexcept {
  const std::size_t room = opto_stream_space(s);
  const std::size_t k = n < room ? n : room;
  for (std::size_t i = 0; i < k; ++i) {
    s.bytes[s.n_B + i] = p[i];
  }
  s.n_B += k;
  return k;
}

OptoItem opto_stream_next(OptoStream& s, std::array<std::uint8_t, kOptoMaxFrame_B>& out,
                          std::size_t& n_B) noexcept {
  n_B = 0;
  // Each round removes at least one byte or returns, so the buffer's size bounds the loop.
  for (std::size_t round = 0; round <= kOptoStream_B; ++round) {
    std::size_t at = 0;
    while (at < s.n_B && s.bytes[at] != kSync) {
      ++at;
    }
    s.skipped_B += at;
    drop_front(s, at);
    if (s.n_B < kHeader_B) {
      return OptoItem::kNone;
    }
    std::size_t size_B = 0;
    const OptoItem item = classify(s.bytes.data(), size_B);
    if (item == OptoItem::kNone) {
      ++s.skipped_B;
      drop_front(s, 1);
      continue;
    }
    if (s.n_B < size_B) {
      return OptoItem::kNone;
    }
    if (!checksum_ok(s.bytes.data(), size_B)) {
      ++s.bad_checksums;
      drop_front(s, 1);
      continue;
    }
    for (std::size_t i = 0; i < size_B; ++i) {
      out[i] = s.bytes[i];
    }
    n_B = size_B;
    drop_front(s, size_B);
    return item;
  }
  return OptoItem::kNone;
}

}  // namespace haptos::boards::ft
