// The TRC004 register map as seen through the TRC006 from the PC (ref trc.md §2, from Trident's
// ROBOT.H/ROBOT.C): byte offsets from the card's base in its 0x40-byte port window, 16-bit
// little-endian words. README.md beside this folder tables the same map with units.
#pragma once

#include <cstddef>
#include <cstdint>

namespace haptos::boards::trc {

inline constexpr std::size_t kTrcJoints = 6;
inline constexpr std::uint8_t kTrcWindow_B = 0x40;  // QNX port maps 0x40 bytes at base (§1)
inline constexpr std::uint8_t kTrcWord_B = 2;

// Offsets (§2 table).
inline constexpr std::uint8_t kEncIndexBase = 0x00;  // R: count latched at the index pulse
inline constexpr std::uint8_t kStatusReg = 0x0C;     // R: STATUS bits below
inline constexpr std::uint8_t kEncCountBase = 0x10;  // R: live 16-bit counter, wraps mod 2^16
inline constexpr std::uint8_t kAdcValue = 0x1C;      // R: rev F: 12 bits left-justified
inline constexpr std::uint8_t kAdcStart = 0x1E;      // R strobe: starts a conversion (pre rev F)
inline constexpr std::uint8_t kEncLoadBase = 0x20;   // W: presets the counter
inline constexpr std::uint8_t kAdcMuxSelect = 0x2C;  // W: rev F (chan << 7) | 0x0050
inline constexpr std::uint8_t kDiscreteReg = 0x2E;   // W only: DISCRETE bits below
inline constexpr std::uint8_t kDacBase = 0x30;       // W: 12-bit DAC code per joint

constexpr std::uint8_t enc_index_offset(std::size_t j) {
  return static_cast<std::uint8_t>(kEncIndexBase + kTrcWord_B * j);
}
constexpr std::uint8_t enc_count_offset(std::size_t j) {
  return static_cast<std::uint8_t>(kEncCountBase + kTrcWord_B * j);
}
constexpr std::uint8_t enc_load_offset(std::size_t j) {
  return static_cast<std::uint8_t>(kEncLoadBase + kTrcWord_B * j);
}
constexpr std::uint8_t dac_offset(std::size_t j) {
  return static_cast<std::uint8_t>(kDacBase + kTrcWord_B * j);
}

// The per-joint banks fit their slots and do not overlap the single registers.
static_assert(enc_index_offset(kTrcJoints - 1) < kStatusReg);
static_assert(enc_count_offset(kTrcJoints - 1) < kAdcValue);
static_assert(enc_load_offset(kTrcJoints - 1) < kAdcMuxSelect);
static_assert(dac_offset(kTrcJoints - 1) + kTrcWord_B <= kTrcWindow_B);

// STATUS_REG bits (§2a).
inline constexpr std::uint16_t kStatusCalib = 0x0040;  // 1 = calibrated (mirror of CALIB_BIT)
inline constexpr unsigned kStatusIndexFlagShift = 8;   // bit 8 + j: 0 = index captured
inline constexpr std::uint16_t kStatusIndexFlagsAll = 0x3F00;
inline constexpr std::uint16_t kStatusAdcBusy = 0x4000;  // A/D conversion running
inline constexpr std::uint16_t kStatusPowerOn = 0x8000;  // arm power is on
constexpr std::uint16_t status_index_flag(std::size_t j) {
  return static_cast<std::uint16_t>(1U << (kStatusIndexFlagShift + j));
}
static_assert(status_index_flag(kTrcJoints - 1) < kStatusAdcBusy);

// DISCRETE_REG bits (§2b).
inline constexpr std::uint16_t kDiscretePower = 0x0001;        // request arm power
inline constexpr std::uint16_t kDiscreteHandOpen = 0x0002;     // 0 energizes (open)
inline constexpr std::uint16_t kDiscreteHandClosed = 0x0004;   // 0 energizes (close)
inline constexpr std::uint16_t kDiscreteCalib = 0x0040;        // read back as STATUS bit 6
inline constexpr std::uint16_t kDiscreteJt6Overflow = 0x0080;  // rev-D holdover
inline constexpr unsigned kDiscreteIndexEnableShift = 8;       // bit 8 + j: index capture armed
inline constexpr std::uint16_t kDiscreteIndexEnableAll = 0x3F00;
inline constexpr std::uint16_t kDiscreteAdcMask = 0x4000;  // enables the A/D done flag
constexpr std::uint16_t discrete_index_enable(std::size_t j) {
  return static_cast<std::uint16_t>(1U << (kDiscreteIndexEnableShift + j));
}
static_assert(discrete_index_enable(kTrcJoints - 1) < kDiscreteAdcMask);

// The init sequence's odd write (§2 "Init" step 1): DISCRETE = (STATUS & 0xC000) >> 8.
inline constexpr std::uint16_t kInitStatusKeepMask = 0xC000;
inline constexpr unsigned kInitStatusShift = 8;

// A/D, rev F (AD7891): mux word (chan << 7) | 0x0050 starts channel chan; the result is 12 bits
// left-justified in 16, low nibble masked; volts = raw * 10 / 32768 (0.0003052 V per raw unit).
inline constexpr unsigned kAdcMuxChanShift = 7;
inline constexpr std::uint16_t kAdcMuxStart = 0x0050;
inline constexpr std::uint16_t kAdcValueMask = 0xFFF0;
constexpr std::uint16_t adc_mux_word(std::size_t chan) {
  return static_cast<std::uint16_t>((chan << kAdcMuxChanShift) | kAdcMuxStart);
}
static_assert(adc_mux_word(kTrcJoints - 1) == 0x02D0);

// DAC (§4): 12-bit offset binary around 0x800; code = 0x800 - 204.8 counts/V * V.
inline constexpr std::uint16_t kDacZeroCode = 0x0800;
inline constexpr std::uint16_t kDacMaxCode = 0x0FFF;
inline constexpr std::int32_t kDacCountsPer10V = -2048;  // -204.8 counts per volt, exactly

}  // namespace haptos::boards::trc
