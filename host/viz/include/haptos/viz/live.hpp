// Live telemetry (haptos-viz --live udp://HOST:PORT): a UDP subscriber that never blocks and
// keeps only the newest state. Datagrams are drained without waiting; each is decoded as a wire
// frame; one that does not decode (corrupt, truncated, another wire version) is counted by
// reason. Telemetry frames arriving late (seq not newer than the newest one, in serial-number
// arithmetic so the 32-bit counter may wrap) are counted and dropped: the view shows the newest
// state, and a gap in seq counts lost frames.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/decode_reason.hpp"
#include "haptos/wire/event_frame.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz {

inline constexpr std::size_t kDecodeReasons = 16;  // room for every wire::DecodeReason value

struct LiveStats {
  std::uint64_t datagrams = 0;
  std::uint64_t telemetry = 0;  // telemetry frames that became the newest state
  std::uint64_t events = 0;
  std::uint64_t other = 0;      // frames of other kinds
  std::uint64_t stale = 0;      // telemetry older than (or a repeat of) the newest: dropped
  std::uint64_t lost = 0;       // seq numbers skipped between accepted telemetry frames
  std::uint64_t rejected = 0;   // datagrams that did not decode
  std::array<std::uint64_t, kDecodeReasons> rejected_by_reason{};
};

// The decoding half, without a socket (tested on its own).
struct LiveState {
  std::optional<wire::TelemetryFrame> newest;
  std::optional<wire::EventFrame> last_fault;  // the newest fault event
  LiveStats stats;

  // Takes one datagram; true when it made a new newest telemetry state.
  bool accept(const std::uint8_t* data, std::size_t n_B);
};

// "D datagrams, T telemetry, E events, S stale, L lost, R rejected (bad crc: 2, ...)".
std::string live_summary(const LiveStats& stats);

class LiveSubscriber {
 public:
  // Binds udp://HOST:PORT; throws VizError with the parser's or the socket's one-line message.
  explicit LiveSubscriber(const std::string& url);
  ~LiveSubscriber();
  LiveSubscriber(const LiveSubscriber&) = delete;
  LiveSubscriber& operator=(const LiveSubscriber&) = delete;

  // Drains what is queued (at most kMaxDrain datagrams, so a flood cannot hold the caller) or
  // waits up to wait_ns for the first one; returns true when the newest state changed.
  bool poll(std::uint64_t wait_ns);
  const LiveState& state() const { return state_; }
  std::uint16_t port() const { return socket_.local.port; }

  static constexpr int kMaxDrain = 4096;

 private:
  boards::sim_link::UdpSocket socket_;
  LiveState state_;
};

}  // namespace haptos::viz
