// The register map of the PHANToM interface card this board drives. devices.md §1.1: no SensAble
// ISA/PCI or EPP register set is public, so the card is one we define — three quadrature counters,
// three DACs and a digital enable, the minimum the 1.0A's encoders (DA-15) and motors (DIN-8)
// need (devices.md §1.2 pinouts). 16-bit registers at even byte offsets of a 0x40-byte window,
// little-endian, memory-mapped (mmio_port.hpp). The README's table is the same map.
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::boards::phantom {

inline constexpr std::size_t kWindow_B = 0x40;
inline constexpr std::size_t kRegisters = kWindow_B / 2;

enum class Reg : std::uint8_t {
  kId = 0x00,             // R: kCardId
  kStatus = 0x02,         // R: kStatus* bits
  kControl = 0x04,        // RW: kControl* bits
  kWatchdogLimit = 0x06,  // RW: cycles without a kick before the card cuts the amps (0: off)
  kEnc0Lo = 0x08,         // R: counter 0 bits 15..0 (read lo first: the hi word is latched then)
  kEnc0Hi = 0x0A,         // R: counter 0 bits 31..16
  kEnc1Lo = 0x0C,
  kEnc1Hi = 0x0E,
  kEnc2Lo = 0x10,
  kEnc2Hi = 0x12,
  kDac0 = 0x18,  // W: offset binary, 0x8000 = 0 V, ±10 V
  kDac1 = 0x1A,
  kDac2 = 0x1C,
};

[[nodiscard]] constexpr std::uint8_t offset(Reg r) noexcept {
  return static_cast<std::uint8_t>(r);
}

inline constexpr std::uint16_t kCardId = 0x5048;  // "PH"

// STATUS bits.
inline constexpr std::uint16_t kStatusInkwell = 1U << 0U;   // the stylus sits in its inkwell
inline constexpr std::uint16_t kStatusSafety = 1U << 1U;    // the safety (stylus) switch is held
inline constexpr std::uint16_t kStatusAmpOn = 1U << 2U;     // the amplifiers are enabled
inline constexpr std::uint16_t kStatusAmpFault = 1U << 3U;  // an amplifier reports a fault
inline constexpr std::uint16_t kStatusWdogExpired = 1U
                                                    << 4U;  // latched until kControlAmpEnable drops

// CONTROL bits.
inline constexpr std::uint16_t kControlAmpEnable = 1U << 0U;
inline constexpr std::uint16_t kControlKick = 1U << 1U;  // toggled every cycle: watchdog kick

// Registers of counter and DAC i.
[[nodiscard]] constexpr std::uint8_t enc_lo(std::size_t i) noexcept {
  return static_cast<std::uint8_t>(offset(Reg::kEnc0Lo) + 4U * i);
}
[[nodiscard]] constexpr std::uint8_t enc_hi(std::size_t i) noexcept {
  return static_cast<std::uint8_t>(offset(Reg::kEnc0Hi) + 4U * i);
}
[[nodiscard]] constexpr std::uint8_t dac(std::size_t i) noexcept {
  return static_cast<std::uint8_t>(offset(Reg::kDac0) + 2U * i);
}
static_assert(offset(Reg::kDac2) < kWindow_B, "the map fits the window");

}  // namespace haptos::boards::phantom
