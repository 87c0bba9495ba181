// The OptoForce link over a serial device (opto_link.hpp): USB CDC /dev/ttyACM* or the DAQ's
// UART, devices.md §2.1-2.3.
#include "opto_serial.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace haptos::boards::ur5e::detail {
namespace {

constexpr std::int64_t kNsPerMs = 1'000'000;
constexpr std::int64_t kNsPerS = 1'000'000'000;
// Reads per poll: the stream buffer holds 16 frames, so a few reads take a burst after a stall.
constexpr std::uint32_t kMaxReadsPerPoll = 8;
// Reads while waiting for the config reply: each waits for bytes, so this bounds a device that
// streams without ever replying (1000 reads of at least one byte within the reply timeout).
constexpr std::uint32_t kMaxReplyReads = 1000;
constexpr std::uint32_t kMaxWriteRounds = 16;

std::int64_t monotonic_ms() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return (std::int64_t{ts.tv_sec} * kNsPerS + ts.tv_nsec) / kNsPerMs;
}

// Raw bytes, 1 Mbaud 8N1, no flow control, reads that never block (devices.md §2.1).
bool make_raw(int fd) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) {
    return false;
  }
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  static_cast<void>(::cfsetispeed(&t, B1000000));
  static_cast<void>(::cfsetospeed(&t, B1000000));
  if (::tcsetattr(fd, TCSANOW, &t) != 0) {
    return false;
  }
  static_cast<void>(::tcflush(fd, TCIOFLUSH));  // bytes from before the config command
  return true;
}

bool write_all(int fd, const std::uint8_t* p, std::size_t n) {
  std::size_t sent = 0;
  for (std::uint32_t i = 0; i < kMaxWriteRounds && sent < n; ++i) {
    pollfd w{fd, POLLOUT, 0};
    if (::poll(&w, 1, static_cast<int>(kOptoReplyTimeout_ms)) != 1) {
      return false;
    }
    const ssize_t k = ::write(fd, p + sent, n - sent);
    if (k < 0 && errno != EINTR && errno != EAGAIN) {
      return false;
    }
    sent += k > 0 ? static_cast<std::size_t>(k) : 0U;
  }
  return sent == n;
}

// Appends what the device has now; false on a read error or hang-up.
bool read_some(OptoLink& link) {
  const std::size_t room = ft::opto_stream_space(link.stream);
  if (room == 0U) {
    return true;
  }
  const ssize_t k = ::read(link.serial_fd, link.stream.bytes.data() + link.stream.n_B, room);
  if (k > 0) {
    link.stream.n_B += static_cast<std::size_t>(k);
    return true;
  }
  return k == 0 || errno == EAGAIN || errno == EINTR;
}

void fail(OptoLink& link, char* error, std::size_t error_B, const char* device, const char* why) {
  std::snprintf(error, error_B, "OptoForce %s: %s", device, why);
  opto_serial_close(link);
}

}  // namespace

void opto_serial_close(OptoLink& link) noexcept {
  if (link.serial_fd >= 0) {
    ::close(link.serial_fd);
  }
  link.serial_fd = -1;
  link.stream = ft::OptoStream{};
}

bool opto_serial_take(OptoLink& link) noexcept {
  bool got = false;
  for (std::uint32_t i = 0; i < kMaxReadsPerPoll; ++i) {
    const std::size_t before = link.stream.n_B;
    if (!read_some(link)) {
      break;  // unplugged: no frames, and the link turns kFault after kOptoStaleFrames packages
    }
    std::array<std::uint8_t, ft::kOptoMaxFrame_B> item{};
    std::size_t n = 0;
    for (std::size_t k = 0; k <= ft::kOptoStream_B / ft::kOptoReply_B; ++k) {
      const ft::OptoItem what = ft::opto_stream_next(link.stream, item, n);
      if (what == ft::OptoItem::kNone) {
        break;
      }
      if (what == ft::OptoItem::kSixAxis) {
        link.reading = ft::opto_update(link.config, link.driver, item.data(), n,
                                       link.fk.T_base_sensor.R);
        ++link.stats.frames;
        got = true;
      } else if (what != ft::OptoItem::kReply) {
        ++link.stats.foreign_frames;
      }
    }
    if (link.stream.n_B == before && ft::opto_stream_space(link.stream) > 0U) {
      break;  // nothing more has arrived
    }
  }
  link.stats.bad_checksums = link.stream.bad_checksums;
  link.stats.skipped_B = link.stream.skipped_B;
  return got;
}

}  // namespace haptos::boards::ur5e::detail

