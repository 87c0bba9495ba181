// NetFtClient: UDP RDT client of an ATI Net F/T box (ref devices.md §3.1). Host side.
#include "haptos/boards/ft/netft_client.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace haptos::boards::ft {

std::array<std::uint8_t, kRdtRequest_B> rdt_request(std::uint16_t command,
                                                    std::uint32_t sample_count) noexcept {
  constexpr unsigned kByte_bits = 8;
  return {static_cast<std::uint8_t>(kRdtCommandHeader >> kByte_bits),
          static_cast<std::uint8_t>(kRdtCommandHeader & 0xFFU),
          static_cast<std::uint8_t>(command >> kByte_bits),
          static_cast<std::uint8_t>(command & 0xFFU),
          static_cast<std::uint8_t>(sample_count >> (3 * kByte_bits)),
          static_cast<std::uint8_t>(sample_count >> (2 * kByte_bits)),
          static_cast<std::uint8_t>(sample_count >> kByte_bits),
          static_cast<std::uint8_t>(sample_count & 0xFFU)};
}

NetFtClient::~NetFtClient() {
  close();
}

bool NetFtClient::open(const std::string& host, std::uint16_t port) {
  close();
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    error_ = "netft: bad IPv4 address '" + host + "'";
    return false;
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    error_ = std::string("netft: socket: ") + std::strerror(errno);
    return false;
  }
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    error_ = "netft: connect " + host + ": " + std::strerror(errno);
    close();
    return false;
  }
  return true;
}

bool NetFtClient::send_command(std::uint16_t command) {
  if (fd_ < 0) {
    error_ = "netft: not open";
    return false;
  }
  const auto request = rdt_request(command, 0);
  if (::send(fd_, request.data(), request.size(), 0) != static_cast<ssize_t>(request.size())) {
    error_ = std::string("netft: send: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool NetFtClient::start_streaming() {
  return send_command(kRdtCmdStartRealtime);
}
bool NetFtClient::bias() {
  return send_command(kRdtCmdSetBias);
}
bool NetFtClient::stop() {
  return send_command(kRdtCmdStop);
}

bool NetFtClient::poll_newest(std::array<std::uint8_t, kRdtRecord_B>& bytes) {
  if (fd_ < 0) {
    return false;
  }
  // One record per datagram in real-time mode; anything of another size is skipped.
  constexpr std::size_t kRxBuffer_B = 512;
  std::uint8_t buf[kRxBuffer_B];
  bool got = false;
  for (;;) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0) {
      break;  // EAGAIN: drained (other errors: nothing to read either)
    }
    if (static_cast<std::size_t>(n) == kRdtRecord_B) {
      std::memcpy(bytes.data(), buf, kRdtRecord_B);
      got = true;
    }
  }
  return got;
}

void NetFtClient::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

}  // namespace haptos::boards::ft
