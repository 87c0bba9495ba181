// RTDE over TCP on Linux (rtde_client.hpp).
#include "haptos/boards/ur5e/rtde_client.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace haptos::boards::ur5e {
namespace {

// Bytes per send() call are bounded by the package size; a short send is retried this often.
constexpr std::uint32_t kMaxSendRounds = 64;
constexpr int kSendTimeout_ms = 1000;

template <std::size_t N>
void set_error(std::array<char, N>& error, const char* what, int err) {
  std::snprintf(error.data(), error.size(), "%s: %s", what, std::strerror(err));
}

sockaddr_in address_of(std::uint32_t ipv4, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(ipv4);
  return a;
}

// A connected TCP socket within timeout_ms, or -1 with errno set.
int connect_tcp(std::uint32_t ipv4, std::uint16_t port, std::uint32_t timeout_ms) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    return -1;
  }
  const int flags = ::fcntl(fd, F_GETFL, 0);
  static_cast<void>(::fcntl(fd, F_SETFL, flags | O_NONBLOCK));
  const sockaddr_in a = address_of(ipv4, port);
  int rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  if (rc != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    rc = ::poll(&p, 1, static_cast<int>(timeout_ms));
    int so_error = ETIMEDOUT;
    socklen_t len = sizeof so_error;
    if (rc == 1) {
      static_cast<void>(::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len));
    }
    rc = so_error == 0 ? 0 : -1;
    errno = so_error;
  }
  if (rc != 0) {
    const int err = errno;
    ::close(fd);
    errno = err;
    return -1;
  }
  static_cast<void>(::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK));
  const int one = 1;
  static_cast<void>(::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one));
  return fd;
}

bool send_all(int fd, const std::uint8_t* data, std::size_t n, int& err) {
  std::size_t sent = 0;
  for (std::uint32_t round = 0; round < kMaxSendRounds && sent < n; ++round) {
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, kSendTimeout_ms) != 1) {
      err = ETIMEDOUT;
      return false;
    }
    const ssize_t k = ::send(fd, data + sent, n - sent, MSG_NOSIGNAL);
    if (k < 0) {
      if (errno == EINTR || errno == EAGAIN) {
        continue;
      }
      err = errno;
      return false;
    }
    sent += static_cast<std::size_t>(k);
  }
  err = sent == n ? 0 : ETIMEDOUT;
  return sent == n;
}

}  // namespace

ClientResult rtde_connect(RtdeClient& c, std::uint32_t ipv4, std::uint16_t port,
                          std::uint32_t timeout_ms) noexcept {
  rtde_close(c);
  c.fd = connect_tcp(ipv4, port, timeout_ms);
  if (c.fd < 0) {
    set_error(c.error, "RTDE connect", errno);
    return ClientResult::kError;
  }
  c.rx_B = 0;
  c.consumed_B = 0;
  return ClientResult::kOk;
}

ClientResult rtde_send(RtdeClient& c, std::size_t n_B) noexcept {
  if (c.fd < 0) {
    std::snprintf(c.error.data(), c.error.size(), "RTDE send: not connected");
    return ClientResult::kError;
  }
  if (n_B == 0 || n_B > c.tx.size()) {
    std::snprintf(c.error.data(), c.error.size(), "RTDE send: %s",
                  rtde_error_text(RtdeError::kBufferFull));
    return ClientResult::kError;
  }
  int err = 0;
  if (!send_all(c.fd, c.tx.data(), n_B, err)) {
    set_error(c.error, "RTDE send", err);
    return err == EPIPE || err == ECONNRESET ? ClientResult::kClosed : ClientResult::kError;
  }
  return ClientResult::kOk;
}

