// The .htrec recording file (host/telemetry/README.md has the byte layout): a 16-byte header
// (magic, format version, wire version), then one record per wire frame: receive time, length,
// the frame's bytes exactly as they came off the link. Only frames that decode are written.
//
// RecordingWriter writes to "<path>.tmp" and renames it to <path> in commit(), so a reader never
// sees a half-written file; a writer destroyed without commit() removes its temp file.
// RecordingReader reads one record at a time and names the byte offset of anything wrong.
// Host code: throws RecordingError (a std::runtime_error with a one-line message).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "haptos/wire/decode_any.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "haptos/wire/protocol.hpp"

namespace haptos::telemetry {

// "HTREC" then 0x1A 0x0A 0x00: stops `type`/text-mode transfers early, like PNG's signature.
inline constexpr std::array<std::uint8_t, 8> kRecordingMagic = {0x48, 0x54, 0x52, 0x45,
                                                                0x43, 0x1A, 0x0A, 0x00};
inline constexpr std::uint16_t kRecordingVersion = 1;
inline constexpr std::size_t kRecordingHeader_B = 16;
// Per record: t_rx_ns u64, frame_len_B u16, then the frame.
inline constexpr std::size_t kRecordHeader_B = 10;

class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One record as read back.
struct RecordedFrame {
  std::uint64_t t_rx_ns = 0;        // receiver's clock when the frame arrived (writer's choice)
  std::uint64_t offset_B = 0;       // byte offset of the record in the file
  std::vector<std::uint8_t> bytes;  // the frame exactly as received
  wire::AnyFrame frame{};           // its decoded content
};

class RecordingWriter {
 public:
  // Creates "<path>.tmp" (and the parent directory); throws RecordingError when it cannot.
  explicit RecordingWriter(std::filesystem::path path);
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  ~RecordingWriter();

  // Appends one received frame if it decodes; false (nothing written) otherwise.
  bool append(std::uint64_t t_rx_ns, const std::uint8_t* frame, std::size_t n_B);
  // Encodes f and appends it; false if the encoder refuses f.
  template <wire::WireFrame F>
  bool append_frame(std::uint64_t t_rx_ns, const F& f) {
    std::array<std::uint8_t, wire::kFrameSize_B<F>> buf{};
    const std::size_t n_B = wire::encode(f, buf.data(), buf.size());
    return n_B != 0 && append(t_rx_ns, buf.data(), n_B);
  }
  // Flushes, closes and renames the temp file to the final path; throws RecordingError on
  // failure. Appending after commit() throws.
  void commit();

  [[nodiscard]] std::uint64_t frames() const noexcept { return frames_; }
  [[nodiscard]] std::uint64_t bytes() const noexcept { return bytes_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  std::FILE* file_ = nullptr;
  std::uint64_t frames_ = 0;
  std::uint64_t bytes_ = 0;
};

class RecordingReader {
 public:
  // Opens and checks the header; throws RecordingError naming the file and what is wrong.
  explicit RecordingReader(std::filesystem::path path);
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;
  ~RecordingReader();

  // The next record, or false at a clean end of file. Throws RecordingError
  // ("<file>: truncated record at byte N", "... frame at byte N does not decode: bad crc") on a
  // damaged file.
  bool next(RecordedFrame& out);

  [[nodiscard]] std::uint8_t wire_version() const noexcept { return wire_version_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_B_ = 0;
  std::uint8_t wire_version_ = 0;
};

// Reads a whole recording (convenience for tests and small files).
[[nodiscard]] std::vector<RecordedFrame> read_recording(const std::filesystem::path& path);

}  // namespace haptos::telemetry
