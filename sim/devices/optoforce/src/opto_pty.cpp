// The emulated OptoForce DAQ on a pseudo-terminal (opto_pty.hpp).
#include "haptos/devices/optoforce/opto_pty.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace haptos::devices::optoforce {
namespace {

namespace ft = boards::ft;

constexpr std::size_t kReadChunk_B = 256;
constexpr int kWriteWait_ms = 1000;
constexpr int kMaxWriteRounds = 64;

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("OptoForce pty: " + what + ": " + std::strerror(errno));
}

}  // namespace

OptoPty::OptoPty() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0) {
    fail("posix_openpt");
  }
  std::array<char, 64> name{};
  if (::grantpt(master_) != 0 || ::unlockpt(master_) != 0 ||
      ::ptsname_r(master_, name.data(), name.size()) != 0) {
    ::close(master_);
    fail("grantpt/unlockpt/ptsname");
  }
  device_ = name.data();
  slave_ = ::open(device_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  termios t{};
  if (slave_ < 0 || ::tcgetattr(slave_, &t) != 0) {
    ::close(master_);
    fail("open " + device_);
  }
  ::cfmakeraw(&t);
  static_cast<void>(::tcsetattr(slave_, TCSANOW, &t));
  static_cast<void>(::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL, 0) | O_NONBLOCK));
}

OptoPty::~OptoPty() {
  if (slave_ >= 0) {
    ::close(slave_);
  }
  if (master_ >= 0) {
    ::close(master_);
  }
}

std::size_t OptoPty::serve_config(OptoSensor& sensor) {
  std::array<std::uint8_t, kReadChunk_B> chunk{};
  for (;;) {
    const ssize_t k = ::read(master_, chunk.data(), chunk.size());
    if (k <= 0) {
      break;
    }
    rx_.insert(rx_.end(), chunk.begin(), chunk.begin() + k);
  }
  std::size_t answered = 0;
  for (;;) {
    const auto at = std::search(rx_.begin(), rx_.end(), ft::kOptoConfigHeader.begin(),
                                ft::kOptoConfigHeader.end());
    rx_.erase(rx_.begin(), at);  // bytes before a command header mean nothing to the DAQ
    if (rx_.size() < ft::kOptoConfig_B) {
      return answered;
    }
    write(opto_configure(sensor, rx_.data(), ft::kOptoConfig_B));
    rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(ft::kOptoConfig_B));
    ++answered;
  }
}

void OptoPty::write(const std::uint8_t* data, std::size_t n) {
  std::size_t sent = 0;
  for (int round = 0; round < kMaxWriteRounds && sent < n; ++round) {
    const ssize_t k = ::write(master_, data + sent, n - sent);
    if (k > 0) {
      sent += static_cast<std::size_t>(k);
      continue;
    }
    if (k < 0 && errno != EAGAIN && errno != EINTR) {
      fail("write");
    }
    pollfd p{master_, POLLOUT, 0};
    static_cast<void>(::poll(&p, 1, kWriteWait_ms));
  }
  if (sent != n) {
    throw std::runtime_error("OptoForce pty: the board does not read " + device_);
  }
}

}  // namespace haptos::devices::optoforce
