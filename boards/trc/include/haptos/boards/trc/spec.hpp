// Parsers of the command-line specs of the TRC board (used by haptos-fw):
//   --board trc:sim@127.0.0.1:47100   sim link to the sim board's UDP port (dotted IPv4:port)
//   --board trc:port@0x2BC            /dev/port at I/O base 0x2BC (x86 port I/O, trc.md §1)
//   --board trc:mem@0xD0000           /dev/mem mmap at physical base 0xD0000 (page aligned)
//   --deadman lpt@0x379:7             dead-man switch on bit 7 of I/O port 0x379 (parallel-port
//                                     status); "lpt@0x379:!7" when the switch reads active low
// Firmware-side: no heap; errors are one line in caller storage.
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::boards::trc {

enum class TrcBackendKind : std::uint8_t { kSimLink = 0, kDevPort = 1, kDevMem = 2 };

inline constexpr std::size_t kSpecHost_chars = 16;  // "255.255.255.255" + NUL
inline constexpr std::size_t kSpecError_chars = 128;
inline constexpr std::uint32_t kMaxIoPort = 0xFFFF;  // x86 I/O space is 64 KiB
inline constexpr std::uint32_t kPageSize_B = 4096;

struct TrcBoardSpec {
  TrcBackendKind kind = TrcBackendKind::kSimLink;
  char host[kSpecHost_chars] = {};  // kSimLink: dotted IPv4
  std::uint16_t udp_port = 0;       // kSimLink
  std::uint64_t base = 0;           // kDevPort: I/O port base; kDevMem: physical address
};

struct DeadmanSpec {
  bool present = false;
  std::uint16_t io_port = 0;  // e.g. 0x379, LPT1 status
  std::uint8_t bit = 0;       // 0..7
  bool active_low = false;    // held when the bit reads 0
};

struct SpecError {
  char text[kSpecError_chars] = {};
};

// True on success; false with a one-line message in err ("trc: ...").
bool parse_trc_board_spec(const char* spec, TrcBoardSpec& out, SpecError& err) noexcept;
bool parse_deadman_spec(const char* spec, DeadmanSpec& out, SpecError& err) noexcept;

}  // namespace haptos::boards::trc
