// SimLinkBackend: TRC004 registers through the sim board's emulator over UDP
// (see sim_link_backend.hpp and wire/README.md "Port-level sim link").
#include "haptos/boards/trc/sim_link_backend.hpp"

#include <arpa/inet.h>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/trc_board.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "posix_util.hpp"

namespace haptos::boards::trc {
namespace {

using sim_link::UdpResult;

}  // namespace

SimLinkBackend::SimLinkBackend(const SimLinkConfig& config) noexcept : config_(config) {
  if (config_.rate_Hz == 0U) {
    config_.rate_Hz = kDefaultRate_Hz;
  }
}

SimLinkBackend::~SimLinkBackend() {
  close();
}

IoResult SimLinkBackend::fail(IoResult result, const char* what) noexcept {
  failed_ = true;
  detail::set_error(error_, "trc: sim link %s:%u: %s", config_.host,
                    static_cast<unsigned>(config_.udp_port), what);
  return result;
}

IoResult SimLinkBackend::open() noexcept {
  if (sock_.fd >= 0) {
    return IoResult::kOk;
  }
  in_addr ip{};
  if (inet_pton(AF_INET, config_.host, &ip) != 1 || config_.udp_port == 0) {
    return fail(IoResult::kError, "bad address");
  }
  sim_link::UdpAddress peer{};
  peer.ipv4 = ntohl(ip.s_addr);
  peer.port = config_.udp_port;
  if (sim_link::udp_connect(sock_, peer) != UdpResult::kOk) {
    return fail(IoResult::kError, sock_.error.c_str());
  }
  failed_ = false;
  pending_ = wire::PortWriteFrame{};
  // Hello: the sim board learns our address and answers with the first read view.
  if (!send_pending(wire::kPortWriteSnapshotWanted)) {
    return fail(IoResult::kClosed, "cannot send the hello PortWrite");
  }
  if (wait_snapshot(kLockstepWait_ns) != Wait::kFresh) {
    return fail(IoResult::kClosed,
                "no snapshot within 2 s of the hello (is the sim board running?)");
  }
  return IoResult::kOk;
}

bool SimLinkBackend::send_pending(std::uint8_t flags) noexcept {
  pending_.seq = ++write_seq_;
  pending_.t_ns = detail::monotonic_now_ns();
  pending_.cycle = cycle_;
  pending_.flags = flags;
  std::uint8_t buf[wire::kFrameSize_B<wire::PortWriteFrame>];
  const std::size_t n = wire::encode(pending_, buf, sizeof buf);
  pending_ = wire::PortWriteFrame{};
  return n != 0 && sim_link::udp_send(sock_, buf, n) == UdpResult::kOk;
}

SimLinkBackend::Wait SimLinkBackend::wait_snapshot(std::uint64_t timeout_ns) noexcept {
  const std::uint64_t deadline = detail::monotonic_now_ns() + timeout_ns;
  for (;;) {
    const std::uint64_t now = detail::monotonic_now_ns();
    if (now >= deadline) {
      return Wait::kTimeout;
    }
    // One datagram (or a refused send's error report, which udp_recv turns into kTimeout: the
    // loop then waits out the rest of the deadline for the sim board).
    std::array<std::uint8_t, sim_link::kRecvBuffer_B> buf{};
    std::size_t n = 0;
    const UdpResult got = sim_link::udp_recv(sock_, buf.data(), buf.size(), deadline - now, n);
    if (got == UdpResult::kError) {
      return Wait::kClosed;
    }
    if (got != UdpResult::kOk) {
      continue;
    }
    wire::PortSnapshotFrame frame{};
    if (wire::decode(buf.data(), n, frame) != wire::DecodeReason::kOk) {
      ++rejected_;
      return Wait::kRejected;
    }
    if ((frame.inject & wire::kInjectDropped) != 0U) {
      ++dropped_;
      return Wait::kDropped;
    }
    view_ = frame;
    return Wait::kFresh;
  }
}

IoResult SimLinkBackend::begin_cycle() noexcept {
  failed_ = false;
  if (sock_.fd < 0) {
    return fail(IoResult::kError, "not open");
  }
  if (pending_.n_writes != 0U && !send_pending(0)) {
    return fail(IoResult::kClosed, "send failed");
  }
  const std::uint64_t period_ns = detail::kNs_per_s / config_.rate_Hz;
  switch (wait_snapshot(config_.lockstep ? kLockstepWait_ns : period_ns)) {
    case Wait::kFresh:
      return IoResult::kOk;
    case Wait::kDropped:
    case Wait::kRejected:
      return IoResult::kTimeout;
    case Wait::kTimeout:
      return config_.lockstep ? fail(IoResult::kClosed, "no snapshot for 2 s in lockstep")
                              : IoResult::kTimeout;
    case Wait::kClosed:
      return fail(IoResult::kClosed, sock_.error.c_str());
  }
  return IoResult::kError;
}

std::uint16_t SimLinkBackend::read16(std::uint8_t offset) noexcept {
  // A read after a write must see the write's effect, and a STATUS poll while the A/D is busy
  // must see it finish: both ask for a fresh view of this step (the only registers ROBOT.C polls).
  const bool adc_poll =
      offset == kStatusReg && (wire::snapshot_reg(view_, kStatusReg) & kStatusAdcBusy) != 0U;
  if (pending_.n_writes != 0U || adc_poll) {
    // In real time the sim board answers a mid-cycle request at its next step, up to one period
    // away, plus its own compute: allow two periods in the loop. Before the first cycle ends the
    // board is still opening (ROBOT.C's init sequence), which is not a real-time cycle: it waits
    // as long as lockstep does.
    const std::uint64_t period_ns = detail::kNs_per_s / config_.rate_Hz;
    constexpr std::uint64_t kMidCyclePeriods = 2;
    const bool opening = cycle_ == 0U;
    const std::uint64_t wait_ns =
        config_.lockstep || opening ? kLockstepWait_ns : kMidCyclePeriods * period_ns;
    if (!send_pending(wire::kPortWriteSnapshotWanted) || wait_snapshot(wait_ns) != Wait::kFresh) {
      static_cast<void>(fail(IoResult::kTimeout, "no snapshot after a mid-cycle write"));
    }
  }
  return wire::snapshot_reg(view_, offset);
}

void SimLinkBackend::write16(std::uint8_t offset, std::uint16_t value) noexcept {
  if (pending_.n_writes >= wire::kPortWriteMax && !send_pending(0)) {
    static_cast<void>(fail(IoResult::kError, "send failed"));
  }
  if (!wire::port_write_push(pending_, offset, value)) {
    static_cast<void>(fail(IoResult::kError, "register offset outside the window"));
  }
}

IoResult SimLinkBackend::end_cycle() noexcept {
  const bool sent = send_pending(wire::kPortWriteEndOfCycle);
  ++cycle_;
  return sent ? IoResult::kOk : fail(IoResult::kClosed, "send failed");
}

void SimLinkBackend::close() noexcept {
  if (sock_.fd >= 0) {
    if (pending_.n_writes != 0U) {
      static_cast<void>(send_pending(0));
    }
    sim_link::udp_close(sock_);
  }
}

void SimLinkBackend::aux_inputs(TrcAuxInputs& out) const noexcept {
  out.have_din = true;
  out.din = view_.din;
  out.ft_valid = view_.ft_valid != 0U;
  out.ft_rdt = view_.ft_rdt;
  out.t_sim_ns = view_.t_sim_ns;
  out.sim_step = view_.sim_step;
}

std::uint64_t SimLinkBackend::monotonic_ns() const noexcept {
  return detail::monotonic_now_ns();
}

}  // namespace haptos::boards::trc
