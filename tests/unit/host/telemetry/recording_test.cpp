// .htrec: write/read round trip (bytes and decoded frames identical), only decodable frames
// written, the temp-file rule (no file until commit, none left without it), and the byte offset
// named for each kind of damage.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "haptos/telemetry/recording.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::telemetry {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / name;
  fs::remove(p);
  return p;
}

wire::TelemetryFrame telemetry(std::uint32_t seq) {
  wire::TelemetryFrame t{};
  t.seq = seq;
  t.t_ns = seq * 1'000'000ULL;
  t.cycle = seq * 10ULL;
  t.n_joints = 6;
  t.q_urad[2] = -1'570'796;
  t.compute_ns = 4321;
  return t;
}

wire::EventFrame event() {
  wire::EventFrame e{};
  e.seq = 1;
  e.cycle = 77;
  e.code = 104;
  e.severity = wire::Severity::kInfo;
  e.n_values = 1;
  e.values[0] = 12345;
  e.units[0] = wire::WireUnit::urad;
  wire::set_event_text(e, "ping \"pong\"");
  return e;
}

// Three records: telemetry (16 + 10 + 265 B), event, control.
fs::path write_sample(const std::string& name) {
  const fs::path path = temp_file(name);
  RecordingWriter writer(path);
  EXPECT_TRUE(writer.append_frame(100, telemetry(1)));
  EXPECT_TRUE(writer.append_frame(200, event()));
  wire::ControlFrame c{};
  c.command = wire::ControlCommand::kArm;
  EXPECT_TRUE(writer.append_frame(300, c));
  EXPECT_EQ(writer.frames(), 3U);
  writer.commit();
  return path;
}

constexpr std::uint64_t kSecondRecord_B =
    kRecordingHeader_B + kRecordHeader_B + wire::kFrameSize_B<wire::TelemetryFrame>;

TEST(Recording, RoundTripKeepsBytesTimesAndFrames) {
  const fs::path path = write_sample("roundtrip.htrec");
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const std::vector<RecordedFrame> frames = read_recording(path);
  ASSERT_EQ(frames.size(), 3U);
  EXPECT_EQ(frames[0].t_rx_ns, 100U);
  EXPECT_EQ(frames[0].offset_B, kRecordingHeader_B);
  ASSERT_EQ(frames[0].frame.kind, wire::FrameKind::kTelemetry);
  EXPECT_EQ(frames[0].frame.telemetry, telemetry(1));
  EXPECT_EQ(frames[0].bytes.size(), wire::kFrameSize_B<wire::TelemetryFrame>);
  EXPECT_EQ(frames[1].offset_B, kSecondRecord_B);
  ASSERT_EQ(frames[1].frame.kind, wire::FrameKind::kEvent);
  EXPECT_EQ(frames[1].frame.event, event());
  EXPECT_EQ(frames[2].frame.kind, wire::FrameKind::kControl);
  EXPECT_EQ(fs::file_size(path), kSecondRecord_B + 2 * kRecordHeader_B +
                                     wire::kFrameSize_B<wire::EventFrame> +
                                     wire::kFrameSize_B<wire::ControlFrame>);
}

TEST(Recording, OnlyDecodableFramesAreWritten) {
  const fs::path path = temp_file("filtered.htrec");
  RecordingWriter writer(path);
  std::array<std::uint8_t, wire::kFrameSize_B<wire::TelemetryFrame>> bytes{};
  ASSERT_EQ(wire::encode(telemetry(5), bytes.data(), bytes.size()), bytes.size());
  bytes[30] ^= 0x80;  // one flipped bit: bad CRC
  EXPECT_FALSE(writer.append(1, bytes.data(), bytes.size()));
  EXPECT_FALSE(writer.append(1, bytes.data(), 3));
  EXPECT_EQ(writer.frames(), 0U);
  writer.commit();
  EXPECT_TRUE(read_recording(path).empty());
}

TEST(Recording, NothingAppearsUntilCommitAndNothingStaysWithoutIt) {
  const fs::path path = temp_file("uncommitted.htrec");
  {
    RecordingWriter writer(path);
    EXPECT_TRUE(writer.append_frame(1, telemetry(1)));
    EXPECT_FALSE(fs::exists(path)) << "the recording appears only at commit()";
    EXPECT_TRUE(fs::exists(path.string() + ".tmp"));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp")) << "no half-written file left behind";
}

std::string read_error(const fs::path& path) {
  try {
    static_cast<void>(read_recording(path));
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "";
}

fs::path truncated_copy(const fs::path& from, const std::string& name, std::uintmax_t size_B) {
  const fs::path to = temp_file(name);
  fs::copy_file(from, to);
  fs::resize_file(to, size_B);
  return to;
}

TEST(Recording, TruncationNamesTheRecordOffset) {
  const fs::path good = write_sample("good.htrec");
  const std::string in_header = read_error(truncated_copy(good, "t1.htrec", kSecondRecord_B + 4));
  EXPECT_NE(in_header.find("truncated record header at byte " + std::to_string(kSecondRecord_B) +
                           " (4 of 10 bytes)"),
            std::string::npos)
      << in_header;
  const std::string in_frame = read_error(truncated_copy(good, "t2.htrec", kSecondRecord_B + 20));
  EXPECT_NE(in_frame.find("truncated frame in record at byte " + std::to_string(kSecondRecord_B) +
                          " (10 of 86 bytes)"),
            std::string::npos)
      << in_frame;
  const std::string header = read_error(truncated_copy(good, "t3.htrec", 12));
  EXPECT_NE(header.find("truncated header at byte 12"), std::string::npos) << header;
  EXPECT_EQ(read_error(truncated_copy(good, "t4.htrec", kSecondRecord_B)), "")
      << "a cut between records is a shorter, valid recording";
}

TEST(Recording, DamageNamesTheRecordOffset) {
  const fs::path good = write_sample("good2.htrec");
  const fs::path bad = temp_file("flipped.htrec");
  fs::copy_file(good, bad);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(kSecondRecord_B + kRecordHeader_B + 40));
    f.put('\x5A');
  }
  const std::string error = read_error(bad);
  EXPECT_NE(error.find("frame in record at byte " + std::to_string(kSecondRecord_B) +
                       " does not decode: bad crc"),
            std::string::npos)
      << error;
}

TEST(Recording, ForeignFilesAreRefused) {
  const fs::path text = temp_file("text.htrec");
  std::ofstream(text) << "time,q\n0,1\n";
  EXPECT_NE(read_error(text).find("not a haptos recording (bad magic at byte 0)"),
            std::string::npos);
  EXPECT_NE(read_error(temp_file("absent.htrec")).find("cannot open"), std::string::npos);

  const fs::path future = temp_file("future.htrec");
  fs::copy_file(write_sample("good3.htrec"), future);
  {
    std::fstream f(future, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    f.put('\x09');
  }
  EXPECT_NE(read_error(future).find("recording format version 9 at byte 8"), std::string::npos)
      << read_error(future);
}

}  // namespace
}  // namespace haptos::telemetry
