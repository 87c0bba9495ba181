// --board trc:... and --deadman lpt@... parsers (see spec.hpp). No heap, no stdio: errors are
// assembled into the caller's fixed buffer.
#include "haptos/boards/trc/spec.hpp"

#include "haptos/boards/trc/registers.hpp"

namespace haptos::boards::trc {
namespace {

constexpr std::size_t kMaxSpec_chars = 96;  // longer input is an error, never a long loop
constexpr std::uint64_t kMaxNumber = 0xFFFFFFFFFFFFULL;  // 48-bit physical addresses at most
constexpr std::uint32_t kMaxOctet = 255;
constexpr std::uint32_t kIpv4Octets = 4;
constexpr std::uint32_t kMaxUdpPort = 65535;
constexpr std::uint32_t kLptBits = 8;
constexpr std::uint64_t kHexBase = 16;
constexpr std::uint64_t kDecBase = 10;
constexpr std::uint64_t kHexLetterValue = 10;

void append(SpecError& err, std::size_t& at, const char* s) {
  for (std::size_t i = 0; i < kMaxSpec_chars && s[i] != '\0' && at + 1 < kSpecError_chars; ++i) {
    err.text[at++] = s[i];
  }
  err.text[at] = '\0';
}

bool fail(SpecError& err, const char* what, const char* spec, const char* hint) {
  std::size_t at = 0;
  append(err, at, "trc: ");
  append(err, at, what);
  append(err, at, " '");
  append(err, at, spec);
  append(err, at, "': ");
  append(err, at, hint);
  return false;
}

bool starts_with(const char* s, const char* prefix, std::size_t& len) {
  len = 0;
  for (; prefix[len] != '\0'; ++len) {
    if (s[len] != prefix[len]) {
      return false;
    }
  }
  return true;
}

std::size_t bounded_length(const char* s) {
  std::size_t n = 0;
  while (n <= kMaxSpec_chars && s[n] != '\0') {
    ++n;
  }
  return n;
}

int digit_value(char c, std::uint64_t base) {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (base == kHexBase && c >= 'a' && c <= 'f') {
    return c - 'a' + static_cast<int>(kHexLetterValue);
  }
  if (base == kHexBase && c >= 'A' && c <= 'F') {
    return c - 'A' + static_cast<int>(kHexLetterValue);
  }
  return -1;
}

// Parses a decimal or 0x-hex number at s[pos...], stopping at `stop` or the end.
bool parse_number(const char* s, std::size_t& pos, char stop, std::uint64_t& out) {
  std::uint64_t base = kDecBase;
  if (s[pos] == '0' && (s[pos + 1] == 'x' || s[pos + 1] == 'X')) {
    base = kHexBase;
    pos += 2;
  }
  std::uint64_t v = 0;
  std::size_t digits = 0;
  for (; digits < kMaxSpec_chars && s[pos] != '\0' && s[pos] != stop; ++pos, ++digits) {
    const int d = digit_value(s[pos], base);
    if (d < 0) {
      return false;
    }
    v = v * base + static_cast<std::uint64_t>(d);
    if (v > kMaxNumber) {
      return false;
    }
  }
  out = v;
  return digits > 0;
}

bool parse_ipv4(const char* s, std::size_t& pos, char* host) {
  std::size_t h = 0;
  for (std::uint32_t octet = 0; octet < kIpv4Octets; ++octet) {
    std::uint32_t v = 0;
    std::size_t digits = 0;
    for (; s[pos] >= '0' && s[pos] <= '9' && digits < 3; ++pos, ++digits) {
      v = v * static_cast<std::uint32_t>(kDecBase) + static_cast<std::uint32_t>(s[pos] - '0');
      host[h++] = s[pos];
    }
    if (digits == 0 || v > kMaxOctet) {
      return false;
    }
    const char sep = octet + 1 < kIpv4Octets ? '.' : ':';
    if (s[pos] != sep) {
      return false;
    }
    if (sep == '.') {
      host[h++] = '.';
    }
    ++pos;
  }
  host[h] = '\0';
  return true;
}

}  // namespace

bool parse_trc_board_spec(const char* spec, TrcBoardSpec& out, SpecError& err) noexcept {
  constexpr const char* kForms = "expected trc:sim@HOST:PORT, trc:port@BASE or trc:mem@BASE";
  if (spec == nullptr) {
    return fail(err, "board spec", "", kForms);
  }
  if (bounded_length(spec) > kMaxSpec_chars) {
    return fail(err, "board spec", "(too long)", kForms);
  }
  TrcBoardSpec r{};
  std::size_t pos = 0;
  std::size_t len = 0;
  if (starts_with(spec, "trc:sim@", len)) {
    pos = len;
    if (!parse_ipv4(spec, pos, r.host)) {
      return fail(err, "board spec", spec, "expected a dotted IPv4 host and ':PORT'");
    }
    std::uint64_t port = 0;
    if (!parse_number(spec, pos, '\0', port) || port == 0 || port > kMaxUdpPort) {
      return fail(err, "board spec", spec, "UDP port must be 1..65535");
    }
    r.kind = TrcBackendKind::kSimLink;
    r.udp_port = static_cast<std::uint16_t>(port);
  } else if (starts_with(spec, "trc:port@", len)) {
    pos = len;
    if (!parse_number(spec, pos, '\0', r.base) || r.base + kTrcWindow_B > kMaxIoPort + 1U) {
      return fail(err, "board spec", spec, "I/O base must be a number with base + 0x40 <= 0x10000");
    }
    r.kind = TrcBackendKind::kDevPort;
  } else if (starts_with(spec, "trc:mem@", len)) {
    pos = len;
    if (!parse_number(spec, pos, '\0', r.base) || r.base == 0 || r.base % kPageSize_B != 0) {
      return fail(err, "board spec", spec, "physical base must be a non-zero multiple of 0x1000");
    }
    r.kind = TrcBackendKind::kDevMem;
  } else {
    return fail(err, "board spec", spec, kForms);
  }
  out = r;
  return true;
}

bool parse_deadman_spec(const char* spec, DeadmanSpec& out, SpecError& err) noexcept {
  constexpr const char* kForm = "expected lpt@PORT:BIT or lpt@PORT:!BIT (BIT 0..7)";
  if (spec == nullptr || bounded_length(spec) > kMaxSpec_chars) {
    return fail(err, "dead-man spec", spec == nullptr ? "" : "(too long)", kForm);
  }
  std::size_t pos = 0;
  std::size_t len = 0;
  if (!starts_with(spec, "lpt@", len)) {
    return fail(err, "dead-man spec", spec, kForm);
  }
  pos = len;
  std::uint64_t io_port = 0;
  if (!parse_number(spec, pos, ':', io_port) || spec[pos] != ':' || io_port > kMaxIoPort) {
    return fail(err, "dead-man spec", spec, "I/O port must be 0..0xFFFF, then ':BIT'");
  }
  ++pos;
  DeadmanSpec r{};
  if (spec[pos] == '!') {
    r.active_low = true;
    ++pos;
  }
  std::uint64_t bit = 0;
  if (!parse_number(spec, pos, '\0', bit) || bit >= kLptBits) {
    return fail(err, "dead-man spec", spec, "BIT must be 0..7");
  }
  r.present = true;
  r.io_port = static_cast<std::uint16_t>(io_port);
  r.bit = static_cast<std::uint8_t>(bit);
  out = r;
  return true;
}

}  // namespace haptos::boards::trc
