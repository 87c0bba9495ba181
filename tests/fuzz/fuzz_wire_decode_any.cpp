// decode_any on arbitrary bytes: never crashes or reads outside the input, and whatever it accepts
// re-encodes to exactly the same bytes (one byte string per frame), agreeing with the typed
// decoder.
//
// Random bytes rarely pass the CRC, which would leave the field checks behind it unexplored, so
// each input is also tried with its trailer rewritten to the correct CRC-32C.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "haptos/wire/wire.hpp"

namespace {

using namespace haptos::wire;
using haptos::fuzz::require;

template <class F>
void check_typed(const std::uint8_t* data, std::size_t size, const F& expected) {
  F typed{};
  require(decode(data, size, typed) == DecodeReason::kOk,
          "typed decoder rejects what decode_any accepts");
  require(typed == expected, "typed decoder and decode_any disagree");
}

void check(const std::uint8_t* data, std::size_t size) {
  AnyFrame frame{};
  const DecodeReason reason = decode_any(data, size, frame);
  require(static_cast<std::uint8_t>(reason) <= kDecodeReasonLast, "reason out of range");
  if (reason != DecodeReason::kOk) {
    return;
  }
  std::array<std::uint8_t, kWireMaxFrame_B> again{};
  const std::size_t n = encode(frame, again.data(), again.size());
  require(n == size, "re-encoded size differs");
  require(std::memcmp(again.data(), data, size) == 0, "re-encoded bytes differ");
  switch (frame.kind) {
    case FrameKind::kSensor:
      check_typed(data, size, frame.sensor);
      break;
    case FrameKind::kCommand:
      check_typed(data, size, frame.command);
      break;
    case FrameKind::kTelemetry:
      check_typed(data, size, frame.telemetry);
      break;
    case FrameKind::kEvent:
      check_typed(data, size, frame.event);
      break;
    case FrameKind::kControl:
      check_typed(data, size, frame.control);
      break;
    case FrameKind::kPortSnapshot:
      check_typed(data, size, frame.port_snapshot);
      break;
    case FrameKind::kPortWrite:
      check_typed(data, size, frame.port_write);
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  check(data, size);
  if (size >= kHeader_B + kCrc_B && size <= kWireMaxFrame_B) {
    std::array<std::uint8_t, kWireMaxFrame_B> fixed{};
    std::memcpy(fixed.data(), data, size);
    ByteWriter trailer{fixed.data(), size - kCrc_B};
    trailer.put(crc32c(fixed.data(), size - kCrc_B));
    check(fixed.data(), size);
  }
  return 0;
}
