// SimLinkServer and the lockstep step exchange (see sim_link_server.hpp).
#include "haptos/sim/devices/trc/sim_link_server.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "haptos/wire/frame_codec.hpp"

namespace haptos::sim::devices::trc {
namespace {

namespace link = boards::sim_link;

constexpr std::uint32_t kLoopbackIpv4 = 0x7F000001U;  // 127.0.0.1, host order

std::runtime_error link_error(const link::UdpSocket& sock) {
  return std::runtime_error(std::string("trc sim link: ") + sock.error.c_str());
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
  link::UdpAddress local{};
  local.ipv4 = kLoopbackIpv4;
  if (link::udp_bind(sock_, local) != link::UdpResult::kOk) {
    throw link_error(sock_);
  }
  port_ = sock_.local.port;
}

SimLinkServer::~SimLinkServer() {
  link::udp_close(sock_);
}

bool SimLinkServer::send_snapshot(const wire::PortSnapshotFrame& frame, bool corrupt) {
  if (!has_peer_) {
    return false;
  }
  wire::PortSnapshotFrame f = frame;
  f.seq = ++snapshot_seq_;
  std::array<std::uint8_t, wire::kFrameSize_B<wire::PortSnapshotFrame>> buf{};
  const std::size_t n = wire::encode(f, buf.data(), buf.size());
  if (n == 0) {
    throw std::runtime_error("trc sim link: snapshot has out-of-range fields");
  }
  if (corrupt) {
    buf[wire::kHeader_B] ^= 0xFFU;  // after the CRC was computed: the decoder rejects it
  }
  return link::udp_send(sock_, buf.data(), n) == link::UdpResult::kOk;
}

bool SimLinkServer::receive_write(wire::PortWriteFrame& out, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left.count() < 0) {
      return false;
    }
    // The socket takes the sender of every datagram as its peer; only a decodable PortWrite may
    // move it, so a stray datagram is undone.
    const link::UdpSocket before = sock_;
    std::array<std::uint8_t, link::kRecvBuffer_B> buf{};
    std::size_t n = 0;
    const link::UdpResult got = link::udp_recv(
        sock_, buf.data(), buf.size(), static_cast<std::uint64_t>(left.count()) + 1U, n);
    if (got == link::UdpResult::kError) {
      throw link_error(sock_);
    }
    if (got != link::UdpResult::kOk) {
      continue;
    }
    wire::PortWriteFrame w{};
    if (wire::decode(buf.data(), n, w) != wire::DecodeReason::kOk) {
      sock_.peer_ipv4 = before.peer_ipv4;
      sock_.peer_port = before.peer_port;
      sock_.has_peer = before.has_peer;
      ++rejected_;
      continue;
    }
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
