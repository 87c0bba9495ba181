// The RTDE client's transport: one TCP connection to the controller's port 30004 (Linux), a
// fixed receive buffer that frames packages out of the byte stream, request → reply with the
// text messages that may arrive in between (rtde.md §9), and a plain TCP send for the URScript
// upload on the primary/secondary port. No heap, no exceptions: errors are one line in
// RtdeClient::error.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/boards/ur5e/rtde_codec.hpp"

namespace haptos::boards::ur5e {

// Bytes of stream kept between reads: four packages of the largest size.
inline constexpr std::size_t kRxBuffer_B = 4 * kMaxPackage_B;
inline constexpr std::size_t kClientError_B = 200;
// rtde.md §9: URCL retries a request up to 5 times while text messages come in between; here the
// reply may be preceded by at most this many other packages (text messages, data).
inline constexpr std::uint32_t kMaxPackagesBeforeReply = 64;

enum class ClientResult : std::uint8_t {
  kOk = 0,
  kTimeout = 1,  // nothing (complete) within the timeout
  kClosed = 2,   // the controller closed the connection
  kError = 3,    // socket or protocol failure, see error
};

struct RtdeClient {
  int fd = -1;
  std::array<std::uint8_t, kRxBuffer_B> rx{};
  std::size_t rx_B = 0;
  std::size_t consumed_B = 0;  // bytes of the package last returned, dropped on the next receive
  PackageBuffer tx{};
  PackageBuffer newest{};          // rtde_receive_newest's package
  TextMessage last_message{};      // the controller's last text message
  std::uint64_t messages_seen = 0;
  std::array<char, kClientError_B> error{};
};

// Connects to ipv4:port (host byte order) within timeout_ms; TCP_NODELAY (rtde.md §1).
[[nodiscard]] ClientResult rtde_connect(RtdeClient& c, std::uint32_t ipv4, std::uint16_t port,
                                        std::uint32_t timeout_ms) noexcept;
// Sends c.tx[0..n_B). n_B = 0 (an encoder ran out of buffer) is an error.
[[nodiscard]] ClientResult rtde_send(RtdeClient& c, std::size_t n_B) noexcept;
// The next complete package within timeout_ms (negative: wait forever). The view points into
// c.rx and stays valid until the next call. Text messages are returned like any package.
[[nodiscard]] ClientResult rtde_receive(RtdeClient& c, int timeout_ms, PackageView& out) noexcept;
// Sends c.tx[0..n_B) and waits for the package of `reply_type`, skipping (and recording) text
// messages and data packages that arrive first.
[[nodiscard]] ClientResult rtde_request(RtdeClient& c, std::size_t n_B, PackageType reply_type,
                                        int timeout_ms, PackageView& reply) noexcept;
// The newest data package: waits up to timeout_ms for a first one, then takes, without waiting,
// every further data package the stream already holds. The robot owns the clock (rtde.md §5: it
// always sends its newest sample and never re-sends): a data package read while a later one has
// already arrived is late, however the wall clock went. superseded counts the data packages
// passed over for a later one; the view points into c.newest. Text messages in between are recorded and
// skipped, as are stray replies.
[[nodiscard]] ClientResult rtde_receive_newest(RtdeClient& c, int timeout_ms, PackageView& out,
                                               std::uint32_t& superseded) noexcept;
void rtde_close(RtdeClient& c) noexcept;

// Sends `text` to ipv4:port over a fresh TCP connection and closes it: how a URScript program is
// handed to the controller's primary (30001) or secondary (30002) interface (rtde.md §11).
[[nodiscard]] bool send_script(std::uint32_t ipv4, std::uint16_t port, const char* text,
                               std::size_t n_B, std::uint32_t timeout_ms,
                               std::array<char, kClientError_B>& error) noexcept;

}  // namespace haptos::boards::ur5e
