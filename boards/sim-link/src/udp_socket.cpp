// The UDP endpoint of udp.hpp over POSIX sockets: poll() for the receive timeout, MSG_TRUNC to
// see a datagram's real size, non-blocking recv for the drain. No allocation on any path.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "haptos/boards/sim_link/udp.hpp"

namespace haptos::boards::sim_link {
namespace {

constexpr std::uint64_t kNsPerMs = 1'000'000;
// poll() takes int milliseconds; longer waits are split into chunks of this many.
constexpr std::uint64_t kPollChunk_ms = 1'000;
// A drain stops after this many datagrams even if the sender keeps up (bounded loop).
constexpr std::size_t kDrainMax = 4096;
// Socket buffers sized for a few hundred queued frames, so a lockstep burst never drops one.
constexpr int kSocketBuffer_B = 1 << 20;

void set_errno_error(UdpSocket& sock, const char* what) noexcept {
  std::snprintf(sock.error.text.data(), sock.error.text.size(), "udp %s: %s", what,
                std::strerror(errno));
}

sockaddr_in to_sockaddr(std::uint32_t ipv4, std::uint16_t port) noexcept {
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port);
  sa.sin_addr.s_addr = htonl(ipv4);
  return sa;
}

const sockaddr* as_sockaddr(const sockaddr_in& sa) noexcept {
  return reinterpret_cast<const sockaddr*>(&sa);  // the POSIX socket API's own convention
}

UdpResult open_socket(UdpSocket& sock) noexcept {
  udp_close(sock);
  sock.fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (sock.fd < 0) {
    set_errno_error(sock, "socket");
    return UdpResult::kError;
  }
  // Best effort: the kernel caps these at rmem_max/wmem_max, which is still enough.
  ::setsockopt(sock.fd, SOL_SOCKET, SO_RCVBUF, &kSocketBuffer_B, sizeof(kSocketBuffer_B));
  ::setsockopt(sock.fd, SOL_SOCKET, SO_SNDBUF, &kSocketBuffer_B, sizeof(kSocketBuffer_B));
  return UdpResult::kOk;
}

UdpResult read_local_port(UdpSocket& sock) noexcept {
  sockaddr_in bound{};
  socklen_t len = sizeof(bound);
  if (::getsockname(sock.fd, reinterpret_cast<sockaddr*>(&bound), &len) != 0) {
    set_errno_error(sock, "getsockname");
    return UdpResult::kError;
  }
  sock.local.ipv4 = ntohl(bound.sin_addr.s_addr);
  sock.local.port = ntohs(bound.sin_port);
  return UdpResult::kOk;
}

// Waits until fd is readable or timeout_ns passed; kTimeout on timeout or a signal.
UdpResult wait_readable(UdpSocket& sock, std::uint64_t timeout_ns) noexcept {
  pollfd pfd{sock.fd, POLLIN, 0};
  std::uint64_t left_ms = (timeout_ns + kNsPerMs - 1) / kNsPerMs;
  do {
    const std::uint64_t chunk_ms = left_ms < kPollChunk_ms ? left_ms : kPollChunk_ms;
    const int ready = ::poll(&pfd, 1, static_cast<int>(chunk_ms));
    if (ready > 0) {
      return UdpResult::kOk;
    }
    if (ready < 0) {
      if (errno == EINTR) {
        return UdpResult::kTimeout;  // a stop signal: let the caller look at its flag
      }
      set_errno_error(sock, "poll");
      return UdpResult::kError;
    }
    left_ms -= chunk_ms;
  } while (left_ms > 0);
  return UdpResult::kTimeout;
}

}  // namespace

UdpResult udp_bind(UdpSocket& sock, const UdpAddress& local) noexcept {
  if (open_socket(sock) != UdpResult::kOk) {
    return UdpResult::kError;
  }
  const sockaddr_in sa = to_sockaddr(local.ipv4, local.port);
  if (::bind(sock.fd, as_sockaddr(sa), sizeof(sa)) != 0) {
    std::snprintf(sock.error.text.data(), sock.error.text.size(), "udp bind %s:%u: %s",
                  local.host.data(), static_cast<unsigned>(local.port), std::strerror(errno));
    udp_close(sock);
    return UdpResult::kError;
  }
  sock.local = local;
  return read_local_port(sock);
}

