// Every corruption a link can produce is rejected, with the reason that names it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "haptos/wire/wire.hpp"
#include "wire_random.hpp"

namespace haptos::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr std::size_t kBitsPerByte = 8;

// Header byte offsets (README.md, "Header").
constexpr std::size_t kMagicAt = 0;
constexpr std::size_t kVersionAt = 2;
constexpr std::size_t kKindAt = 3;
constexpr std::size_t kLengthAt = 4;

std::uint32_t trailer(const Bytes& f) {
  ByteReader r{f.data(), f.size() - kCrc_B};
  return r.get<std::uint32_t>();
}

// Rewrites the trailer so that the frame passes the CRC: isolates the check under test.
void fix_crc(Bytes& f) {
  ByteWriter w{f.data(), f.size() - kCrc_B};
  w.put(crc32c(f.data(), f.size() - kCrc_B));
}

// One frame of each kind per seed.
std::vector<Bytes> sample_frames(std::uint64_t seed) {
  testing::Rng rng(seed);
  return {
      testing::encoded(testing::random_sensor(rng)), testing::encoded(testing::random_command(rng)),
      testing::encoded(testing::random_telemetry(rng)),
      testing::encoded(testing::random_event(rng)), testing::encoded(testing::random_control(rng)),
      testing::encoded(testing::random_port_snapshot(rng)),
      testing::encoded(testing::random_port_write(rng))};
}

DecodeReason decode_bytes(const Bytes& f) {
  AnyFrame out{};
  return decode_any(f.data(), f.size(), out);
}

constexpr int kSampleSeeds = 8;

TEST(WireCorruption, EverySingleBitFlipIsRejected) {
  int flips = 0;
  for (int seed = 0; seed < kSampleSeeds; ++seed) {
    for (const Bytes& good : sample_frames(static_cast<std::uint64_t>(seed))) {
      for (std::size_t bit = 0; bit < good.size() * kBitsPerByte; ++bit) {
        Bytes bad = good;
        const std::size_t at = bit / kBitsPerByte;
        bad[at] ^= static_cast<std::uint8_t>(1U << (bit % kBitsPerByte));
        // The CRC alone sees it, wherever it is (trailer included) ...
        ASSERT_NE(crc32c(bad.data(), bad.size() - kCrc_B), trailer(bad)) << "bit " << bit;
        // ... and the decoder names the first check it breaks.
        const DecodeReason r = decode_bytes(bad);
        if (at < kVersionAt) {
          ASSERT_EQ(r, DecodeReason::kBadMagic);
        } else if (at == kVersionAt) {
          ASSERT_EQ(r, DecodeReason::kBadVersion);
        } else if (at == kKindAt) {
          ASSERT_TRUE(r == DecodeReason::kUnknownKind || r == DecodeReason::kLengthMismatch);
        } else if (at < kLengthAt + 2) {
          ASSERT_EQ(r, DecodeReason::kLengthMismatch);
        } else {
          ASSERT_EQ(r, DecodeReason::kBadCrc)
              << "bit " << bit << " of " << good.size() * kBitsPerByte;
        }
        ++flips;
      }
    }
  }
  // 8 seeds x (166 + 66 + 265 + 86 + 39 + 144 + 100) bytes x 8 bits.
  EXPECT_EQ(flips, kSampleSeeds * 866 * 8);
}

