// TrcPort: the narrowest interface to a TRC004 behind its TRC006 — 16-bit register reads and
// writes at byte offsets in the card's 0x40-byte window, plus cycle hooks. Backends: /dev/port
// (x86 port I/O, the card's real access method, trc.md §1), /dev/mem (mmap of a physical base) and
// the sim link (UDP to the sim board's register emulator, wire PortSnapshot/PortWrite frames).
//
// Contract:
//   open()         claims the device; kError with last_error() on failure.
//   begin_cycle()  before the cycle's first read. Real cards: kOk at once. Sim link: waits for
//                  the step's snapshot (lockstep: up to kLockstepWait_ns wall time, then kClosed;
//                  real time: up to one period, then kTimeout; a dropped or corrupted snapshot:
//                  kTimeout).
//   read16/write16 register access; a failed access sets io_failed() until the next begin_cycle.
//   end_cycle()    after the cycle's last write (sim link: ships the writes, the sim may step).
//   close()        ships pending writes and releases the device; safe to call twice.
//   aux_inputs()   what the cycle saw besides registers: operator switches, F/T record, sim time.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/board.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"

namespace haptos::boards::trc {

struct TrcAuxInputs {
  bool have_din = false;  // din is meaningful (sim switches, or a configured dead-man input)
  std::uint32_t din = 0;  // SensorFrame kDin* switch bits
  bool ft_valid = false;  // ft_rdt holds one RDT record
  std::array<std::uint8_t, wire::kFtRdtRecord_B> ft_rdt{};
  std::uint64_t t_sim_ns = 0;  // lockstep: simulated time of this cycle's sample
  std::uint32_t sim_step = 0;
};

class TrcPort {
 public:
  TrcPort() = default;
  TrcPort(const TrcPort&) = delete;
  TrcPort& operator=(const TrcPort&) = delete;

  [[nodiscard]] virtual IoResult open() noexcept = 0;
  [[nodiscard]] virtual IoResult begin_cycle() noexcept = 0;
  [[nodiscard]] virtual std::uint16_t read16(std::uint8_t offset) noexcept = 0;
  virtual void write16(std::uint8_t offset, std::uint16_t value) noexcept = 0;
  [[nodiscard]] virtual IoResult end_cycle() noexcept = 0;
  virtual void close() noexcept = 0;
  [[nodiscard]] virtual bool io_failed() const noexcept = 0;
  [[nodiscard]] virtual bool lockstep() const noexcept = 0;
  virtual void aux_inputs(TrcAuxInputs& out) const noexcept = 0;
  // Monotonic clock of the backend's host (not the sim time), ns.
  [[nodiscard]] virtual std::uint64_t monotonic_ns() const noexcept = 0;
  [[nodiscard]] virtual const char* last_error() const noexcept = 0;

 protected:
  ~TrcPort() = default;
};

}  // namespace haptos::boards::trc
