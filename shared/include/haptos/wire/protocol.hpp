// The wire protocol's fixed numbers: magic, version, frame kinds and their sizes.
//
// Every frame is   header (kHeader_B) | payload (fixed per kind) | CRC-32C (kCrc_B)
// and all multi-byte fields are little-endian. The byte-exact layout of every kind is tabled in
// README.md beside this file; tests/unit/shared/wire checks that table against the code.
//
// Versioning: any change to a layout, a size, an enum value or a defined bit bumps kWireVersion.
// A decoder accepts exactly its own version, so mixed builds fail loudly instead of misreading.
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::wire {

inline constexpr std::uint16_t kWireMagic = 0x5448;  // bytes 'H' 'T' on the wire (little-endian)
inline constexpr std::uint8_t kWireVersion = 2;  // 2: PortSnapshot and PortWrite kinds

// Joint arrays are always this long on the wire; n_joints says how many entries are used.
inline constexpr std::size_t kWireMaxJoints = 8;
// Cartesian vectors (force, torque): x, y, z.
inline constexpr std::size_t kWireAxes = 3;

// Values start at 1 so that a zeroed buffer never carries a valid kind.
enum class FrameKind : std::uint8_t {
  kSensor = 1,     // board -> firmware
  kCommand = 2,    // firmware -> board
  kTelemetry = 3,  // firmware -> host
  kEvent = 4,      // firmware -> host
  kControl = 5,    // host -> firmware
  kPortSnapshot = 6,  // sim board -> firmware: TRC004 read window + switches + F/T record
  kPortWrite = 7,     // firmware -> sim board: TRC004 register writes of one cycle
};
inline constexpr std::uint8_t kFrameKindFirst = 1;
inline constexpr std::uint8_t kFrameKindLast = 7;

// Header: magic u16, version u8, kind u8, payload length u16, sequence u32, sender time u64.
inline constexpr std::size_t kHeader_B = 18;
inline constexpr std::size_t kCrc_B = 4;

// Payload sizes of version 2; each frame's file static_asserts its field list against its number.
inline constexpr std::size_t kSensorPayload_B = 144;
inline constexpr std::size_t kCommandPayload_B = 44;
inline constexpr std::size_t kTelemetryPayload_B = 243;
inline constexpr std::size_t kEventPayload_B = 64;
inline constexpr std::size_t kControlPayload_B = 17;
inline constexpr std::size_t kPortSnapshotPayload_B = 122;
inline constexpr std::size_t kPortWritePayload_B = 78;

constexpr bool kind_known(std::uint8_t kind) {
  return kind >= kFrameKindFirst && kind <= kFrameKindLast;
}

// Payload size of a known kind; 0 for an unknown one.
constexpr std::size_t payload_size_B(std::uint8_t kind) {
  switch (kind) {
    case static_cast<std::uint8_t>(FrameKind::kSensor):
      return kSensorPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kCommand):
      return kCommandPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kTelemetry):
      return kTelemetryPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kEvent):
      return kEventPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kControl):
      return kControlPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kPortSnapshot):
      return kPortSnapshotPayload_B;
    case static_cast<std::uint8_t>(FrameKind::kPortWrite):
      return kPortWritePayload_B;
    default:
      return 0;
  }
}

constexpr std::size_t frame_size_B(std::size_t payload_B) {
  return kHeader_B + payload_B + kCrc_B;
}

// The largest payload of any kind: sizes every receive buffer.
inline constexpr std::size_t kWireMaxPayload_B = kTelemetryPayload_B;
inline constexpr std::size_t kWireMaxFrame_B = frame_size_B(kWireMaxPayload_B);
static_assert(kWireMaxPayload_B >= kSensorPayload_B && kWireMaxPayload_B >= kCommandPayload_B &&
              kWireMaxPayload_B >= kEventPayload_B && kWireMaxPayload_B >= kControlPayload_B &&
              kWireMaxPayload_B >= kPortSnapshotPayload_B &&
              kWireMaxPayload_B >= kPortWritePayload_B);
// The header's length field is a u16.
static_assert(kWireMaxPayload_B <= 0xFFFF);

}  // namespace haptos::wire
