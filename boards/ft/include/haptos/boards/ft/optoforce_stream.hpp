// The OptoForce General DAQ byte stream of a serial link (USB CDC /dev/ttyACM* or the UART,
// devices.md §2.1): frames have no delimiter, so they are found by their header and length and
// kept only when their checksum holds (devices.md §2.2: resync by scanning for the 4-byte header
// and verifying the checksum; a 7-byte config reply may sit between data frames, §2.3).
//
//   AA 07 08 N  counter status data csH csL   N = bytes between header and checksum:
//               N = 0x0A: 16 B, one 3-axis channel (OMD); N = 0x10: 22 B, 6-axis (HEX-E);
//               N = 0x1C: 34 B, four 3-axis channels
//   AA 00 50 01 err csH csL                   7 B, the reply to a config command
//   checksum = the u16 BE sum of every byte before it.
//
// Bytes that do not start a known header are skipped one at a time (skipped_B); a header whose
// checksum fails is counted (bad_checksums) and skipped by one byte, so a frame that starts
// inside the bad one is still found. Firmware side: a fixed buffer, bounded loops, no heap.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/boards/ft/optoforce.hpp"

namespace haptos::boards::ft {

inline constexpr std::size_t kOpto3AxisFrame_B = 16;
inline constexpr std::size_t kOpto4ChannelFrame_B = 34;
inline constexpr std::size_t kOptoMaxFrame_B = kOpto4ChannelFrame_B;
// Bytes kept between reads: enough for a burst of 16 HEX-E frames (a stalled 2 ms loop at the
// 1 kHz speed code is a few frames).
inline constexpr std::size_t kOptoStream_B = 16 * kOptoFrame_B;

enum class OptoItem : std::uint8_t {
  kNone = 0,        // no complete item yet
  kSixAxis = 1,     // a 22-byte HEX frame (decode_opto_frame)
  kThreeAxis = 2,   // a 16-byte single-channel 3-axis frame
  kFourChannel = 3, // a 34-byte four-channel 3-axis frame
  kReply = 4,       // a 7-byte config reply (decode_opto_reply)
};

struct OptoStream {
  std::array<std::uint8_t, kOptoStream_B> bytes{};
  std::size_t n_B = 0;
  std::uint32_t bad_checksums = 0;  // headers whose checksum failed
  std::uint64_t skipped_B = 0;      // bytes that started no known header
};

// Appends up to n bytes; returns how many fit (the rest must wait for next()).
std::size_t opto_stream_append(OptoStream& s, const std::uint8_t* p, std::size_t n) noexcept;
// Free bytes at the end of the buffer, to read into directly.
[[nodiscard]] std::size_t opto_stream_space(const OptoStream& s) noexcept;
// The next complete item, copied into out (n_B bytes), and removed from the stream; kNone when
// the stream holds no complete item (partial bytes stay).
OptoItem opto_stream_next(OptoStream& s, std::array<std::uint8_t, kOptoMaxFrame_B>& out,
                          std::size_t& n_B) noexcept;

}  // namespace haptos::boards::ft
