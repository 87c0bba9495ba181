// UDP helpers shared by the firmware process and the sim board (boards/sim-link/README.md):
// `udp://host:port` and `host:port` parsing, one IPv4 datagram endpoint (bind, connect, send,
// receive with a timeout, non-blocking drain) and wire frames over it (one frame per datagram,
// shared/include/haptos/wire/README.md "Links").
//
// POSIX only. Nothing here allocates or throws: parse errors and socket errors are one-line
// messages in caller-provided or static storage, so the firmware process's cycle can use it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/wire/decode_any.hpp"
#include "haptos/wire/decode_reason.hpp"
#include "haptos/wire/frame_codec.hpp"
#include "haptos/wire/protocol.hpp"

namespace haptos::boards::sim_link {

// Longest host text accepted ("127.0.0.1", "localhost", a dotted quad): names are resolved once
// at startup, never on the cycle.
inline constexpr std::size_t kHostMax_chars = 63;
// One-line error messages: long enough to quote the offending text.
inline constexpr std::size_t kErrorText_B = 160;

// A fixed-size, NUL-terminated one-line message.
struct ErrorText {
  std::array<char, kErrorText_B> text{};
  [[nodiscard]] const char* c_str() const noexcept { return text.data(); }
};

// An IPv4 address and port, both in host byte order.
struct UdpAddress {
  std::array<char, kHostMax_chars + 1> host{};  // as written (for messages)
  std::uint32_t ipv4 = 0;                       // e.g. 0x7F000001 for 127.0.0.1
  std::uint16_t port = 0;                       // 0: any (bind to an ephemeral port)
};

// Parses "udp://HOST:PORT". HOST is a dotted IPv4 quad or "localhost"; PORT 0..65535 (0 only
// when allow_port_zero, for binding an ephemeral port). false and a one-line `error` otherwise.
[[nodiscard]] bool parse_udp_url(const char* url, bool allow_port_zero, UdpAddress& out,
                                 ErrorText& error) noexcept;
// Parses "HOST:PORT" (the part after "sim@" or "trc:sim@" in a --board spec); same rules.
[[nodiscard]] bool parse_host_port(const char* text, bool allow_port_zero, UdpAddress& out,
                                   ErrorText& error) noexcept;

enum class UdpResult : std::uint8_t {
  kOk = 0,
  kTimeout = 1,  // nothing arrived within the timeout (or nothing pending, for a drain)
  kError = 2,    // the socket failed; UdpSocket::error says how
};

// One UDP socket. Without connect(), the socket replies to whoever sent the last datagram it
// received (the sim board learns the firmware's address from its first frame this way).
struct UdpSocket {
  int fd = -1;
  UdpAddress local{};           // after bind: the port actually bound
  std::uint32_t peer_ipv4 = 0;  // where send() goes
  std::uint16_t peer_port = 0;
  bool has_peer = false;
  bool connected = false;  // peer fixed by udp_connect (datagrams from others are dropped)
  ErrorText error{};       // the last kError, one line
};

// Opens a socket bound to `local` (port 0: an ephemeral port, then written to sock.local.port).
[[nodiscard]] UdpResult udp_bind(UdpSocket& sock, const UdpAddress& local) noexcept;
// Opens a socket on an ephemeral local port that sends to and receives only from `peer`.
[[nodiscard]] UdpResult udp_connect(UdpSocket& sock, const UdpAddress& peer) noexcept;
// Sends one datagram to the peer. kError when there is no peer yet or the kernel refused.
[[nodiscard]] UdpResult udp_send(UdpSocket& sock, const std::uint8_t* data,
                                 std::size_t n_B) noexcept;
// Receives one datagram into buf (a longer one is truncated and reported as its real length so
// the decoder rejects it). timeout_ns = 0: do not wait. kTimeout when nothing came in time.
[[nodiscard]] UdpResult udp_recv(UdpSocket& sock, std::uint8_t* buf, std::size_t cap_B,
                                 std::uint64_t timeout_ns, std::size_t& n_B) noexcept;
// Discards every datagram already queued; returns how many.
std::size_t udp_drain(UdpSocket& sock) noexcept;
void udp_close(UdpSocket& sock) noexcept;

// Receive buffer for any wire frame, with room to see that a datagram was too long.
inline constexpr std::size_t kRecvBuffer_B = wire::kWireMaxFrame_B + 1;

// Encodes f and sends it as one datagram. kError also when the encoder refuses f.
template <wire::WireFrame F>
[[nodiscard]] UdpResult send_frame(UdpSocket& sock, const F& f) noexcept {
  std::array<std::uint8_t, wire::kFrameSize_B<F>> buf{};
  const std::size_t n_B = wire::encode(f, buf.data(), buf.size());
  if (n_B == 0) {
    return UdpResult::kError;
  }
  return udp_send(sock, buf.data(), n_B);
}

// The outcome of receiving one frame: the socket result, and when a datagram came, how it decoded.
struct FrameRecv {
  UdpResult io = UdpResult::kTimeout;
  wire::DecodeReason decode = wire::DecodeReason::kOk;  // meaningful when io == kOk
  std::size_t n_B = 0;                                  // datagram size
};

// Waits up to timeout_ns for one datagram and decodes it as any kind into out (untouched unless
// io == kOk and decode == kOk). A datagram that does not decode is consumed and reported.
[[nodiscard]] FrameRecv recv_any_frame(UdpSocket& sock, std::uint64_t timeout_ns,
                                       wire::AnyFrame& out) noexcept;

// Raw-byte variant for recorders: the datagram is left in buf[0..n_B), decoded into out.
[[nodiscard]] FrameRecv recv_any_frame_bytes(UdpSocket& sock, std::uint64_t timeout_ns,
                                             std::uint8_t* buf, std::size_t cap_B,
                                             wire::AnyFrame& out) noexcept;

}  // namespace haptos::boards::sim_link
