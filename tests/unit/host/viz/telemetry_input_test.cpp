// Telemetry input of haptos-viz (host/viz replay.hpp, live.hpp): damaged, truncated, reordered
// and repeated recordings and datagrams are counted and survived, never fatal past the header.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "haptos/telemetry/recording.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/live.hpp"
#include "haptos/viz/replay.hpp"
#include "haptos/wire/frame_codec.hpp"

namespace haptos::viz {
namespace {

namespace fs = std::filesystem;
constexpr std::uint64_t kPeriod_ns = 1'000'000;  // a 1 kHz stream

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("haptos-viz-input-" + std::to_string(::getpid()) + "-" + name);
}

wire::TelemetryFrame telemetry(std::uint32_t seq) {
  wire::TelemetryFrame f;
  f.seq = seq;
  f.t_ns = seq * kPeriod_ns;
  f.cycle = seq;
  f.n_joints = 6;
  f.q_urad[0] = static_cast<std::int32_t>(seq);
  return f;
}

std::vector<std::uint8_t> bytes_of(const wire::TelemetryFrame& f) {
  std::vector<std::uint8_t> b(wire::kFrameSize_B<wire::TelemetryFrame>);
  b.resize(wire::encode(f, b.data(), b.size()));
  return b;
}

// Writes a recording of telemetry frames with the given seqs, in that order.
fs::path write_recording(const std::string& name, const std::vector<std::uint32_t>& seqs) {
  const fs::path path = scratch(name);
  telemetry::RecordingWriter writer(path);
  for (const std::uint32_t s : seqs) EXPECT_TRUE(writer.append_frame(s * kPeriod_ns, telemetry(s)));
  writer.commit();
  return path;
}

std::vector<char> read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_all(const fs::path& p, const std::vector<char>& data) {
  std::ofstream(p, std::ios::binary).write(data.data(), static_cast<std::streamsize>(data.size()));
}

constexpr std::size_t kRecord_B =
    telemetry::kRecordHeader_B + wire::kFrameSize_B<wire::TelemetryFrame>;

TEST(Replay, GoodRecordingInOrder) {
  const fs::path p = write_recording("good.htrec", {0, 1, 2, 3});
  const Replay r = load_replay(p);
  EXPECT_EQ(r.stats.telemetry, 4u);
  EXPECT_EQ(r.stats.damaged, 0u);
  EXPECT_EQ(r.duration_ns(), 3 * kPeriod_ns);
  // At 1.5 periods the state is the frame of period 1 (the last at or before that time).
  EXPECT_EQ(telemetry_at(r, kPeriod_ns * 3 / 2)->seq, 1u);
  EXPECT_EQ(telemetry_at(r, 100 * kPeriod_ns)->seq, 3u);
  fs::remove(p);
}

TEST(Replay, CorruptRecordIsSkippedAndCounted) {
  const fs::path p = write_recording("corrupt.htrec", {0, 1, 2, 3});
  std::vector<char> data = read_all(p);
  // One payload byte of the second record: its CRC no longer matches.
  data[telemetry::kRecordingHeader_B + kRecord_B + telemetry::kRecordHeader_B + 30] ^= 0x5A;
  write_all(p, data);
  const Replay r = load_replay(p);
  EXPECT_EQ(r.stats.telemetry, 3u);  // the frames before and after it survive
  EXPECT_EQ(r.stats.damaged, 1u);
  EXPECT_NE(r.stats.first_damage.find("does not decode"), std::string::npos) << r.stats.first_damage;
  EXPECT_NE(replay_summary(r).find("1 damaged"), std::string::npos);
  fs::remove(p);
}

TEST(Replay, TruncatedTailIsCounted) {
  const fs::path p = write_recording("truncated.htrec", {0, 1, 2});
  std::vector<char> data = read_all(p);
  data.resize(data.size() - 40);  // the last record loses its end
  write_all(p, data);
  const Replay r = load_replay(p);
  EXPECT_EQ(r.stats.telemetry, 2u);
  EXPECT_EQ(r.stats.damaged, 1u);
  EXPECT_NE(r.stats.first_damage.find("truncated"), std::string::npos);
  fs::remove(p);
}

TEST(Replay, GarbageLengthFieldEndsWithoutCrash) {
  const fs::path p = write_recording("garbage.htrec", {0, 1, 2, 3});
  std::vector<char> data = read_all(p);
  // The second record's length field claims more than any frame: the rest is unreadable.
  data[telemetry::kRecordingHeader_B + kRecord_B + 8] = static_cast<char>(0xFF);
  data[telemetry::kRecordingHeader_B + kRecord_B + 9] = static_cast<char>(0xFF);
  write_all(p, data);
  const Replay r = load_replay(p);
  EXPECT_GE(r.stats.telemetry, 1u);
  EXPECT_GE(r.stats.damaged, 1u);
  fs::remove(p);
}

TEST(Replay, OutOfOrderAndRepeatedFramesAreSortedAndDeduplicated) {
  const fs::path p = write_recording("reordered.htrec", {0, 2, 1, 3, 3, 5, 4});
  const Replay r = load_replay(p);
  ASSERT_EQ(r.telemetry.size(), 6u);
  for (std::size_t i = 0; i < r.telemetry.size(); ++i) EXPECT_EQ(r.telemetry[i].seq, i);
  EXPECT_EQ(r.stats.reordered, 2u);   // 1 after 2, 4 after 5
  EXPECT_EQ(r.stats.duplicates, 1u);  // the second 3
  fs::remove(p);
}

TEST(Replay, ForeignHeaderIsOneError) {
  const fs::path p = write_recording("version.htrec", {0});
  std::vector<char> data = read_all(p);
  data[10] = 99;  // wire version byte
  write_all(p, data);
  EXPECT_THROW(load_replay(p), telemetry::RecordingError);
  write_all(p, {'n', 'o', 't'});
  EXPECT_THROW(load_replay(p), telemetry::RecordingError);
  fs::remove(p);
}

TEST(LiveState, KeepsTheNewestBySeqAndCountsLossAndReordering) {
  LiveState s;
  for (const std::uint32_t seq : {10u, 11u, 14u, 12u, 14u, 15u}) {
    const std::vector<std::uint8_t> b = bytes_of(telemetry(seq));
    s.accept(b.data(), b.size());
  }
  ASSERT_TRUE(s.newest.has_value());
  EXPECT_EQ(s.newest->seq, 15u);
  EXPECT_EQ(s.stats.telemetry, 4u);  // 10, 11, 14, 15
  EXPECT_EQ(s.stats.stale, 2u);      // 12 late, 14 repeated
  EXPECT_EQ(s.stats.lost, 2u);       // 12 and 13 never became the state
}

TEST(LiveState, SeqWrapIsNewer) {
  LiveState s;
  for (const std::uint32_t seq : {0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u}) {
    const std::vector<std::uint8_t> b = bytes_of(telemetry(seq));
    s.accept(b.data(), b.size());
  }
  EXPECT_EQ(s.newest->seq, 1u);
  EXPECT_EQ(s.stats.stale, 0u);
}

TEST(LiveState, CorruptTruncatedAndForeignDatagramsAreCountedByReason) {
  LiveState s;
  std::vector<std::uint8_t> b = bytes_of(telemetry(7));
  std::vector<std::uint8_t> corrupt = b;
  corrupt[40] ^= 0x01;
  EXPECT_FALSE(s.accept(corrupt.data(), corrupt.size()));
  EXPECT_FALSE(s.accept(b.data(), b.size() / 2));
  std::vector<std::uint8_t> version = b;
  version[2] = 77;  // header version byte
  EXPECT_FALSE(s.accept(version.data(), version.size()));
  EXPECT_FALSE(s.accept(nullptr, 0));
  EXPECT_EQ(s.stats.rejected, 4u);
  EXPECT_FALSE(s.newest.has_value());
  EXPECT_TRUE(s.accept(b.data(), b.size()));
  const std::string line = live_summary(s.stats);
  EXPECT_NE(line.find("4 rejected ("), std::string::npos) << line;
}

TEST(LiveSubscriber, ReceivesOverLoopbackWithoutBlocking) {
  LiveSubscriber sub("udp://127.0.0.1:0");
  EXPECT_FALSE(sub.poll(0));  // nothing queued: returns at once
  boards::sim_link::UdpAddress peer{};
  boards::sim_link::ErrorText error{};
  ASSERT_TRUE(boards::sim_link::parse_udp_url(
      ("udp://127.0.0.1:" + std::to_string(sub.port())).c_str(), false, peer, error));
  boards::sim_link::UdpSocket tx;
  ASSERT_EQ(boards::sim_link::udp_connect(tx, peer), boards::sim_link::UdpResult::kOk);
  for (const std::uint32_t seq : {3u, 1u, 2u}) {
    ASSERT_EQ(boards::sim_link::send_frame(tx, telemetry(seq)), boards::sim_link::UdpResult::kOk);
  }
  constexpr std::uint64_t kWait_ns = 500'000'000;  // loopback delivers in microseconds
  EXPECT_TRUE(sub.poll(kWait_ns));
  EXPECT_EQ(sub.state().newest->seq, 3u);
  boards::sim_link::udp_close(tx);
  EXPECT_THROW(LiveSubscriber("tcp://x"), VizError);
}

}  // namespace
}  // namespace haptos::viz
