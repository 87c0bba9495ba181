// udp://host:port and host:port parsing (udp.hpp). Hand-written over the C string so that it
// neither allocates nor resolves names: only dotted IPv4 quads and "localhost" are accepted, which
// is all a lockstep run on one machine or a rig on a private network needs.
#include <cstdio>
#include <cstring>

#include "haptos/boards/sim_link/udp.hpp"

namespace haptos::boards::sim_link {
namespace {

constexpr char kUdpScheme[] = "udp://";
constexpr std::size_t kUdpScheme_chars = sizeof(kUdpScheme) - 1;
constexpr char kLocalhost[] = "localhost";
constexpr std::uint32_t kLoopbackIpv4 = 0x7F000001U;  // 127.0.0.1
constexpr std::uint32_t kOctetMax = 255;
constexpr std::uint32_t kPortMax = 65535;
constexpr int kOctets = 4;
constexpr std::uint32_t kBitsPerOctet = 8;
constexpr std::uint32_t kDecimalBase = 10;
constexpr std::size_t kPortMax_digits = 5;

void set_error(ErrorText& error, const char* what, const char* text) noexcept {
  std::snprintf(error.text.data(), error.text.size(), "%s '%s'", what, text);
}

bool is_digit(char c) noexcept {
  return c >= '0' && c <= '9';
}

// Parses a run of decimal digits [p, end) of at most max_digits into value.
bool parse_decimal(const char* p, const char* end, std::size_t max_digits,
                   std::uint32_t& value) noexcept {
  const auto n = static_cast<std::size_t>(end - p);
  if (n == 0 || n > max_digits) {
    return false;
  }
  std::uint32_t v = 0;
  for (const char* c = p; c != end; ++c) {
    if (!is_digit(*c)) {
      return false;
    }
    v = v * kDecimalBase + static_cast<std::uint32_t>(*c - '0');
  }
  value = v;
  return true;
}

bool parse_ipv4(const char* p, const char* end, std::uint32_t& ipv4) noexcept {
  constexpr std::size_t kOctetMax_digits = 3;
  std::uint32_t address = 0;
  const char* start = p;
  for (int octet = 0; octet < kOctets; ++octet) {
    const char* stop = start;
    while (stop != end && *stop != '.') {
      ++stop;
    }
    std::uint32_t value = 0;
    if (!parse_decimal(start, stop, kOctetMax_digits, value) || value > kOctetMax) {
      return false;
    }
    address = (address << kBitsPerOctet) | value;
    const bool last = octet == kOctets - 1;
    if (last != (stop == end)) {
      return false;  // too few or too many octets
    }
    start = stop + 1;
  }
  ipv4 = address;
  return true;
}

// Parses HOST:PORT in `text`; messages quote `shown` (the whole flag value).
bool parse_host_port_in(const char* text, const char* shown, bool allow_port_zero, UdpAddress& out,
                        ErrorText& error) noexcept {
  if (*text == '\0') {
    set_error(error, "empty address, expected HOST:PORT, got", shown);
    return false;
  }
  const char* colon = std::strrchr(text, ':');
  if (colon == nullptr) {
    set_error(error, "missing ':PORT' in", shown);
    return false;
  }
  const auto host_chars = static_cast<std::size_t>(colon - text);
  if (host_chars == 0) {
    set_error(error, "missing host before ':PORT' in", shown);
    return false;
  }
  if (host_chars > kHostMax_chars) {
    set_error(error, "host too long in", shown);
    return false;
  }
  UdpAddress address{};
  std::memcpy(address.host.data(), text, host_chars);
  address.host[host_chars] = '\0';
  if (std::strcmp(address.host.data(), kLocalhost) == 0) {
    address.ipv4 = kLoopbackIpv4;
  } else if (!parse_ipv4(text, colon, address.ipv4)) {
    set_error(error, "host is not an IPv4 address (a.b.c.d or localhost) in", shown);
    return false;
  }
  const char* port_begin = colon + 1;
  const char* port_end = port_begin + std::strlen(port_begin);
  std::uint32_t port = 0;
  if (!parse_decimal(port_begin, port_end, kPortMax_digits, port) || port > kPortMax) {
    set_error(error, "port is not a number 0..65535 in", shown);
    return false;
  }
  if (port == 0 && !allow_port_zero) {
    set_error(error, "port 0 is not allowed here in", shown);
    return false;
  }
  address.port = static_cast<std::uint16_t>(port);
  out = address;
  return true;
}

}  // namespace

bool parse_host_port(const char* text, bool allow_port_zero, UdpAddress& out,
                     ErrorText& error) noexcept {
  const char* safe = text == nullptr ? "" : text;
  return parse_host_port_in(safe, safe, allow_port_zero, out, error);
}

bool parse_udp_url(const char* url, bool allow_port_zero, UdpAddress& out,
                   ErrorText& error) noexcept {
  if (url == nullptr || std::strncmp(url, kUdpScheme, kUdpScheme_chars) != 0) {
    set_error(error, "expected udp://HOST:PORT, got", url == nullptr ? "" : url);
    return false;
  }
  return parse_host_port_in(url + kUdpScheme_chars, url, allow_port_zero, out, error);
}

}  // namespace haptos::boards::sim_link