ClientResult rtde_receive(RtdeClient& c, int timeout_ms, PackageView& out) noexcept {
  if (c.fd < 0) {
    std::snprintf(c.error.data(), c.error.size(), "RTDE receive: not connected");
    return ClientResult::kError;
  }
  if (c.consumed_B > 0) {
    std::memmove(c.rx.data(), c.rx.data() + c.consumed_B, c.rx_B - c.consumed_B);
    c.rx_B -= c.consumed_B;
    c.consumed_B = 0;
  }
  // Each round either frames a package, fails, or reads more bytes; the buffer holds at most
  // kRxBuffer_B, so a bounded number of rounds suffices.
  for (std::size_t round = 0; round <= kRxBuffer_B; ++round) {
    const RtdeError framed = frame_package(c.rx.data(), c.rx_B, out);
    if (framed == RtdeError::kOk) {
      c.consumed_B = out.total_B;
      if (out.type == static_cast<std::uint8_t>(PackageType::kTextMessage) &&
          decode_text_message(out, c.last_message) == RtdeError::kOk) {
        ++c.messages_seen;
      }
      return ClientResult::kOk;
    }
    if (framed != RtdeError::kNeedMore) {
      std::snprintf(c.error.data(), c.error.size(), "RTDE stream: %s", rtde_error_text(framed));
      return ClientResult::kError;
    }
    pollfd p{c.fd, POLLIN, 0};
    const int rc = ::poll(&p, 1, timeout_ms);
    if (rc == 0) {
      return ClientResult::kTimeout;
    }
    if (rc < 0) {
      if (errno == EINTR) {
        continue;
      }
      set_error(c.error, "RTDE poll", errno);
      return ClientResult::kError;
    }
    const ssize_t k = ::recv(c.fd, c.rx.data() + c.rx_B, c.rx.size() - c.rx_B, 0);
    if (k == 0) {
      std::snprintf(c.error.data(), c.error.size(), "RTDE: the controller closed the connection");
      return ClientResult::kClosed;
    }
    if (k < 0) {
      if (errno == EINTR || errno == EAGAIN) {
        continue;
      }
      set_error(c.error, "RTDE recv", errno);
      return errno == ECONNRESET ? ClientResult::kClosed : ClientResult::kError;
    }
    c.rx_B += static_cast<std::size_t>(k);
  }
  std::snprintf(c.error.data(), c.error.size(), "RTDE stream: no package frames");
  return ClientResult::kError;
}

ClientResult rtde_request(RtdeClient& c, std::size_t n_B, PackageType reply_type, int timeout_ms,
                          PackageView& reply) noexcept {
  const ClientResult sent = rtde_send(c, n_B);
  if (sent != ClientResult::kOk) {
    return sent;
  }
  for (std::uint32_t i = 0; i < kMaxPackagesBeforeReply; ++i) {
    const ClientResult r = rtde_receive(c, timeout_ms, reply);
    if (r != ClientResult::kOk) {
      if (r == ClientResult::kTimeout) {
        std::snprintf(c.error.data(), c.error.size(), "RTDE: no reply to '%c' within %d ms",
                      static_cast<char>(reply_type), timeout_ms);
      }
      return r;
    }
    if (reply.type == static_cast<std::uint8_t>(reply_type)) {
      return ClientResult::kOk;
    }
  }
  std::snprintf(c.error.data(), c.error.size(), "RTDE: no reply to '%c' among %u packages",
                static_cast<char>(reply_type), static_cast<unsigned>(kMaxPackagesBeforeReply));
  return ClientResult::kError;
}

ClientResult rtde_receive_newest(RtdeClient& c, int timeout_ms, PackageView& out,
                                 std::uint32_t& superseded) noexcept {
  superseded = 0;
  bool have = false;
  // The first package may wait; the rest only drain what has arrived. Every package is at least
  // kHeader_B, so the bytes one read can bring bound the drain.
  for (std::size_t i = 0; i < kRxBuffer_B / kHeader_B + kMaxPackagesBeforeReply; ++i) {
    PackageView p{};
    const ClientResult r = rtde_receive(c, have ? 0 : timeout_ms, p);
    if (r == ClientResult::kTimeout) {
      return have ? ClientResult::kOk : ClientResult::kTimeout;
    }
    if (r != ClientResult::kOk) {
      return r;
    }
    if (p.type != static_cast<std::uint8_t>(PackageType::kDataPackage)) {
      continue;
    }
    // The next receive moves c.rx: the newest data package is kept in c.newest.
    std::memcpy(c.newest.data(), p.payload - kHeader_B, p.total_B);
    out = p;
    out.payload = c.newest.data() + kHeader_B;
    superseded += have ? 1U : 0U;
    have = true;
  }
  return have ? ClientResult::kOk : ClientResult::kTimeout;
}

void rtde_close(RtdeClient& c) noexcept {
  if (c.fd >= 0) {
    ::close(c.fd);
  }
  c.fd = -1;
  c.rx_B = 0;
  c.consumed_B = 0;
}

bool send_script(std::uint32_t ipv4, std::uint16_t port, const char* text, std::size_t n_B,
                 std::uint32_t timeout_ms, std::array<char, kClientError_B>& error) noexcept {
  const int fd = connect_tcp(ipv4, port, timeout_ms);
  if (fd < 0) {
    set_error(error, "URScript upload connect", errno);
    return false;
  }
  int err = 0;
  const bool ok = send_all(fd, reinterpret_cast<const std::uint8_t*>(text), n_B, err);
  if (!ok) {
    set_error(error, "URScript upload send", err);
  }
  ::shutdown(fd, SHUT_WR);
  ::close(fd);
  return ok;
}

}  // namespace haptos::boards::ur5e
