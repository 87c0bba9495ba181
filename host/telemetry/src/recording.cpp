// .htrec reading and writing (recording.hpp; layout in host/telemetry/README.md).
#include "haptos/telemetry/recording.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace haptos::telemetry {
namespace {

constexpr std::size_t kMagicOffset_B = 0;
constexpr std::size_t kVersionOffset_B = 8;
constexpr std::size_t kWireVersionOffset_B = 10;
constexpr std::size_t kFlagsOffset_B = 11;  // u8 + u32 reserved: zero in version 1
constexpr std::size_t kTimeOffset_B = 0;    // within a record header
constexpr std::size_t kLengthOffset_B = 8;
constexpr unsigned kBitsPerByte = 8;
constexpr unsigned kByteMask = 0xFFU;

void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & kByteMask);
  p[1] = static_cast<std::uint8_t>(v >> kBitsPerByte);
}

std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << kBitsPerByte));
}

void put_u64(std::uint8_t* p, std::uint64_t v) {
  for (std::size_t i = 0; i < sizeof(v); ++i) {
    p[i] = static_cast<std::uint8_t>((v >> (kBitsPerByte * i)) & kByteMask);
  }
}

std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < sizeof(v); ++i) {
    v |= static_cast<std::uint64_t>(p[i]) << (kBitsPerByte * i);
  }
  return v;
}

std::string name_of(const std::filesystem::path& path) {
  return path.string();
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw RecordingError(name_of(path) + ": " + what);
}

}  // namespace

RecordingWriter::RecordingWriter(std::filesystem::path path) : path_(std::move(path)) {
  tmp_path_ = path_;
  tmp_path_ += ".tmp";
  const std::filesystem::path parent = path_.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      fail(parent, "cannot create directory: " + ec.message());
    }
  }
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    fail(tmp_path_, std::string("cannot create: ") + std::strerror(errno));
  }
  std::array<std::uint8_t, kRecordingHeader_B> header{};
  std::memcpy(header.data() + kMagicOffset_B, kRecordingMagic.data(), kRecordingMagic.size());
  put_u16(header.data() + kVersionOffset_B, kRecordingVersion);
  header[kWireVersionOffset_B] = wire::kWireVersion;
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size()) {
    std::fclose(file_);
    file_ = nullptr;
    std::filesystem::remove(tmp_path_);
    fail(tmp_path_, "cannot write the header");
  }
  bytes_ = header.size();
}

RecordingWriter::~RecordingWriter() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);  // never leave a half-written recording behind
  }
}

bool RecordingWriter::append(std::uint64_t t_rx_ns, const std::uint8_t* frame, std::size_t n_B) {
  if (file_ == nullptr) {
    fail(path_, "append after commit");
  }
  wire::AnyFrame decoded{};
  if (frame == nullptr || wire::decode_any(frame, n_B, decoded) != wire::DecodeReason::kOk) {
    return false;
  }
  std::array<std::uint8_t, kRecordHeader_B> header{};
  put_u64(header.data() + kTimeOffset_B, t_rx_ns);
  put_u16(header.data() + kLengthOffset_B, static_cast<std::uint16_t>(n_B));
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() ||
      std::fwrite(frame, 1, n_B, file_) != n_B) {
    fail(tmp_path_, std::string("write failed: ") + std::strerror(errno));
  }
  ++frames_;
  bytes_ += header.size() + n_B;
  return true;
}

void RecordingWriter::commit() {
  if (file_ == nullptr) {
    fail(path_, "commit twice");
  }
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    std::filesystem::remove(tmp_path_);
    fail(tmp_path_, "cannot flush the recording");
  }
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_path_);
    fail(path_, "cannot rename the temp file into place: " + ec.message());
  }
}

RecordingReader::RecordingReader(std::filesystem::path path) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "rb");
  if (file_ == nullptr) {
    fail(path_, std::string("cannot open: ") + std::strerror(errno));
  }
  std::array<std::uint8_t, kRecordingHeader_B> header{};
  const std::size_t got = std::fread(header.data(), 1, header.size(), file_);
  if (got < kRecordingMagic.size() ||
      std::memcmp(header.data(), kRecordingMagic.data(), kRecordingMagic.size()) != 0) {
    std::fclose(file_);
    file_ = nullptr;
    fail(path_, "not a haptos recording (bad magic at byte 0)");
  }
  if (got < header.size()) {
    std::fclose(file_);
    file_ = nullptr;
    fail(path_, "truncated header at byte " + std::to_string(got));
  }
  const std::uint16_t version = get_u16(header.data() + kVersionOffset_B);
  if (version != kRecordingVersion) {
    std::fclose(file_);
    file_ = nullptr;
    fail(path_, "recording format version " + std::to_string(version) + " at byte " +
                    std::to_string(kVersionOffset_B) + ", this build reads " +
                    std::to_string(kRecordingVersion));
  }
  wire_version_ = header[kWireVersionOffset_B];
  if (wire_version_ != wire::kWireVersion) {
    std::fclose(file_);
    file_ = nullptr;
    fail(path_, "recorded with wire protocol version " + std::to_string(wire_version_) + " (byte " +
                    std::to_string(kWireVersionOffset_B) + "), this build reads " +
                    std::to_string(wire::kWireVersion));
  }
  for (std::size_t i = kFlagsOffset_B; i < header.size(); ++i) {
    if (header[i] != 0) {
      std::fclose(file_);
      file_ = nullptr;
      fail(path_, "reserved header byte " + std::to_string(i) + " is not zero");
    }
  }
  offset_B_ = header.size();
}

RecordingReader::~RecordingReader() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
}

bool RecordingReader::next(RecordedFrame& out) {
  std::array<std::uint8_t, kRecordHeader_B> header{};
  const std::size_t got = std::fread(header.data(), 1, header.size(), file_);
  if (got == 0 && std::feof(file_) != 0) {
    return false;
  }
  if (got < header.size()) {
    fail(path_, "truncated record header at byte " + std::to_string(offset_B_) + " (" +
                    std::to_string(got) + " of " + std::to_string(header.size()) + " bytes)");
  }
  const std::uint16_t n_B = get_u16(header.data() + kLengthOffset_B);
  if (n_B > wire::kWireMaxFrame_B) {
    fail(path_, "record at byte " + std::to_string(offset_B_) + " claims " + std::to_string(n_B) +
                    " bytes, a wire frame has at most " + std::to_string(wire::kWireMaxFrame_B));
  }
  RecordedFrame record{};
  record.t_rx_ns = get_u64(header.data() + kTimeOffset_B);
  record.offset_B = offset_B_;
  record.bytes.resize(n_B);
  const std::size_t body = std::fread(record.bytes.data(), 1, n_B, file_);
  if (body < n_B) {
    fail(path_, "truncated frame in record at byte " + std::to_string(offset_B_) + " (" +
                    std::to_string(body) + " of " + std::to_string(n_B) + " bytes)");
  }
  const wire::DecodeReason reason = wire::decode_any(record.bytes.data(), n_B, record.frame);
  if (reason != wire::DecodeReason::kOk) {
    fail(path_, "frame in record at byte " + std::to_string(offset_B_) +
                    " does not decode: " + wire::to_string(reason));
  }
  offset_B_ += header.size() + n_B;
  out = std::move(record);
  return true;
}

std::vector<RecordedFrame> read_recording(const std::filesystem::path& path) {
  RecordingReader reader(path);
  std::vector<RecordedFrame> frames;
  RecordedFrame frame;
  while (reader.next(frame)) {
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace haptos::telemetry
