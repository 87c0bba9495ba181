// The register sequences of ROBOT.C (ref trc.md §2 "Access sequences") over a TrcPort. DISCRETE
// is write-only, so every sequence takes the driver's shadow copy and keeps it current.
#pragma once

#include <cstddef>
#include <cstdint>

#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/trc_port.hpp"

namespace haptos::boards::trc {

// Polls of STATUS bit 14 before an A/D read gives up; bounds the loop (firmware rule).
inline constexpr std::uint32_t kAdcMaxPolls = 1000;
// ROBOT.C's POT "long" read averages three conversions (§2).
inline constexpr std::uint32_t kPotAverageReads = 3;

// Rev F A/D read of channel chan: set ADC_MASK_BIT, write the mux/start word, spin while STATUS
// bit 14 is set, read ADC_VALUE & 0xFFF0, clear ADC_MASK_BIT. False when the conversion did not
// finish within kAdcMaxPolls polls or the port failed; raw is then untouched.
bool adc_read(TrcPort& port, std::uint16_t& discrete_shadow, std::size_t chan,
              std::uint16_t& raw) noexcept;
// Average of kPotAverageReads conversions, re-masked with 0xFFF0.
bool pot_read(TrcPort& port, std::uint16_t& discrete_shadow, std::size_t chan,
              std::uint16_t& raw) noexcept;

// Index clear and re-arm of every joint in joint_mask: the enable bit written 0, then 1.
void index_rearm(TrcPort& port, std::uint16_t& discrete_shadow, std::uint8_t joint_mask) noexcept;
// True when joint j's index latch holds a capture (STATUS flag reads 0: active low).
constexpr bool index_captured(std::uint16_t status, std::size_t j) {
  return (status & status_index_flag(j)) == 0U;
}

}  // namespace haptos::boards::trc
