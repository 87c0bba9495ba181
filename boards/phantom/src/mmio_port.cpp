#include "haptos/boards/phantom/mmio_port.hpp"

#include "haptos/boards/phantom/registers.hpp"

namespace haptos::boards::phantom {

MmioPort::MmioPort(volatile std::uint16_t* base, ClockFn clock, void* clock_context) noexcept
    : base_(base), clock_(clock), clock_context_(clock_context) {}

IoResult MmioPort::open() noexcept {
  if (base_ == nullptr || clock_ == nullptr) {
    error_ = "phantom mmio: no register window or clock";
    return IoResult::kError;
  }
  // The identification register says a card (not an unmapped bus) answers at the base.
  if (base_[offset(Reg::kId) / 2U] != kCardId) {
    error_ = "phantom mmio: no PHANToM card id at the window's base";
    return IoResult::kError;
  }
  opened_ = true;
  return IoResult::kOk;
}

IoResult MmioPort::begin_cycle() noexcept {
  failed_ = false;
  return opened_ ? IoResult::kOk : IoResult::kClosed;
}

bool MmioPort::in_window(std::uint8_t offset) noexcept {
  const bool ok = opened_ && (offset & 1U) == 0U && offset < kWindow_B;
  failed_ = failed_ || !ok;
  return ok;
}

std::uint16_t MmioPort::read16(std::uint8_t offset) noexcept {
  return in_window(offset) ? base_[offset / 2U] : std::uint16_t{0};
}

void MmioPort::write16(std::uint8_t offset, std::uint16_t value) noexcept {
  if (in_window(offset)) {
    base_[offset / 2U] = value;
  }
}

IoResult MmioPort::end_cycle() noexcept {
  return failed_ ? IoResult::kError : IoResult::kOk;
}

void MmioPort::close() noexcept {
  opened_ = false;
}

std::uint64_t MmioPort::monotonic_ns() const noexcept {
  return clock_ == nullptr ? 0U : clock_(clock_context_);
}

}  // namespace haptos::boards::phantom
