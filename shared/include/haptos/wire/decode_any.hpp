// decode_any: decodes a buffer of unknown kind and says which kind arrived; for links that carry
// several kinds (the firmware hears SensorFrames and ControlFrames on one socket, the host hears
// TelemetryFrames and EventFrames, a recorder may see every kind).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "haptos/wire/command_frame.hpp"
#include "haptos/wire/control_frame.hpp"
#include "haptos/wire/decode_reason.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"
#include "haptos/wire/protocol.hpp"
#include "haptos/wire/sensor_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::wire {

static_assert(WireFrame<SensorFrame> && WireFrame<CommandFrame> && WireFrame<TelemetryFrame> &&
              WireFrame<EventFrame> && WireFrame<ControlFrame> &&
              WireFrame<PortSnapshotFrame> && WireFrame<PortWriteFrame>);

// One frame of any kind; `kind` says which member is active. A union keeps it at the size of the
// largest kind, so it can live on an MCU stack.
struct AnyFrame {
  FrameKind kind = FrameKind::kSensor;
  union {
    SensorFrame sensor;
    CommandFrame command;
    TelemetryFrame telemetry;
    EventFrame event;
    ControlFrame control;
    PortSnapshotFrame port_snapshot;
    PortWriteFrame port_write;
  };

  constexpr AnyFrame() : sensor{} {}
};

// Makes f the active member of a.
template <WireFrame F>
constexpr void store(AnyFrame& a, const F& f) {
  a.kind = F::kKind;
  if constexpr (std::is_same_v<F, SensorFrame>) {
    a.sensor = f;
  } else if constexpr (std::is_same_v<F, CommandFrame>) {
    a.command = f;
  } else if constexpr (std::is_same_v<F, TelemetryFrame>) {
    a.telemetry = f;
  } else if constexpr (std::is_same_v<F, EventFrame>) {
    a.event = f;
  } else if constexpr (std::is_same_v<F, ControlFrame>) {
    a.control = f;
  } else if constexpr (std::is_same_v<F, PortSnapshotFrame>) {
    a.port_snapshot = f;
  } else {
    static_assert(std::is_same_v<F, PortWriteFrame>);
    a.port_write = f;
  }
}

namespace detail {

template <WireFrame F>
constexpr DecodeReason decode_into(const std::uint8_t* p, const FrameHeader& h, AnyFrame& out) {
  F frame{};
  const DecodeReason reason = decode_payload(p, h, frame);
  if (reason == DecodeReason::kOk) {
    store(out, frame);
  }
  return reason;
}

}  // namespace detail

// Decodes p[0..n) as whichever kind its header names; out is untouched unless the result is kOk.
constexpr DecodeReason decode_any(const std::uint8_t* p, std::size_t n, AnyFrame& out) {
  FrameHeader h{};
  const DecodeReason envelope = check_envelope(p, n, h);
  if (envelope != DecodeReason::kOk) {
    return envelope;
  }
  switch (static_cast<FrameKind>(h.kind)) {
    case FrameKind::kSensor:
      return detail::decode_into<SensorFrame>(p, h, out);
    case FrameKind::kCommand:
      return detail::decode_into<CommandFrame>(p, h, out);
    case FrameKind::kTelemetry:
      return detail::decode_into<TelemetryFrame>(p, h, out);
    case FrameKind::kEvent:
      return detail::decode_into<EventFrame>(p, h, out);
    case FrameKind::kControl:
      return detail::decode_into<ControlFrame>(p, h, out);
    case FrameKind::kPortSnapshot:
      return detail::decode_into<PortSnapshotFrame>(p, h, out);
    case FrameKind::kPortWrite:
      return detail::decode_into<PortWriteFrame>(p, h, out);
  }
  return DecodeReason::kUnknownKind;  // unreachable: check_envelope accepted the kind
}

// Encodes the active member of a; same contract as encode(const F&, ...).
constexpr std::size_t encode(const AnyFrame& a, std::uint8_t* out, std::size_t out_cap_B) {
  switch (a.kind) {
    case FrameKind::kSensor:
      return encode(a.sensor, out, out_cap_B);
    case FrameKind::kCommand:
      return encode(a.command, out, out_cap_B);
    case FrameKind::kTelemetry:
      return encode(a.telemetry, out, out_cap_B);
    case FrameKind::kEvent:
      return encode(a.event, out, out_cap_B);
    case FrameKind::kControl:
      return encode(a.control, out, out_cap_B);
    case FrameKind::kPortSnapshot:
      return encode(a.port_snapshot, out, out_cap_B);
    case FrameKind::kPortWrite:
      return encode(a.port_write, out, out_cap_B);
  }
  return 0;
}

}  // namespace haptos::wire
