// PortWriteFrame: firmware -> sim board, the TRC004 register writes of one servo cycle (or of the
// part of a cycle before a mid-cycle read). The emulator applies them in order, so presets, index
// clear/re-arm pulses and A/D starts have their register side effects exactly as port writes would.
//
//   kPortWriteEndOfCycle     the cycle's last batch: in lockstep the sim board may now step.
//   kPortWriteSnapshotWanted a mid-cycle read follows (A/D polling during calibration): answer with
//                            a fresh PortSnapshotFrame of the same step, without stepping.
//
// The writes are two parallel arrays (offsets, then values) so that every field is a plain array
// of one scalar type, like every other frame; write k is (write_offset[k], write_value[k]).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "haptos/wire/byte_io.hpp"
#include "haptos/wire/field_checks.hpp"
#include "haptos/wire/protocol.hpp"

namespace haptos::wire {

inline constexpr std::size_t kPortWriteMax = 24;
// Register offsets are even byte offsets in the card's 0x40-byte window (ref trc.md §1).
inline constexpr std::uint8_t kPortWindow_B = 0x40;

inline constexpr std::uint8_t kPortWriteEndOfCycle = 1U << 0U;
inline constexpr std::uint8_t kPortWriteSnapshotWanted = 1U << 1U;
inline constexpr std::uint8_t kPortWriteFlagsDefined =
    kPortWriteEndOfCycle | kPortWriteSnapshotWanted;

struct PortWriteFrame {
  static constexpr FrameKind kKind = FrameKind::kPortWrite;
  static constexpr std::size_t kPayload_B = kPortWritePayload_B;

  std::uint32_t seq = 0;      // header: firmware's PortWrite counter
  std::uint64_t t_ns = 0;     // header: firmware clock when sent
  std::uint32_t cycle = 0;    // firmware servo cycle these writes belong to
  std::uint8_t flags = 0;     // kPortWrite* bits
  std::uint8_t n_writes = 0;  // writes used, <= kPortWriteMax
  std::array<std::uint8_t, kPortWriteMax> write_offset{};  // register byte offset of write k
  std::array<std::uint16_t, kPortWriteMax> write_value{};  // 16-bit word written by write k

  bool operator==(const PortWriteFrame&) const = default;
};

template <class Io, class F>
requires std::is_same_v<std::remove_const_t<F>, PortWriteFrame>
constexpr void fields(Io& io, F& f) {
  io("cycle", f.cycle);
  io("flags", f.flags);
  io("n_writes", f.n_writes);
  io("write_offset", f.write_offset);
  io("write_value", f.write_value);
}
static_assert(fields_size_B<PortWriteFrame>() == PortWriteFrame::kPayload_B);

constexpr bool fields_valid(const PortWriteFrame& f) {
  if ((f.flags & ~kPortWriteFlagsDefined) != 0U || f.n_writes > kPortWriteMax) {
    return false;
  }
  for (std::size_t k = 0; k < f.n_writes; ++k) {
    if (f.write_offset[k] >= kPortWindow_B || (f.write_offset[k] & 1U) != 0U) {
      return false;
    }
  }
  return tail_is_zero(f.write_offset, f.n_writes) && tail_is_zero(f.write_value, f.n_writes);
}

// Appends one write; false (frame unchanged) when the frame is full or the offset is invalid.
constexpr bool port_write_push(PortWriteFrame& f, std::uint8_t offset, std::uint16_t value) {
  if (f.n_writes >= kPortWriteMax || offset >= kPortWindow_B || (offset & 1U) != 0U) {
    return false;
  }
  f.write_offset[f.n_writes] = offset;
  f.write_value[f.n_writes] = value;
  ++f.n_writes;
  return true;
}

}  // namespace haptos::wire
