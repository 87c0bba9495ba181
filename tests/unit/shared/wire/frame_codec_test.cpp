// Round trips of every frame kind with random contents, and what the encoders refuse.
#include "haptos/wire/frame_codec.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "haptos/wire/decode_any.hpp"
#include "wire_random.hpp"

namespace haptos::wire {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Iterations per kind: every random field range is hit many times (the rarest draw, one extreme
// of a field in kExtremeOneIn * 4 draws, still comes up ~300 times).
constexpr int kRoundTrips = 10000;

template <class F, class Make>
void check_round_trips(std::uint64_t seed, Make make) {
  testing::Rng rng(seed);
  for (int i = 0; i < kRoundTrips; ++i) {
    const F sent = make(rng);
    const Bytes bytes = testing::encoded(sent);
    ASSERT_EQ(bytes.size(), kFrameSize_B<F>);

    F typed{};
    ASSERT_EQ(decode(bytes.data(), bytes.size(), typed), DecodeReason::kOk);
    ASSERT_EQ(typed, sent);

    AnyFrame any{};
    ASSERT_EQ(decode_any(bytes.data(), bytes.size(), any), DecodeReason::kOk);
    ASSERT_EQ(any.kind, F::kKind);
    Bytes again(kWireMaxFrame_B);
    again.resize(encode(any, again.data(), again.size()));
    ASSERT_EQ(again, bytes) << "decoded frame does not re-encode to its bytes";
  }
}

TEST(WireFrames, SensorRoundTrip) {
  check_round_trips<SensorFrame>(1, testing::random_sensor);
}
TEST(WireFrames, CommandRoundTrip) {
  check_round_trips<CommandFrame>(2, testing::random_command);
}
TEST(WireFrames, TelemetryRoundTrip) {
  check_round_trips<TelemetryFrame>(3, testing::random_telemetry);
}
TEST(WireFrames, EventRoundTrip) {
  check_round_trips<EventFrame>(4, testing::random_event);
}
TEST(WireFrames, ControlRoundTrip) {
  check_round_trips<ControlFrame>(5, testing::random_control);
}

TEST(WireFrames, PortSnapshotRoundTrip) {
  check_round_trips<PortSnapshotFrame>(8, testing::random_port_snapshot);
}
TEST(WireFrames, PortWriteRoundTrip) {
  check_round_trips<PortWriteFrame>(9, testing::random_port_write);
}

TEST(WireFrames, SizesMatchTheProtocol) {
  EXPECT_EQ(kFrameSize_B<SensorFrame>, 166U);
  EXPECT_EQ(kFrameSize_B<CommandFrame>, 66U);
  EXPECT_EQ(kFrameSize_B<TelemetryFrame>, 265U);
  EXPECT_EQ(kFrameSize_B<EventFrame>, 86U);
  EXPECT_EQ(kFrameSize_B<ControlFrame>, 39U);
  EXPECT_EQ(kFrameSize_B<PortSnapshotFrame>, 144U);
  EXPECT_EQ(kFrameSize_B<PortWriteFrame>, 100U);
  EXPECT_EQ(kWireMaxFrame_B, 265U);
}

TEST(WireFrames, DecodeAnyTellsTheKindOfAMixedStream) {
  testing::Rng rng(6);
  int seen[kFrameKindLast + 1] = {};
  for (int i = 0; i < 7000; ++i) {
    const AnyFrame sent = testing::random_any(rng);
    Bytes bytes(kWireMaxFrame_B);
    bytes.resize(encode(sent, bytes.data(), bytes.size()));
    AnyFrame got{};
    ASSERT_EQ(decode_any(bytes.data(), bytes.size(), got), DecodeReason::kOk);
    ASSERT_EQ(got.kind, sent.kind);
    ++seen[static_cast<int>(got.kind)];
  }
  for (int k = kFrameKindFirst; k <= kFrameKindLast; ++k) {
    EXPECT_GT(seen[k], 800) << "kind " << k;  // 7000 draws over 7 kinds: ~1000 each (sd ~30)
  }
}

TEST(WireFrames, EncodeRefusesTooSmallBufferWithoutWriting) {
  testing::Rng rng(7);
  const TelemetryFrame t = testing::random_telemetry(rng);
  Bytes out(kFrameSize_B<TelemetryFrame> - 1, 0xEE);
  EXPECT_EQ(encode(t, out.data(), out.size()), 0U);
  EXPECT_EQ(out, Bytes(out.size(), 0xEE));
  EXPECT_EQ(encode(t, nullptr, kWireMaxFrame_B), 0U);
}

// Whatever the decoder would reject, the encoder refuses to send.
TEST(WireFrames, EncodeRefusesOutOfRangeFields) {
  Bytes out(kWireMaxFrame_B);
  SensorFrame s{};
  s.n_joints = kWireMaxJoints + 1;
  EXPECT_EQ(encode(s, out.data(), out.size()), 0U);
  s = SensorFrame{};
  s.n_joints = 6;
  s.q_urad[6] = 1;  // joint 6 of a 6-joint robot does not exist
  EXPECT_EQ(encode(s, out.data(), out.size()), 0U);
  s = SensorFrame{};
  s.n_joints = 6;
  s.din = 1U << (kDinAmpOkShift + 6);
  EXPECT_EQ(encode(s, out.data(), out.size()), 0U);

  CommandFrame c{};
  c.n_joints = 3;
  c.amp_enable_mask = 0x08;
  EXPECT_EQ(encode(c, out.data(), out.size()), 0U);
  c = CommandFrame{};
  c.mode = static_cast<CommandMode>(2);
  EXPECT_EQ(encode(c, out.data(), out.size()), 0U);

  EventFrame e{};
  e.text[3] = 'x';  // text after a NUL
  EXPECT_EQ(encode(e, out.data(), out.size()), 0U);
  e = EventFrame{};
  e.text.fill('a');  // no terminating NUL
  EXPECT_EQ(encode(e, out.data(), out.size()), 0U);
  e = EventFrame{};
  e.n_values = 1;
  e.units[1] = WireUnit::mN;  // unit for an unused value
  EXPECT_EQ(encode(e, out.data(), out.size()), 0U);

  ControlFrame k{};
  k.command = ControlCommand::kArm;
  k.tool_id = 3;  // a stray argument
  EXPECT_EQ(encode(k, out.data(), out.size()), 0U);
  EXPECT_EQ(encode(ControlFrame{.command = static_cast<ControlCommand>(0)}, out.data(), out.size()),
            0U);
}

TEST(WireFrames, EventTextIsCutAndPadded) {
  EventFrame e{};
  set_event_text(e, "joint 3 over speed");
  EXPECT_EQ(std::string(e.text.data()), "joint 3 over speed");
  set_event_text(e, "a text that is much longer than the thirty-one characters allowed");
  EXPECT_EQ(std::string(e.text.data()).size(), kEventTextMax_chars);
  EXPECT_EQ(e.text.back(), '\0');
  set_event_text(e, "");
  EXPECT_EQ(e.text, (std::array<char, kEventText_B>{}));
  Bytes out(kWireMaxFrame_B);
  set_event_text(e, "short");
  EXPECT_EQ(encode(e, out.data(), out.size()), kFrameSize_B<EventFrame>);
}

TEST(WireFrames, ReasonsHaveDistinctNames) {
  std::set<std::string> names;
  for (int r = 0; r <= kDecodeReasonLast; ++r) {
    names.insert(to_string(static_cast<DecodeReason>(r)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kDecodeReasonLast + 1));
  EXPECT_EQ(names.count("invalid reason"), 0U);
  EXPECT_STREQ(to_string(DecodeReason::kBadCrc), "bad crc");
}

TEST(WireFrames, UnitsHaveDistinctNames) {
  std::set<std::string> names;
  for (int u = 0; u <= kWireUnitLast; ++u) {
    names.insert(unit_name(static_cast<WireUnit>(u)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kWireUnitLast + 1));
  EXPECT_EQ(names.count("?"), 0U);
}

}  // namespace
}  // namespace haptos::wire