UdpResult udp_connect(UdpSocket& sock, const UdpAddress& peer) noexcept {
  if (open_socket(sock) != UdpResult::kOk) {
    return UdpResult::kError;
  }
  const sockaddr_in sa = to_sockaddr(peer.ipv4, peer.port);
  if (::connect(sock.fd, as_sockaddr(sa), sizeof(sa)) != 0) {
    std::snprintf(sock.error.text.data(), sock.error.text.size(), "udp connect %s:%u: %s",
                  peer.host.data(), static_cast<unsigned>(peer.port), std::strerror(errno));
    udp_close(sock);
    return UdpResult::kError;
  }
  sock.peer_ipv4 = peer.ipv4;
  sock.peer_port = peer.port;
  sock.has_peer = true;
  sock.connected = true;
  return read_local_port(sock);
}

UdpResult udp_send(UdpSocket& sock, const std::uint8_t* data, std::size_t n_B) noexcept {
  if (sock.fd < 0 || !sock.has_peer) {
    std::snprintf(sock.error.text.data(), sock.error.text.size(),
                  "udp send: no peer yet (nothing received and not connected)");
    return UdpResult::kError;
  }
  ssize_t sent = 0;
  if (sock.connected) {
    sent = ::send(sock.fd, data, n_B, MSG_NOSIGNAL);
  } else {
    const sockaddr_in sa = to_sockaddr(sock.peer_ipv4, sock.peer_port);
    sent = ::sendto(sock.fd, data, n_B, MSG_NOSIGNAL, as_sockaddr(sa), sizeof(sa));
  }
  if (sent < 0 || static_cast<std::size_t>(sent) != n_B) {
    set_errno_error(sock, "send");
    return UdpResult::kError;
  }
  return UdpResult::kOk;
}

UdpResult udp_recv(UdpSocket& sock, std::uint8_t* buf, std::size_t cap_B, std::uint64_t timeout_ns,
                   std::size_t& n_B) noexcept {
  if (sock.fd < 0) {
    std::snprintf(sock.error.text.data(), sock.error.text.size(), "udp recv: socket not open");
    return UdpResult::kError;
  }
  if (timeout_ns > 0) {
    const UdpResult ready = wait_readable(sock, timeout_ns);
    if (ready != UdpResult::kOk) {
      return ready;
    }
  }
  sockaddr_in from{};
  socklen_t from_len = sizeof(from);
  const ssize_t got = ::recvfrom(sock.fd, buf, cap_B, MSG_DONTWAIT | MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &from_len);
  if (got < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
      return UdpResult::kTimeout;
    }
    // A connected socket whose peer is not (yet) listening reports ECONNREFUSED from an
    // earlier send; that is "nothing received", not a broken socket.
    if (errno == ECONNREFUSED) {
      return UdpResult::kTimeout;
    }
    set_errno_error(sock, "recv");
    return UdpResult::kError;
  }
  n_B = static_cast<std::size_t>(got);  // with MSG_TRUNC: the real size, maybe > cap_B
  if (!sock.connected) {
    sock.peer_ipv4 = ntohl(from.sin_addr.s_addr);
    sock.peer_port = ntohs(from.sin_port);
    sock.has_peer = true;
  }
  return UdpResult::kOk;
}

std::size_t udp_drain(UdpSocket& sock) noexcept {
  std::array<std::uint8_t, kRecvBuffer_B> scratch{};
  std::size_t drained = 0;
  std::size_t n_B = 0;
  while (drained < kDrainMax &&
         udp_recv(sock, scratch.data(), scratch.size(), 0, n_B) == UdpResult::kOk) {
    ++drained;
  }
  return drained;
}

void udp_close(UdpSocket& sock) noexcept {
  if (sock.fd >= 0) {
    ::close(sock.fd);
  }
  sock.fd = -1;
  sock.has_peer = false;
  sock.connected = false;
}

FrameRecv recv_any_frame_bytes(UdpSocket& sock, std::uint64_t timeout_ns, std::uint8_t* buf,
                               std::size_t cap_B, wire::AnyFrame& out) noexcept {
  FrameRecv r{};
  r.io = udp_recv(sock, buf, cap_B, timeout_ns, r.n_B);
  if (r.io == UdpResult::kOk) {
    // A truncated datagram is decoded at its real length, so it fails as too long.
    r.decode = r.n_B > cap_B ? wire::DecodeReason::kTooLong : wire::decode_any(buf, r.n_B, out);
  }
  return r;
}

FrameRecv recv_any_frame(UdpSocket& sock, std::uint64_t timeout_ns, wire::AnyFrame& out) noexcept {
  std::array<std::uint8_t, kRecvBuffer_B> buf{};
  return recv_any_frame_bytes(sock, timeout_ns, buf.data(), buf.size(), out);
}

}  // namespace haptos::boards::sim_link
