// SimLinkServer and the lockstep step exchange (see sim_link_server.hpp).
#include "haptos/sim/devices/trc/sim_link_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "haptos/wire/frame_codec.hpp"

namespace haptos::sim::devices::trc {
namespace {

constexpr std::size_t kRxBuffer_B = 512;
static_assert(sizeof(sockaddr_in) <= 16);

std::runtime_error sys_error(const char* what) {
  return std::runtime_error(std::string("trc sim link: ") + what + ": " + std::strerror(errno));
}

wire::PortSnapshotFrame make_snapshot(Trc004Emulator& emulator, const StepInputs& in, bool first) {
  wire::PortSnapshotFrame f{};
  emulator.snapshot(f);
  f.t_ns = in.t_sim_ns;
  f.t_sim_ns = in.t_sim_ns;
  f.sim_step = in.sim_step;
  f.flags = in.lockstep ? wire::kPortSnapshotLockstep : 0U;
  f.din = in.din;
  f.ft_valid = in.ft_valid ? 1U : 0U;
  if (in.ft_valid) {
    f.ft_rdt = in.ft_rdt;
  }
  f.inject = first ? in.inject : 0U;
  return f;
}

// Applies writes until end-of-cycle, answering snapshot requests.
StepResult serve_writes(Trc004Emulator& emulator, SimLinkServer& server, const StepInputs& inputs,
                        std::chrono::nanoseconds timeout) {
  for (;;) {
    wire::PortWriteFrame w{};
    if (!server.receive_write(w, timeout)) {
      return StepResult::kTimeout;
    }
    emulator.apply(w);
    if ((w.flags & wire::kPortWriteSnapshotWanted) != 0U) {
      server.send_snapshot(make_snapshot(emulator, inputs, false));
    }
    if ((w.flags & wire::kPortWriteEndOfCycle) != 0U) {
      return StepResult::kEndOfCycle;
    }
  }
}

}  // namespace

SimLinkServer::SimLinkServer() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw sys_error("socket");
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = 0;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const auto e = sys_error("bind 127.0.0.1:0");
    ::close(fd_);
    throw e;
  }
  port_ = ntohs(addr.sin_port);
}

SimLinkServer::~SimLinkServer() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

bool SimLinkServer::send_snapshot(const wire::PortSnapshotFrame& frame, bool corrupt) {
  if (!has_peer_) {
    return false;
  }
  wire::PortSnapshotFrame f = frame;
  f.seq = ++snapshot_seq_;
  std::uint8_t buf[wire::kFrameSize_B<wire::PortSnapshotFrame>];
  const std::size_t n = wire::encode(f, buf, sizeof buf);
  if (n == 0) {
    throw std::runtime_error("trc sim link: snapshot has out-of-range fields");
  }
  if (corrupt) {
    buf[wire::kHeader_B] ^= 0xFFU;  // after the CRC was computed: the decoder rejects it
  }
  sockaddr_in peer{};
  std::memcpy(&peer, peer_, sizeof peer);
  return ::sendto(fd_, buf, n, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer) ==
         static_cast<ssize_t>(n);
}

bool SimLinkServer::receive_write(wire::PortWriteFrame& out, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() < 0) {
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()) + 1);
    if (ready < 0 && errno != EINTR) {
      throw sys_error("poll");
    }
    if (ready <= 0) {
      continue;
    }
    std::uint8_t buf[kRxBuffer_B];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) {
      continue;
    }
    wire::PortWriteFrame w{};
    if (wire::decode(buf, static_cast<std::size_t>(n), w) != wire::DecodeReason::kOk) {
      ++rejected_;
      continue;
    }
    std::memcpy(peer_, &from, sizeof from);
    has_peer_ = true;
    out = w;
    return true;
  }
}

StepResult serve_step(Trc004Emulator& emulator, SimLinkServer& server, const StepInputs& inputs,
                      std::chrono::nanoseconds timeout) {
  if (!server.send_snapshot(make_snapshot(emulator, inputs, true), inputs.corrupt)) {
    throw std::runtime_error("trc sim link: no firmware connected (call accept_firmware first)");
  }
  return serve_writes(emulator, server, inputs, timeout);
}

StepResult accept_firmware(Trc004Emulator& emulator, SimLinkServer& server,
                           const StepInputs& inputs, std::chrono::nanoseconds timeout) {
  StepInputs clean = inputs;
  clean.inject = 0;
  clean.corrupt = false;
  return serve_writes(emulator, server, clean, timeout);
}

}  // namespace haptos::sim::devices::trc
