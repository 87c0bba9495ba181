// MmioPort: the card's 0x40-byte register window in memory (registers.hpp), read and written as
// volatile 16-bit words. The caller maps the window (a PCI BAR through /dev/mem or UIO on Linux, a
// fixed bus address on an MCU, the emulator's register file in the tests) and supplies the clock.
// An access outside the window or at an odd offset fails (io_failed) and touches nothing.
#pragma once

#include <cstdint>

#include "haptos/boards/phantom/phantom_port.hpp"

namespace haptos::boards::phantom {

using ClockFn = std::uint64_t (*)(void* context) noexcept;

class MmioPort final : public PhantomPort {
 public:
  // base: the window's first register (kRegisters words); clock(context): monotonic ns.
  MmioPort(volatile std::uint16_t* base, ClockFn clock, void* clock_context) noexcept;

  [[nodiscard]] IoResult open() noexcept override;
  [[nodiscard]] IoResult begin_cycle() noexcept override;
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset) noexcept override;
  void write16(std::uint8_t offset, std::uint16_t value) noexcept override;
  [[nodiscard]] IoResult end_cycle() noexcept override;
  void close() noexcept override;
  [[nodiscard]] bool io_failed() const noexcept override { return failed_; }
  [[nodiscard]] bool lockstep() const noexcept override { return false; }
  [[nodiscard]] std::uint64_t monotonic_ns() const noexcept override;
  [[nodiscard]] const char* last_error() const noexcept override { return error_; }

 private:
  [[nodiscard]] bool in_window(std::uint8_t offset) noexcept;

  volatile std::uint16_t* base_;
  ClockFn clock_;
  void* clock_context_;
  bool failed_ = false;
  bool opened_ = false;
  const char* error_ = "";
};

}  // namespace haptos::boards::phantom
