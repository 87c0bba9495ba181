#include "haptos/viz/live.hpp"

#include "haptos/viz/error.hpp"
#include "haptos/wire/decode_any.hpp"

namespace haptos::viz {
namespace sl = boards::sim_link;

bool LiveState::accept(const std::uint8_t* data, std::size_t n_B) {
  ++stats.datagrams;
  wire::AnyFrame frame{};
  const wire::DecodeReason reason = wire::decode_any(data, n_B, frame);
  if (reason != wire::DecodeReason::kOk) {
    ++stats.rejected;
    const auto r = static_cast<std::size_t>(reason);
    ++stats.rejected_by_reason[r < kDecodeReasons ? r : kDecodeReasons - 1];
    return false;
  }
  if (frame.kind == wire::FrameKind::kEvent) {
    ++stats.events;
    if (frame.event.severity == wire::Severity::kFault) last_fault = frame.event;
    return false;
  }
  if (frame.kind != wire::FrameKind::kTelemetry) {
    ++stats.other;
    return false;
  }
  const wire::TelemetryFrame& t = frame.telemetry;
  if (newest) {
    // Serial-number arithmetic (RFC 1982): newer when the signed difference is positive.
    const auto ahead = static_cast<std::int32_t>(t.seq - newest->seq);
    if (ahead <= 0) {
      ++stats.stale;
      return false;
    }
    stats.lost += static_cast<std::uint64_t>(ahead - 1);
  }
  newest = t;
  ++stats.telemetry;
  return true;
}

std::string live_summary(const LiveStats& s) {
  std::string line = std::to_string(s.datagrams) + " datagrams, " + std::to_string(s.telemetry) +
                     " telemetry, " + std::to_string(s.events) + " events, " +
                     std::to_string(s.stale) + " stale, " + std::to_string(s.lost) + " lost, " +
                     std::to_string(s.rejected) + " rejected";
  std::string reasons;
  for (std::size_t r = 0; r < kDecodeReasons; ++r) {
    if (s.rejected_by_reason[r] == 0) continue;
    if (!reasons.empty()) reasons += ", ";
    reasons += std::string(wire::to_string(static_cast<wire::DecodeReason>(r))) + ": " +
               std::to_string(s.rejected_by_reason[r]);
  }
  return reasons.empty() ? line : line + " (" + reasons + ")";
}

LiveSubscriber::LiveSubscriber(const std::string& url) {
  sl::UdpAddress address{};
  sl::ErrorText error{};
  if (!sl::parse_udp_url(url.c_str(), true, address, error)) {
    throw VizError(std::string("--live: ") + error.c_str());
  }
  if (sl::udp_bind(socket_, address) != sl::UdpResult::kOk) {
    throw VizError(std::string("--live: ") + socket_.error.c_str());
  }
}

LiveSubscriber::~LiveSubscriber() { sl::udp_close(socket_); }

bool LiveSubscriber::poll(std::uint64_t wait_ns) {
  std::array<std::uint8_t, sl::kRecvBuffer_B> buf{};
  bool changed = false;
  for (int i = 0; i < kMaxDrain; ++i) {
    std::size_t n_B = 0;
    const sl::UdpResult r = sl::udp_recv(socket_, buf.data(), buf.size(), i == 0 ? wait_ns : 0, n_B);
    if (r == sl::UdpResult::kTimeout) break;
    if (r == sl::UdpResult::kError) throw VizError(std::string("--live: ") + socket_.error.c_str());
    changed = state_.accept(buf.data(), n_B) || changed;
  }
  return changed;
}

}  // namespace haptos::viz