// CRC-32C is linear: a flip pattern e goes undetected iff the XOR of the syndromes of its bits is
// zero, where a message bit's syndrome is the CRC change it causes and a trailer bit's is itself.
// So all 1- and 2-bit errors are caught iff the syndromes are non-zero and distinct, all 3-bit
// errors iff no XOR of two syndromes is a third, and all 4-bit errors iff the pairwise XORs are
// distinct. This checks all of them for every frame length, exhaustively.
TEST(WireCorruption, AllErrorsOfUpToFourBitsAreDetected) {
  for (const Bytes& good : sample_frames(99)) {
    const std::size_t covered_B = good.size() - kCrc_B;
    const std::uint32_t crc_good = crc32c(good.data(), covered_B);
    std::vector<std::uint32_t> syndrome;
    for (std::size_t bit = 0; bit < covered_B * kBitsPerByte; ++bit) {
      Bytes m(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(covered_B));
      m[bit / kBitsPerByte] ^= static_cast<std::uint8_t>(1U << (bit % kBitsPerByte));
      syndrome.push_back(crc32c(m.data(), m.size()) ^ crc_good);
    }
    for (std::size_t bit = 0; bit < kCrc_B * kBitsPerByte; ++bit) {
      syndrome.push_back(1U << bit);
    }
    std::vector<std::uint32_t> sorted = syndrome;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_EQ(std::count(sorted.begin(), sorted.end(), 0U), 0)
        << "an undetected 1-bit error, frame of " << good.size() << " B";
    ASSERT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end())
        << "an undetected 2-bit error, frame of " << good.size() << " B";
    std::vector<std::uint32_t> pairs;
    pairs.reserve(syndrome.size() * (syndrome.size() - 1) / 2);
    for (std::size_t a = 0; a < syndrome.size(); ++a) {
      for (std::size_t b = a + 1; b < syndrome.size(); ++b) {
        const std::uint32_t x = syndrome[a] ^ syndrome[b];
        ASSERT_FALSE(std::binary_search(sorted.begin(), sorted.end(), x))
            << "an undetected 3-bit error, frame of " << good.size() << " B";
        pairs.push_back(x);
      }
    }
    std::sort(pairs.begin(), pairs.end());
    ASSERT_EQ(std::adjacent_find(pairs.begin(), pairs.end()), pairs.end())
        << "an undetected 4-bit error, frame of " << good.size() << " B";
  }
}

// A degree-32 CRC catches every burst no longer than 32 bits (Peterson & Brown 1961).
TEST(WireCorruption, BurstsOfUpTo32BitsAreDetected) {
  testing::Rng rng(0xB0B0);
  constexpr int kBurstsPerFrame = 20000;
  constexpr unsigned kMaxBurst_bits = 32;
  for (const Bytes& good : sample_frames(5)) {
    const std::size_t n_bits = good.size() * kBitsPerByte;
    for (int i = 0; i < kBurstsPerFrame; ++i) {
      const unsigned length = std::uniform_int_distribution<unsigned>(1, kMaxBurst_bits)(rng);
      const std::size_t start = std::uniform_int_distribution<std::size_t>(0, n_bits - length)(rng);
      // A burst of length L flips its first and last bit and any of those between.
      const std::uint64_t pattern =
          ((rng() | 1U) | (1ULL << (length - 1))) & ((1ULL << length) - 1U);
      Bytes bad = good;
      for (unsigned k = 0; k < length; ++k) {
        if (((pattern >> k) & 1U) != 0U) {
          const std::size_t bit = start + k;
          bad[bit / kBitsPerByte] ^= static_cast<std::uint8_t>(1U << (bit % kBitsPerByte));
        }
      }
      ASSERT_NE(crc32c(bad.data(), bad.size() - kCrc_B), trailer(bad));
      ASSERT_NE(decode_bytes(bad), DecodeReason::kOk);
    }
  }
}

TEST(WireCorruption, EveryTruncationIsTooShort) {
  for (const Bytes& good : sample_frames(11)) {
    for (std::size_t n = 0; n < good.size(); ++n) {
      AnyFrame out{};
      ASSERT_EQ(decode_any(good.data(), n, out), DecodeReason::kTooShort) << "n " << n;
    }
  }
  AnyFrame out{};
  EXPECT_EQ(decode_any(nullptr, kWireMaxFrame_B, out), DecodeReason::kTooShort);
}

TEST(WireCorruption, EveryExtensionIsTooLong) {
  testing::Rng rng(12);
  constexpr std::size_t kMaxExtra_B = 300;
  for (const Bytes& good : sample_frames(12)) {
    for (std::size_t extra = 1; extra <= kMaxExtra_B; ++extra) {
      Bytes longer = good;
      for (std::size_t k = 0; k < extra; ++k) {
        longer.push_back(static_cast<std::uint8_t>(rng()));
      }
      ASSERT_EQ(decode_bytes(longer), DecodeReason::kTooLong) << "extra " << extra;
    }
  }
}

