// Test helpers for the RTDE emulator: a server on its own thread (stopped and joined on scope
// exit) and a raw TCP client that speaks bytes, so that conformance tests see exactly what the
// server sends.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "haptos/devices/rtde/rtde_server.hpp"

namespace haptos::sim::devices::rtde::testing {

using Bytes = std::vector<std::uint8_t>;

inline Ur5eController test_controller(ControllerOptions options = {}) {
  return make_controller(HAPTOS_MODELS_DIR, options);
}

class ServerThread {
 public:
  explicit ServerThread(const ServerOptions& options, ControllerOptions controller = {})
      : server_(std::make_unique<RtdeServer>(options, test_controller(controller))) {
    thread_ = std::thread([this] { server_->run(stop_); });
  }
  ~ServerThread() { stop_and_join(); }
  ServerThread(const ServerThread&) = delete;
  ServerThread& operator=(const ServerThread&) = delete;
  [[nodiscard]] std::uint16_t port() const { return server_->port(); }
  // Only after the thread is done (or for values that are stable): the server is not locked.
  [[nodiscard]] RtdeServer& server() { return *server_; }
  void stop_and_join() {
    stop_ = true;
    if (thread_.joinable()) {
      thread_.join();
    }
  }

 private:
  std::unique_ptr<RtdeServer> server_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class RawClient {
 public:
  explicit RawClient(std::uint16_t port, int receive_buffer_B = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer_B > 0) {
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_B, sizeof receive_buffer_B);
    }
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      throw std::runtime_error("RawClient: connect failed");
    }
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~RawClient() { ::close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  void send(const Bytes& b) { ::send(fd_, b.data(), b.size(), MSG_NOSIGNAL); }
  // A package of `type` + payload with the size computed.
  void send_package(char type, const Bytes& payload) {
    Bytes b{static_cast<std::uint8_t>((payload.size() + 3) >> 8),
            static_cast<std::uint8_t>((payload.size() + 3) & 0xFF), static_cast<std::uint8_t>(type)};
    b.insert(b.end(), payload.begin(), payload.end());
    send(b);
  }
  // The next whole package (header included), or empty after timeout_ms / EOF.
  Bytes receive(int timeout_ms = 2000) {
    for (int waited = 0; waited <= timeout_ms; waited += 10) {
      if (rx_.size() >= 3) {
        const std::size_t n = (std::size_t{rx_[0]} << 8) | rx_[1];
        if (n >= 3 && rx_.size() >= n) {
          Bytes pkg(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(n));
          rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(n));
          return pkg;
        }
      }
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 10) == 1) {
        std::uint8_t chunk[4096];
        const ssize_t k = ::recv(fd_, chunk, sizeof chunk, 0);
        if (k <= 0) {
          eof_ = true;
          return {};
        }
        rx_.insert(rx_.end(), chunk, chunk + k);
      }
    }
    return {};
  }
  // The next package of `type`, skipping others (data, text); empty on timeout.
  Bytes receive_type(char type, int timeout_ms = 2000) {
    for (int i = 0; i < 1000; ++i) {
      Bytes b = receive(timeout_ms);
      if (b.empty() || b[2] == static_cast<std::uint8_t>(type)) {
        return b;
      }
    }
    return {};
  }
  [[nodiscard]] bool eof() const { return eof_; }

 private:
  int fd_ = -1;
  Bytes rx_;
  bool eof_ = false;
};

inline Bytes ascii(const std::string& s) { return Bytes(s.begin(), s.end()); }

inline Bytes cat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The big-endian bytes of a double.
inline Bytes f64(double v) {
  std::uint64_t u = 0;
  static_assert(sizeof u == sizeof v);
  std::memcpy(&u, &v, sizeof u);
  Bytes b(8);
  for (int i = 0; i < 8; ++i) {
    b[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(u >> (56 - 8 * i));
  }
  return b;
}

inline Bytes i32(std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  return {static_cast<std::uint8_t>(u >> 24), static_cast<std::uint8_t>(u >> 16),
          static_cast<std::uint8_t>(u >> 8), static_cast<std::uint8_t>(u)};
}

}  // namespace haptos::sim::devices::rtde::testing
