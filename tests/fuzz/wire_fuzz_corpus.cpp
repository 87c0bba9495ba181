// Writes the seed corpora of the wire fuzz targets (run at build time, fixed seed):
//   <dir>/decode_any/   valid frames of every kind with random contents, one per file
//   <dir>/cobs_stream/  byte streams: stream-encoded frames, with line noise, cuts and overruns
// Generating them from the encoders keeps the seeds valid whenever the protocol changes.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "haptos/wire/wire.hpp"
#include "wire_random.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;
using namespace haptos::wire;

constexpr std::uint64_t kSeed = 20240601;
constexpr int kFramesPerKind = 4;
constexpr int kStreams = 8;
constexpr int kFramesPerStream = 6;

void write(const std::filesystem::path& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

Bytes frame_bytes(const AnyFrame& f) {
  Bytes b(kWireMaxFrame_B);
  b.resize(encode(f, b.data(), b.size()));
  return b;
}

Bytes stream_bytes(const Bytes& frame) {
  Bytes b(kStreamMaxEncoded_B);
  b.resize(stream_encode(frame.data(), frame.size(), b.data(), b.size()));
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  const std::filesystem::path root(argv[1]);
  const std::filesystem::path frames_dir = root / "decode_any";
  const std::filesystem::path streams_dir = root / "cobs_stream";
  std::filesystem::create_directories(frames_dir);
  std::filesystem::create_directories(streams_dir);

  haptos::wire::testing::Rng rng(kSeed);
  int n_frames = 0;
  for (int i = 0; i < kFramesPerKind; ++i) {
    AnyFrame f{};
    store(f, haptos::wire::testing::random_sensor(rng));
    write(frames_dir / ("sensor_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_command(rng));
    write(frames_dir / ("command_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_telemetry(rng));
    write(frames_dir / ("telemetry_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_event(rng));
    write(frames_dir / ("event_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_control(rng));
    write(frames_dir / ("control_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_port_snapshot(rng));
    write(frames_dir / ("port_snapshot_" + std::to_string(i)), frame_bytes(f));
    store(f, haptos::wire::testing::random_port_write(rng));
    write(frames_dir / ("port_write_" + std::to_string(i)), frame_bytes(f));
    n_frames += 7;
  }

  for (int s = 0; s < kStreams; ++s) {
    Bytes stream;
    for (int k = 0; k < kFramesPerStream; ++k) {
      const Bytes frame = frame_bytes(haptos::wire::testing::random_any(rng));
      Bytes line = stream_bytes(frame);
      switch ((s + k) % 4) {
        case 1:  // noise before the frame
          for (int g = 0; g < 20; ++g) {
            stream.push_back(static_cast<std::uint8_t>(rng()));
          }
          break;
        case 2:  // the frame is cut short
          line.resize(line.size() / 2);
          break;
        case 3:  // a run of non-zero bytes longer than any frame
          stream.insert(stream.end(), kWireMaxFrame_B + 8, 0x5A);
          break;
        default:
          break;
      }
      stream.insert(stream.end(), line.begin(), line.end());
    }
    write(streams_dir / ("stream_" + std::to_string(s)), stream);
  }
  std::printf("wire corpus: %d frames, %d streams in %s\n", n_frames, kStreams,
              root.string().c_str());
  return 0;
}