// With the CRC made to match, each header check still stands on its own.
TEST(WireCorruption, WrongMagicVersionKindAndLengthAreNamed) {
  for (const Bytes& good : sample_frames(13)) {
    for (unsigned magic = 0; magic <= 0xFFFFU; ++magic) {
      if (magic == kWireMagic) {
        continue;
      }
      Bytes bad = good;
      ByteWriter{bad.data(), kMagicAt}.put(static_cast<std::uint16_t>(magic));
      fix_crc(bad);
      ASSERT_EQ(decode_bytes(bad), DecodeReason::kBadMagic) << "magic " << magic;
    }
    for (unsigned version = 0; version <= 0xFFU; ++version) {
      Bytes bad = good;
      bad[kVersionAt] = static_cast<std::uint8_t>(version);
      fix_crc(bad);
      ASSERT_EQ(decode_bytes(bad),
                version == kWireVersion ? DecodeReason::kOk : DecodeReason::kBadVersion);
    }
    for (unsigned kind = 0; kind <= 0xFFU; ++kind) {
      Bytes bad = good;
      bad[kKindAt] = static_cast<std::uint8_t>(kind);
      fix_crc(bad);
      const DecodeReason r = decode_bytes(bad);
      if (!kind_known(static_cast<std::uint8_t>(kind))) {
        ASSERT_EQ(r, DecodeReason::kUnknownKind) << "kind " << kind;
      } else if (kind != good[kKindAt]) {
        ASSERT_EQ(r, DecodeReason::kLengthMismatch) << "kind " << kind;  // all payload sizes differ
      }
    }
    const auto right_length = static_cast<unsigned>(good.size() - kHeader_B - kCrc_B);
    for (unsigned length = 0; length <= 0xFFFFU; ++length) {
      if (length == right_length) {
        continue;
      }
      Bytes bad = good;
      ByteWriter{bad.data(), kLengthAt}.put(static_cast<std::uint16_t>(length));
      fix_crc(bad);
      ASSERT_EQ(decode_bytes(bad), DecodeReason::kLengthMismatch) << "length " << length;
    }
  }
}

TEST(WireCorruption, TypedDecoderRejectsOtherKinds) {
  const std::vector<Bytes> frames = sample_frames(14);
  for (const Bytes& f : frames) {
    SensorFrame s{};
    CommandFrame c{};
    ControlFrame k{};
    const bool is_sensor = f[kKindAt] == static_cast<std::uint8_t>(FrameKind::kSensor);
    const bool is_command = f[kKindAt] == static_cast<std::uint8_t>(FrameKind::kCommand);
    const bool is_control = f[kKindAt] == static_cast<std::uint8_t>(FrameKind::kControl);
    EXPECT_EQ(decode(f.data(), f.size(), s),
              is_sensor ? DecodeReason::kOk : DecodeReason::kWrongKind);
    EXPECT_EQ(decode(f.data(), f.size(), c),
              is_command ? DecodeReason::kOk : DecodeReason::kWrongKind);
    EXPECT_EQ(decode(f.data(), f.size(), k),
              is_control ? DecodeReason::kOk : DecodeReason::kWrongKind);
  }
}

// Encodes without the range check, as a faulty or hostile sender would.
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
void expect_bad_field(const F& f, const char* what) {
  const Bytes bytes = encode_unchecked(f);
  F out{};
  out.seq = 0xABCD;
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out), DecodeReason::kBadField) << what;
  EXPECT_EQ(out.seq, 0xABCDU) << "output touched on failure: " << what;
}

