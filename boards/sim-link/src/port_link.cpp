// PortLink: a register window over the sim link (port_link.hpp, wire/README.md "Port-level sim
// link").
#include "haptos/boards/sim_link/port_link.hpp"

#include <time.h>

#include <array>
#include <cstdarg>
#include <cstdio>

#include "haptos/wire/frame_codec.hpp"

namespace haptos::boards::sim_link {
namespace {

// One-line message into a fixed buffer; a longer one is cut to the buffer (still one line).
void set_error(char* buf, std::size_t size, const char* format, ...) noexcept
    __attribute__((format(printf, 3, 4)));

void set_error(char* buf, std::size_t size, const char* format, ...) noexcept {
  va_list args;
  va_start(args, format);
  const int written = std::vsnprintf(buf, size, format, args);
  static_cast<void>(written);
  va_end(args);
}

}  // namespace

PortLink::PortLink(const char* board, const PortLinkConfig& config) noexcept
    : board_(board), config_(config) {
  if (config_.rate_Hz == 0U) {
    config_.rate_Hz = PortLinkConfig{}.rate_Hz;
  }
}

PortLink::~PortLink() {
  close();
}

std::uint64_t PortLink::now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kPortLinkNs_per_s +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

IoResult PortLink::fail(IoResult result, const char* what) noexcept {
  failed_ = true;
  set_error(error_, sizeof error_, "%s: sim link %s:%u: %s", board_, config_.sim.host.data(),
            static_cast<unsigned>(config_.sim.port), what);
  return result;
}

IoResult PortLink::open() noexcept {
  if (sock_.fd >= 0) {
    return IoResult::kOk;
  }
  if (udp_connect(sock_, config_.sim) != UdpResult::kOk) {
    return fail(IoResult::kError, sock_.error.c_str());
  }
  failed_ = false;
  pending_ = wire::PortWriteFrame{};
  // Hello: the sim board learns our address and answers with the first read view.
  if (!send_pending(wire::kPortWriteSnapshotWanted)) {
    return fail(IoResult::kClosed, "cannot send the hello PortWrite");
  }
  if (wait_snapshot(kPortLinkLockstepWait_ns) != PortWait::kFresh) {
    return fail(IoResult::kClosed,
                "no snapshot within 2 s of the hello (is the sim board running?)");
  }
  return IoResult::kOk;
}

bool PortLink::send_pending(std::uint8_t flags) noexcept {
  pending_.seq = ++write_seq_;
  pending_.t_ns = now_ns();
  pending_.cycle = cycle_;
  pending_.flags = flags;
  std::array<std::uint8_t, wire::kFrameSize_B<wire::PortWriteFrame>> buf{};
  const std::size_t n = wire::encode(pending_, buf.data(), buf.size());
  pending_ = wire::PortWriteFrame{};
  return n != 0 && udp_send(sock_, buf.data(), n) == UdpResult::kOk;
}

PortWait PortLink::wait_snapshot(std::uint64_t timeout_ns) noexcept {
  const std::uint64_t deadline = now_ns() + timeout_ns;
  // Bounded: each pass consumes one datagram or ends at the deadline.
  for (;;) {
    const std::uint64_t now = now_ns();
    if (now >= deadline) {
      return PortWait::kTimeout;
    }
    // One datagram (or a refused send's error report, which udp_recv turns into kTimeout: the
    // loop then waits out the rest of the deadline for the sim board).
    std::array<std::uint8_t, kRecvBuffer_B> buf{};
    std::size_t n = 0;
    const UdpResult got = udp_recv(sock_, buf.data(), buf.size(), deadline - now, n);
    if (got == UdpResult::kError) {
      return PortWait::kClosed;
    }
    if (got != UdpResult::kOk) {
      continue;
    }
    wire::PortSnapshotFrame frame{};
    if (wire::decode(buf.data(), n, frame) != wire::DecodeReason::kOk) {
      ++rejected_;
      return PortWait::kRejected;
    }
    if ((frame.inject & wire::kInjectDropped) != 0U) {
      ++dropped_;
      return PortWait::kDropped;
    }
    view_ = frame;
    return PortWait::kFresh;
  }
}

IoResult PortLink::begin_cycle(bool wait_for_step) noexcept {
  failed_ = false;
  if (sock_.fd < 0) {
    return fail(IoResult::kError, "not open");
  }
  // Writes queued outside a cycle (the TRC's init sequence) go before the wait, without a step.
  if (pending_.n_writes != 0U && !send_pending(0)) {
    return fail(IoResult::kClosed, "send failed");
  }
  if (!wait_for_step) {
    return IoResult::kOk;
  }
  switch (wait_snapshot(config_.lockstep ? kPortLinkLockstepWait_ns : period_ns())) {
    case PortWait::kFresh:
      return IoResult::kOk;
    case PortWait::kDropped:
    case PortWait::kRejected:
      return IoResult::kTimeout;
    case PortWait::kTimeout:
      return config_.lockstep ? fail(IoResult::kClosed, "no snapshot for 2 s in lockstep")
                              : IoResult::kTimeout;
    case PortWait::kClosed:
      return fail(IoResult::kClosed, sock_.error.c_str());
  }
  return IoResult::kError;
}

bool PortLink::request_snapshot(std::uint64_t wait_ns) noexcept {
  return send_pending(wire::kPortWriteSnapshotWanted) && wait_snapshot(wait_ns) == PortWait::kFresh;
}

void PortLink::write16(std::uint8_t offset, std::uint16_t value) noexcept {
  if (pending_.n_writes >= wire::kPortWriteMax && !send_pending(0)) {
    static_cast<void>(fail(IoResult::kError, "send failed"));
  }
  if (!wire::port_write_push(pending_, offset, value)) {
    static_cast<void>(fail(IoResult::kError, "register offset outside the window"));
  }
}

IoResult PortLink::end_cycle() noexcept {
  const bool sent = send_pending(wire::kPortWriteEndOfCycle);
  ++cycle_;
  return sent ? IoResult::kOk : fail(IoResult::kClosed, "send failed");
}

void PortLink::close() noexcept {
  if (sock_.fd >= 0) {
    if (pending_.n_writes != 0U) {
      static_cast<void>(send_pending(0));
    }
    udp_close(sock_);
  }
}

}  // namespace haptos::boards::sim_link
