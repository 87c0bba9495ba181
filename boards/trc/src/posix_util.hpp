// Small POSIX helpers the TRC backends share (host side of boards/trc).
#pragma once

#include <time.h>

#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace haptos::boards::trc::detail {

inline constexpr std::uint64_t kNs_per_s = 1000000000ULL;

inline std::uint64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kNs_per_s + static_cast<std::uint64_t>(ts.tv_nsec);
}

// One-line message into a fixed buffer (printf format, truncated to fit).
template <std::size_t N>
void set_error(char (&buf)[N], const char* format, ...) __attribute__((format(printf, 2, 3)));

template <std::size_t N>
void set_error(char (&buf)[N], const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, N, format, args);
  va_end(args);
}

// Why a device could not be opened, with the privilege hint for permission errors.
template <std::size_t N>
void set_open_error(char (&buf)[N], const char* path, int err, const char* privilege) {
  const bool denied = err == EACCES || err == EPERM;
  set_error(buf, "trc: cannot open %s: %s%s%s%s", path, std::strerror(err),
            denied ? " (needs " : "", denied ? privilege : "", denied ? ")" : "");
}

}  // namespace haptos::boards::trc::detail
