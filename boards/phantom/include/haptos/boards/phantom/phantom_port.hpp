// PhantomPort: the narrowest interface to the card of registers.hpp — 16-bit register reads and
// writes at byte offsets of its window, plus cycle hooks. Backends: MmioPort (mmio_port.hpp, the
// card's registers mapped into memory: a PCI BAR mmap'ed on Linux, a bus address on an MCU; the
// emulator's register file in the tests) and, outside this interface, the OpenHaptics HD board
// (hd_board.hpp) that talks to the vendor driver instead of registers.
//
// Contract (as boards/trc's TrcPort):
//   open()          claims the card; kError with last_error() on failure.
//   begin_cycle()   before the cycle's first read; kTimeout: no fresh sample this cycle.
//   read16/write16  register access; a failed access sets io_failed() until the next begin_cycle.
//   end_cycle()     after the cycle's last write.
//   close()         releases the card; safe to call twice.
#pragma once

#include <cstdint>

#include "haptos/boards/board.hpp"

namespace haptos::boards::phantom {

class PhantomPort {
 public:
  PhantomPort() = default;
  PhantomPort(const PhantomPort&) = delete;
  PhantomPort& operator=(const PhantomPort&) = delete;

  [[nodiscard]] virtual IoResult open() noexcept = 0;
  [[nodiscard]] virtual IoResult begin_cycle() noexcept = 0;
  [[nodiscard]] virtual std::uint16_t read16(std::uint8_t offset) noexcept = 0;
  virtual void write16(std::uint8_t offset, std::uint16_t value) noexcept = 0;
  [[nodiscard]] virtual IoResult end_cycle() noexcept = 0;
  virtual void close() noexcept = 0;
  [[nodiscard]] virtual bool io_failed() const noexcept = 0;
  [[nodiscard]] virtual bool lockstep() const noexcept = 0;
  [[nodiscard]] virtual std::uint64_t monotonic_ns() const noexcept = 0;
  [[nodiscard]] virtual const char* last_error() const noexcept = 0;

 protected:
  ~PhantomPort() = default;
};

}  // namespace haptos::boards::phantom
