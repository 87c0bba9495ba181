// The RTDE server's sockets and clock (rtde_server.hpp): a poll loop over the listening socket,
// the optional script port and every client; non-blocking sends through a bounded queue.
#include "haptos/devices/rtde/rtde_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "session.hpp"

namespace haptos::sim::devices::rtde {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kReadChunk_B = 8192;
constexpr int kListenBacklog = 8;
// The script port accepts one program of at most this size.
constexpr std::size_t kMaxScript_B = 256 * 1024;
constexpr int kScriptReadTimeout_ms = 1000;

int listen_on(std::uint16_t port, std::uint16_t& bound) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  }
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(fd, kListenBacklog) != 0) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                             std::strerror(err));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  bound = ntohs(a.sin_port);
  return fd;
}

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

}  // namespace

RtdeServer::RtdeServer(const ServerOptions& options, Ur5eController controller)
    : options_(options), controller_(std::move(controller)) {
  listen_fd_ = listen_on(options.port, port_);
  set_nonblocking(listen_fd_);
  if (options.primary_port != 0U) {
    primary_fd_ = listen_on(options.primary_port, primary_port_);
    set_nonblocking(primary_fd_);
  }
}

RtdeServer::~RtdeServer() {
  for (auto& s : sessions_) {
    if (s->fd >= 0) {
      ::close(s->fd);
    }
  }
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
  }
  if (primary_fd_ >= 0) {
    ::close(primary_fd_);
  }
}

void RtdeServer::accept_clients() {
  for (int i = 0; i < kListenBacklog; ++i) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd < 0) {
      return;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    if (options_.socket_send_buffer_B > 0) {
      ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &options_.socket_send_buffer_B,
                   sizeof options_.socket_send_buffer_B);
    }
    auto s = std::make_unique<Session>();
    s->id = next_session_id_++;
    s->fd = fd;
    sessions_.push_back(std::move(s));
    ++stats_.connections;
  }
}

void RtdeServer::accept_script() {
  const int fd = ::accept4(primary_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) {
    return;
  }
  // The program arrives whole and the sender closes (boards/ur5e send_script); read to EOF.
  std::string text;
  std::vector<char> chunk(kReadChunk_B);
  while (text.size() < kMaxScript_B) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, kScriptReadTimeout_ms) != 1) {
      break;
    }
    const ssize_t k = ::recv(fd, chunk.data(), chunk.size(), 0);
    if (k <= 0) {
      break;
    }
    text.append(chunk.data(), static_cast<std::size_t>(k));
  }
  ::close(fd);
  ++stats_.scripts_received;
  // A program is a def ... end block; the emulated one is the shipped direct_torque loop.
  if (text.find("def ") != std::string::npos && text.find("direct_torque") != std::string::npos) {
    start_program(controller_);
    std::fprintf(stderr, "haptos-ursim: program received (%zu bytes), playing\n", text.size());
  } else {
    std::fprintf(stderr, "haptos-ursim: script of %zu bytes ignored (no direct_torque program)\n",
                 text.size());
  }
}

void RtdeServer::drop(Session& s, const std::string& why) {
  if (s.closed) {
    return;
  }
  std::fprintf(stderr, "haptos-ursim: client %llu dropped: %s\n",
               static_cast<unsigned long long>(s.id), why.c_str());
  ::close(s.fd);
  s.fd = -1;
  s.closed = true;
  // Its input variables are free again (rtde.md §8).
  for (auto it = input_owner_.begin(); it != input_owner_.end();) {
    it = it->second == &s ? input_owner_.erase(it) : std::next(it);
  }
}

void RtdeServer::flush(Session& s) {
  while (!s.closed && !s.tx.empty()) {
    const ssize_t k = ::send(s.fd, s.tx.data(), s.tx.size(), MSG_NOSIGNAL);
    if (k < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        drop(s, std::string("send: ") + std::strerror(errno));
      }
      return;
    }
    s.tx.erase(s.tx.begin(), s.tx.begin() + k);
  }
}

void RtdeServer::send_package(Session& s, std::size_t n_B) {
  if (s.closed || n_B == 0) {
    return;
  }
  // rtde.md §1: the controller hangs up on a client whose unread data overflow its buffer.
  if (s.tx.size() + n_B > options_.send_queue_B) {
    ++stats_.dropped_not_reading;
    drop(s, "not reading: " + std::to_string(s.tx.size()) + " bytes queued");
    return;
  }
  s.tx.insert(s.tx.end(), tx_.begin(), tx_.begin() + static_cast<std::ptrdiff_t>(n_B));
  flush(s);
}

