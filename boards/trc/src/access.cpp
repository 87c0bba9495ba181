// ROBOT.C register sequences over a TrcPort (ref trc.md §2).
#include "haptos/boards/trc/access.hpp"

namespace haptos::boards::trc {

bool adc_read(TrcPort& port, std::uint16_t& discrete_shadow, std::size_t chan,
              std::uint16_t& raw) noexcept {
  if (chan >= kTrcJoints) {
    return false;
  }
  discrete_shadow = static_cast<std::uint16_t>(discrete_shadow | kDiscreteAdcMask);
  port.write16(kDiscreteReg, discrete_shadow);
  port.write16(kAdcMuxSelect, adc_mux_word(chan));
  bool done = false;
  for (std::uint32_t poll = 0; poll < kAdcMaxPolls && !port.io_failed(); ++poll) {
    if ((port.read16(kStatusReg) & kStatusAdcBusy) == 0U) {
      done = true;
      break;
    }
  }
  const std::uint16_t value = static_cast<std::uint16_t>(port.read16(kAdcValue) & kAdcValueMask);
  discrete_shadow = static_cast<std::uint16_t>(discrete_shadow & ~kDiscreteAdcMask);
  port.write16(kDiscreteReg, discrete_shadow);
  if (!done || port.io_failed()) {
    return false;
  }
  raw = value;
  return true;
}

bool pot_read(TrcPort& port, std::uint16_t& discrete_shadow, std::size_t chan,
              std::uint16_t& raw) noexcept {
  std::uint32_t sum = 0;
  for (std::uint32_t k = 0; k < kPotAverageReads; ++k) {
    std::uint16_t one = 0;
    if (!adc_read(port, discrete_shadow, chan, one)) {
      return false;
    }
    sum += one;
  }
  raw = static_cast<std::uint16_t>((sum / kPotAverageReads) & kAdcValueMask);
  return true;
}

void index_rearm(TrcPort& port, std::uint16_t& discrete_shadow, std::uint8_t joint_mask) noexcept {
  std::uint16_t bits = 0;
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    if ((joint_mask & (1U << j)) != 0U) {
      bits = static_cast<std::uint16_t>(bits | discrete_index_enable(j));
    }
  }
  discrete_shadow = static_cast<std::uint16_t>(discrete_shadow & ~bits);
  port.write16(kDiscreteReg, discrete_shadow);
  discrete_shadow = static_cast<std::uint16_t>(discrete_shadow | bits);
  port.write16(kDiscreteReg, discrete_shadow);
}

}  // namespace haptos::boards::trc