namespace haptos::boards::ur5e {

bool opto_link_open_serial(OptoLink& link, const char* device, char* error,
                           std::size_t error_B) noexcept {
  opto_link_close(link);
  link.driver = ft::OptoDriverState{};
  link.reading = ft::OptoReading{};
  link.stats = OptoLinkStats{};
  link.stream = ft::OptoStream{};
  link.packages_without_frame = 0;
  link.serial_fd = ::open(device, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (link.serial_fd < 0) {
    const int err = errno;
    const bool absent = err == ENOENT || err == ENODEV || err == ENXIO;
    std::snprintf(error, error_B, "OptoForce %s: %s", device,
                  absent ? "no such device (is the DAQ plugged in? USB shows as /dev/ttyACM*)"
                         : std::strerror(err));
    return false;
  }
  if (::isatty(link.serial_fd) == 0) {
    detail::fail(link, error, error_B, device, "not a tty (a DAQ is a serial device, /dev/ttyACM*)");
    return false;
  }
  if (!detail::make_raw(link.serial_fd)) {
    detail::fail(link, error, error_B, device, "cannot set raw 1 Mbaud 8N1");
    return false;
  }
  std::array<std::uint8_t, ft::kOptoConfig_B> bytes{};
  opto_link_config_command(bytes);
  if (!detail::write_all(link.serial_fd, bytes.data(), bytes.size())) {
    detail::fail(link, error, error_B, device, "cannot write the config command");
    return false;
  }
  // The reply; data frames that were already streaming before it are skipped.
  const std::int64_t deadline_ms = detail::monotonic_ms() + kOptoReplyTimeout_ms;
  bool framed = false;
  for (std::uint32_t i = 0; i < detail::kMaxReplyReads; ++i) {
    std::array<std::uint8_t, ft::kOptoMaxFrame_B> item{};
    std::size_t n = 0;
    const ft::OptoItem what = ft::opto_stream_next(link.stream, item, n);
    framed = framed || what != ft::OptoItem::kNone;
    std::uint8_t err = 0;
    if (what == ft::OptoItem::kReply && ft::decode_opto_reply(item.data(), n, err)) {
      if (err != 0U) {
        std::snprintf(error, error_B, "OptoForce %s: the DAQ refused the config command (error %u)",
                      device, static_cast<unsigned>(err));
        detail::opto_serial_close(link);
        return false;
      }
      link.open = true;
      return true;
    }
    if (what == ft::OptoItem::kThreeAxis || what == ft::OptoItem::kFourChannel) {
      detail::fail(link, error, error_B, device,
                   "a 3-axis DAQ (16- or 34-byte frames), not the 6-axis HEX-E (22-byte frames)");
      return false;
    }
    if (!framed && link.stream.skipped_B >= kOptoWrongHeader_B) {
      char why[96];
      std::snprintf(why, sizeof why,
                    "wrong frame header (%llu bytes without AA 07 08 or AA 00 50 01)",
                    static_cast<unsigned long long>(link.stream.skipped_B));
      detail::fail(link, error, error_B, device, why);
      return false;
    }
    if (what != ft::OptoItem::kNone) {
      continue;
    }
    const std::int64_t left_ms = deadline_ms - detail::monotonic_ms();
    pollfd p{link.serial_fd, POLLIN, 0};
    if (left_ms <= 0 || ::poll(&p, 1, static_cast<int>(left_ms)) != 1 ||
        !detail::read_some(link)) {
      break;
    }
  }
  char why[96];
  std::snprintf(why, sizeof why, "no reply to the config command within %u ms",
                static_cast<unsigned>(kOptoReplyTimeout_ms));
  detail::fail(link, error, error_B, device, why);
  return false;
}

}  // namespace haptos::boards::ur5e