void RtdeServer::read_session(Session& s) {
  std::uint8_t chunk[kReadChunk_B];
  const ssize_t k = ::recv(s.fd, chunk, sizeof chunk, 0);
  if (k == 0 || (k < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
    drop(s, k == 0 ? "closed by the client" : std::strerror(errno));
    return;
  }
  if (k < 0) {
    return;
  }
  s.rx.insert(s.rx.end(), chunk, chunk + k);
  std::size_t offset = 0;
  while (!s.closed) {
    ur::PackageView p{};
    const ur::RtdeError e = ur::frame_package(s.rx.data() + offset, s.rx.size() - offset, p);
    if (e == ur::RtdeError::kNeedMore) {
      break;
    }
    if (e != ur::RtdeError::kOk) {
      // The stream cannot be resynchronised after a bad size.
      ++stats_.bad_packages;
      send_text(s, std::string("closing: ") + ur::rtde_error_text(e), ur::MessageLevel::kError);
      flush(s);
      drop(s, ur::rtde_error_text(e));
      break;
    }
    handle(s, p);
    offset += p.total_B;
  }
  if (!s.closed) {
    s.rx.erase(s.rx.begin(), s.rx.begin() + static_cast<std::ptrdiff_t>(offset));
  }
}

bool RtdeServer::lockstep_ready() const {
  for (const auto& s : sessions_) {
    if (!s->closed && s->started && s->awaiting_input) {
      return false;
    }
  }
  return true;
}

void RtdeServer::step() {
  controller_step(controller_);
  ++stats_.steps;
  if (hook_) {
    hook_(controller_);
  }
  const Delivery delivery = scenario_hook_ ? scenario_hook_(controller_) : Delivery::kSend;
  if (delivery == Delivery::kWithhold) {
    return;
  }
  for (auto& s : sessions_) {
    if (!s->closed && s->started && s->has_output &&
        (controller_.steps - s->started_step) % s->decimation == 0U) {
      send_data(*s, delivery == Delivery::kHold);
    }
  }
}

void RtdeServer::run(const std::atomic<bool>& stop) {
  const auto period = std::chrono::microseconds(static_cast<int>(kControlPeriod_s * 1e6));
  auto next_tick = Clock::now() + period;
  const auto max_steps = static_cast<std::uint64_t>(std::llround(options_.duration_s / kControlPeriod_s));
  while (!stop.load() && (max_steps == 0U || stats_.steps < max_steps)) {
    bool lockstep_driven = false;
    bool any_started = false;
    for (const auto& s : sessions_) {
      lockstep_driven = lockstep_driven || (!s->closed && s->started && !s->inputs.empty());
      any_started = any_started || (!s->closed && s->started);
    }
    // Lockstep: the clients own the clock — no time passes before one has started, and the
    // simulation is over when the client that drove it has left.
    const bool paced = options_.lockstep && lockstep_driven;
    const bool frozen = options_.lockstep && !any_started;
    if (frozen && driven_ && sessions_.empty()) {
      break;
    }
    driven_ = driven_ || paced;
    if (paced && lockstep_ready()) {
      step();
      continue;
    }
    std::vector<pollfd> fds;
    fds.push_back({listen_fd_, POLLIN, 0});
    fds.push_back({primary_fd_, static_cast<short>(primary_fd_ >= 0 ? POLLIN : 0), 0});
    for (const auto& s : sessions_) {
      const short events = static_cast<short>(POLLIN | (s->tx.empty() ? 0 : POLLOUT));
      fds.push_back({s->closed ? -1 : s->fd, events, 0});
    }
    // Lockstep waits for inputs (bounded so that stop is seen); real time waits for the tick.
    constexpr std::int64_t kLockstepPoll_ns = 50'000'000;
    const std::int64_t until_tick_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(next_tick - Clock::now()).count();
    const std::int64_t wait_ns = paced || frozen ? kLockstepPoll_ns
                                                 : std::clamp<std::int64_t>(until_tick_ns, 0, kLockstepPoll_ns);
    constexpr std::int64_t kNsPerS = 1'000'000'000;
    const timespec timeout{static_cast<time_t>(wait_ns / kNsPerS), static_cast<long>(wait_ns % kNsPerS)};
    ::ppoll(fds.data(), static_cast<nfds_t>(fds.size()), &timeout, nullptr);
    if ((fds[0].revents & POLLIN) != 0) {
      accept_clients();
    }
    if (primary_fd_ >= 0 && (fds[1].revents & POLLIN) != 0) {
      accept_script();
    }
    for (std::size_t i = 2; i < fds.size() && i - 2 < sessions_.size(); ++i) {
      Session& s = *sessions_[i - 2];
      if (!s.closed && (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
        read_session(s);
      }
      if (!s.closed && (fds[i].revents & POLLOUT) != 0) {
        flush(s);
      }
    }
    sessions_.erase(std::remove_if(sessions_.begin(), sessions_.end(),
                                   [](const auto& s) { return s->closed; }),
                    sessions_.end());
    if (frozen) {
      next_tick = Clock::now() + period;
    } else if (!paced && Clock::now() >= next_tick) {
      step();
      next_tick += period;
      if (Clock::now() > next_tick + 10 * period) {
        next_tick = Clock::now() + period;  // rejoin the grid after a stall instead of bursting
      }
    }
  }
}

}  // namespace haptos::sim::devices::rtde