TEST(WireCorruption, OutOfRangeFieldsAreBadField) {
  // The unchecked encoder itself is sound: a valid frame comes out identical to encode().
  testing::Rng rng(15);
  const SensorFrame ok = testing::random_sensor(rng);
  ASSERT_EQ(encode_unchecked(ok), testing::encoded(ok));

  SensorFrame s{};
  s.n_joints = 9;
  expect_bad_field(s, "sensor n_joints 9");
  s = SensorFrame{};
  s.valid = 0x08;
  expect_bad_field(s, "sensor undefined valid bit");
  s = SensorFrame{};
  s.ft_status = static_cast<FtStatus>(kFtStatusLast + 1);
  expect_bad_field(s, "sensor ft_status");
  s = SensorFrame{};
  s.watchdog = static_cast<BoardWatchdog>(kBoardWatchdogLast + 1);
  expect_bad_field(s, "sensor watchdog");
  s = SensorFrame{};
  s.board_status = 1U << 31U;
  expect_bad_field(s, "sensor undefined status bit");
  s = SensorFrame{};
  s.n_joints = 2;
  s.enc_counts[2] = -1;
  expect_bad_field(s, "sensor encoder of a missing joint");
  s = SensorFrame{};
  s.n_joints = 2;
  s.din = 1U << (kDinBrakeReleasedShift + 2);
  expect_bad_field(s, "sensor brake of a missing joint");

  CommandFrame c{};
  c.n_joints = 6;
  c.tau_uNm[7] = 5;
  expect_bad_field(c, "command torque on a missing joint");
  c = CommandFrame{};
  c.n_joints = 6;
  c.brake_release_mask = 0x40;
  expect_bad_field(c, "command brake of a missing joint");

  TelemetryFrame t{};
  t.n_joints = 200;
  expect_bad_field(t, "telemetry n_joints");
  t = TelemetryFrame{};
  t.n_joints = 1;
  t.qd_urad_per_s[1] = 1;
  expect_bad_field(t, "telemetry velocity of a missing joint");

  EventFrame e{};
  e.severity = static_cast<Severity>(kSeverityLast + 1);
  expect_bad_field(e, "event severity");
  e = EventFrame{};
  e.n_values = kEventValues + 1;
  expect_bad_field(e, "event n_values");
  e = EventFrame{};
  e.n_values = 1;
  e.units[0] = static_cast<WireUnit>(kWireUnitLast + 1);
  expect_bad_field(e, "event unknown unit");
  e = EventFrame{};
  e.n_values = 2;
  e.values[3] = 1;
  expect_bad_field(e, "event unused value");
  e = EventFrame{};
  e.text[kEventTextMax_chars] = 'z';
  expect_bad_field(e, "event text without NUL");

  for (const ControlCommand cmd :
       {ControlCommand::kResetFaults, ControlCommand::kSelectTool, ControlCommand::kSetParam,
        ControlCommand::kArm, ControlCommand::kDisarm, ControlCommand::kSafeStop,
        ControlCommand::kPing}) {
    ControlFrame k{};
    k.command = cmd;
    // Every argument the command does not use, one at a time.
    if (cmd != ControlCommand::kSelectTool) {
      k.tool_id = 1;
      expect_bad_field(k, "stray tool_id");
      k.tool_id = 0;
    }
    if (cmd != ControlCommand::kSetParam) {
      k.param_id = 1;
      expect_bad_field(k, "stray param_id");
      k.param_id = 0;
      k.param_value = -1;
      expect_bad_field(k, "stray param_value");
      k.param_value = 0;
    }
    if (cmd != ControlCommand::kResetFaults) {
      k.fault_mask = 1;
      expect_bad_field(k, "stray fault_mask");
      k.fault_mask = 0;
    }
    if (cmd != ControlCommand::kPing) {
      k.ping_token = 1;
      expect_bad_field(k, "stray ping_token");
      k.ping_token = 0;
    }
  }
  for (const unsigned bad_command : {0U, kControlCommandLast + 1U, 0xFFU}) {
    ControlFrame k{};
    k.command = static_cast<ControlCommand>(bad_command);
    expect_bad_field(k, "unknown command");
  }
}

}  // namespace
}  // namespace haptos::wire
