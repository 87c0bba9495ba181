// SimLinkBackend: TRC004 registers through the sim board's emulator over UDP
// (see sim_link_backend.hpp and wire/README.md "Port-level sim link").
#include "haptos/boards/trc/sim_link_backend.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/trc_board.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "posix_util.hpp"

namespace haptos::boards::trc {
namespace {

constexpr std::uint64_t kNs_per_ms = 1000000ULL;
constexpr std::size_t kRxBuffer_B = 512;  // larger than any frame: oversize datagrams are rejected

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
  if (fd_ >= 0) {
    return IoResult::kOk;
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(config_.udp_port);
  if (inet_pton(AF_INET, config_.host, &addr.sin_addr) != 1 || config_.udp_port == 0) {
    return fail(IoResult::kError, "bad address");
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    return fail(IoResult::kError, std::strerror(errno));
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
  return n != 0 && fd_ >= 0 && ::send(fd_, buf, n, 0) == static_cast<ssize_t>(n);
}

SimLinkBackend::Wait SimLinkBackend::wait_snapshot(std::uint64_t timeout_ns) noexcept {
  const std::uint64_t deadline = detail::monotonic_now_ns() + timeout_ns;
  for (;;) {
    const std::uint64_t now = detail::monotonic_now_ns();
    if (now >= deadline) {
      return Wait::kTimeout;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ms = static_cast<int>((deadline - now + kNs_per_ms - 1) / kNs_per_ms);
    const int ready = ::poll(&p, 1, ms);
    if (ready < 0 && errno != EINTR) {
      return Wait::kClosed;
    }
    if (ready <= 0) {
      continue;
    }
    std::uint8_t buf[kRxBuffer_B];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0) {
      if (errno == ECONNREFUSED) {
        return Wait::kClosed;  // the sim board's port is gone
      }
      continue;
    }
    wire::PortSnapshotFrame frame{};
    if (wire::decode(buf, static_cast<std::size_t>(n), frame) != wire::DecodeReason::kOk) {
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
  if (fd_ < 0) {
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
      return fail(IoResult::kClosed, "connection refused");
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
  if (fd_ >= 0) {
    if (pending_.n_writes != 0U) {
      static_cast<void>(send_pending(0));
    }
    ::close(fd_);
    fd_ = -1;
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
