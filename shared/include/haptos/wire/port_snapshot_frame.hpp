// PortSnapshotFrame: sim board -> firmware, once per simulated step (and on request mid-cycle).
// The sim-link stand-in for what a TRC004 + TRC006 PC would read with port I/O: the card's whole
// 0x40-byte read window, the operator switches, and one ATI Net F/T RDT record as the sensor sent
// it. The firmware's TRC board (boards/trc, SimLinkBackend) serves read16() from trc_regs and
// builds its SensorFrame from it; see README.md "Port-level sim link".
//
// inject: fault-injector bits of the simulator. The board interprets only kInjectDropped; every
// other bit is passed through opaque (the simulator may mark its own injections for the record).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "haptos/wire/byte_io.hpp"
#include "haptos/wire/field_checks.hpp"
#include "haptos/wire/protocol.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::wire {

// 16-bit words of the TRC004 read window: word k is the register at offset 2k (0x00..0x3E).
inline constexpr std::size_t kTrcRegWords = 32;
// One ATI Net F/T RDT record, big-endian as the sensor sends it (ref devices.md §3.1).
inline constexpr std::size_t kFtRdtRecord_B = 36;

// Bits of PortSnapshotFrame::flags.
inline constexpr std::uint8_t kPortSnapshotLockstep = 1U << 0U;  // the sim board owns the clock
inline constexpr std::uint8_t kPortSnapshotFlagsDefined = kPortSnapshotLockstep;

// Bits of PortSnapshotFrame::inject.
// This step's sample is lost: the board returns kTimeout and keeps its last SensorFrame.
inline constexpr std::uint32_t kInjectDropped = 1U << 0U;

// din may carry the switch bits and the per-joint amp-ok / brake bits of SensorFrame::din.
inline constexpr std::uint32_t kPortSnapshotDinDefined = kDinSwitchesDefined |
                                                         (kAllJointsMask << kDinAmpOkShift) |
                                                         (kAllJointsMask << kDinBrakeReleasedShift);

struct PortSnapshotFrame {
  static constexpr FrameKind kKind = FrameKind::kPortSnapshot;
  static constexpr std::size_t kPayload_B = kPortSnapshotPayload_B;

  std::uint32_t seq = 0;       // header: sim board's snapshot counter
  std::uint64_t t_ns = 0;      // header: sim board clock when the snapshot was taken
  std::uint64_t t_sim_ns = 0;  // simulated time of the plant state in trc_regs
  std::uint32_t sim_step = 0;  // step index of that state
  std::uint8_t flags = 0;      // kPortSnapshot* bits
  std::array<std::uint16_t, kTrcRegWords> trc_regs{};  // TRC004 read view, word k = offset 2k
  std::uint32_t din = 0;                               // kDin* bits of the operator switches
  std::uint8_t ft_valid = 0;                           // 1: ft_rdt holds a record; 0: no sensor
  std::array<std::uint8_t, kFtRdtRecord_B> ft_rdt{};   // RDT record bytes, big-endian
  std::uint32_t inject = 0;                            // kInject* bits

  bool operator==(const PortSnapshotFrame&) const = default;
};

template <class Io, class F>
requires std::is_same_v<std::remove_const_t<F>, PortSnapshotFrame>
constexpr void fields(Io& io, F& f) {
  io("t_sim_ns", f.t_sim_ns);
  io("sim_step", f.sim_step);
  io("flags", f.flags);
  io("trc_regs", f.trc_regs);
  io("din", f.din);
  io("ft_valid", f.ft_valid);
  io("ft_rdt", f.ft_rdt);
  io("inject", f.inject);
}
static_assert(fields_size_B<PortSnapshotFrame>() == PortSnapshotFrame::kPayload_B);

constexpr bool fields_valid(const PortSnapshotFrame& f) {
  if ((f.flags & ~kPortSnapshotFlagsDefined) != 0U || f.ft_valid > 1U ||
      (f.din & ~kPortSnapshotDinDefined) != 0U) {
    return false;
  }
  // Without a sensor the record is all zero, so each snapshot has one byte string.
  return f.ft_valid == 1U || tail_is_zero(f.ft_rdt, 0);
}

// Register word at byte offset `offset` (even, < 0x40) of the read view.
constexpr std::uint16_t snapshot_reg(const PortSnapshotFrame& f, std::uint8_t offset) {
  return f.trc_regs[(offset / 2U) % kTrcRegWords];
}

}  // namespace haptos::wire
