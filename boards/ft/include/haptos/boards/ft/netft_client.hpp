// NetFtClient: host-side (Linux) UDP client of a real ATI Net F/T box (devices.md §3.1): RDT
// requests to UDP 49152 (0x0002 start real-time streaming, 0x0042 software bias, 0x0000 stop) and a
// non-blocking receive that keeps only the newest record. Target haptos_ft_netft.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "haptos/boards/ft/rdt_record.hpp"

namespace haptos::boards::ft {

inline constexpr std::uint16_t kNetFtRdtPort = 49152;
inline constexpr std::uint16_t kRdtCommandHeader = 0x1234;
inline constexpr std::uint16_t kRdtCmdStop = 0x0000;
inline constexpr std::uint16_t kRdtCmdStartRealtime = 0x0002;
inline constexpr std::uint16_t kRdtCmdSetBias = 0x0042;
inline constexpr std::size_t kRdtRequest_B = 8;

// The 8-byte big-endian request: header 0x1234, command, sample count (0 = infinite).
std::array<std::uint8_t, kRdtRequest_B> rdt_request(std::uint16_t command,
                                                    std::uint32_t sample_count) noexcept;

class NetFtClient {
 public:
  NetFtClient() = default;
  NetFtClient(const NetFtClient&) = delete;
  NetFtClient& operator=(const NetFtClient&) = delete;
  ~NetFtClient();

  // Opens a UDP socket towards host:port (dotted IPv4). False with last_error() on failure.
  bool open(const std::string& host, std::uint16_t port = kNetFtRdtPort);
  bool start_streaming();  // command 0x0002, sample count 0 (infinite)
  bool bias();             // command 0x0042
  bool stop();             // command 0x0000
  // Drains every datagram waiting on the socket without blocking; the newest 36-byte record
  // lands in `bytes`. False when none arrived since the last call.
  bool poll_newest(std::array<std::uint8_t, kRdtRecord_B>& bytes);
  void close();
  [[nodiscard]] const std::string& last_error() const { return error_; }

 private:
  bool send_command(std::uint16_t command);
  int fd_ = -1;
  std::string error_;
};

}  // namespace haptos::boards::ft
