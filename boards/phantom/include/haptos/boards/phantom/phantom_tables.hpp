// The PHANToM 1.0A drive chain as tables: encoders, cable (capstan) ratios, motors, amplifier and
// DAC, per actuator (seed 003's q1, q2, q3 with q3 the ABSOLUTE elbow angle), and the motors'
// thermal constants. Facts: ref devices.md §1.2 (the Premium 1.5 of mahilab/Phantom [MP]; no 1.0A
// data is published — the same estimate as shared/models/phantom10a.drive.toml, which the tests
// check these tables against).
//
// Card: devices.md §1.1 finds no SensAble register map, so this board drives a card we define
// (registers.hpp): 32-bit quadrature counters (X4) and 16-bit offset-binary DACs of ±10 V into
// linear current amplifiers of configurable gain (devices.md §1.2: 10 V / 5.5 A per axis in
// mahilab revision 441323e; 10 V / 1.5 A in 1fdf2ba).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace haptos::boards::phantom {

inline constexpr std::size_t kPhantomJoints = 3;

// --- encoders (HEDM-5500, 1024 CPR read X4; devices.md §1.2) -----------------------------------
inline constexpr std::int32_t kCountsPerMotorRev = 4096;
// --- cable ratios η (motor : joint), mahilab PhantomModel.hpp `Eta` ---------------------------
inline constexpr std::array<double, kPhantomJoints> kCableRatio = {13.3, 11.2, 11.2};
// Direction of each motor and counter relative to the joint (mahilab PhantomHardware.hpp:
// dir = {+1, -1, -1}; the counters are read reversed the same way).
inline constexpr std::array<std::int32_t, kPhantomJoints> kDirection = {1, -1, -1};
// --- motors (Maxon RE 25, 118743) -------------------------------------------------------------
inline constexpr double kTorqueConstant_Nm_per_A = 0.0234;
inline constexpr double kContinuousCurrent_A = 1.24;
inline constexpr double kStallCurrent_A = 5.5;
inline constexpr double kStallTorque_Nm = 0.129;  // motor side (the drive file's limit × 1/η)
inline constexpr double kTerminalResistance_Ohm = 2.18;
// --- amplifier and DAC ---------------------------------------------------------------------------
inline constexpr double kDefaultAmpGain_A_per_V = 0.55;  // 5.5 A at full scale: the stall current
inline constexpr double kDacFullScale_V = 10.0;
inline constexpr std::int32_t kDacZeroCode = 0x8000;         // offset binary: 0 V
inline constexpr std::int32_t kDacHalfRange_codes = 0x8000;  // codes per full scale
inline constexpr std::int32_t kDacCodeMax = 0xFFFF;
inline constexpr std::int32_t kDacCodeMin = 0x0000;
// --- thermal (devices.md §1.2: R_th housing-ambient 14 K/W, winding-housing 3.1 K/W, τ winding
// 12 s, τ motor 612 s, winding max +100 °C) -----------------------------------------------------
inline constexpr double kRthWindingHousing_K_per_W = 3.1;
inline constexpr double kRthHousingAmbient_K_per_W = 14.0;
inline constexpr double kTauWinding_s = 12.0;
inline constexpr double kTauMotor_s = 612.0;
// Heat capacities of the two-node model: C = τ / R of each node (first-order reading of the data
// sheet's time constants).
inline constexpr double kHeatCapWinding_J_per_K = kTauWinding_s / kRthWindingHousing_K_per_W;
inline constexpr double kHeatCapHousing_J_per_K = kTauMotor_s / kRthHousingAmbient_K_per_W;
// The winding's allowed rise over ambient: normalised temperature 1 (HD_MOTOR_TEMPERATURE's
// "overheat", devices.md §1.5) is this rise.
inline constexpr double kWindingRiseMax_K = 100.0;
// OpenHaptics' PreventWarmMotors (devices.md §1.5): above 0.7 the force is ramped down by 0.999
// per 1 kHz tick (a 1 s time constant), floored at the continuous level, and released below 0.5.
inline constexpr double kWarmLimitOn = 0.7;
inline constexpr double kWarmLimitOff = 0.5;
inline constexpr double kWarmRampTau_s = 1.0;
inline constexpr double kContinuousFraction = kContinuousCurrent_A / kStallCurrent_A;

// Joint angle per count of actuator i: 2π / (counts per rev · η_i), rad.
constexpr double rad_per_count(std::size_t i) noexcept {
  constexpr double kTwoPi = 6.283185307179586;
  return kTwoPi / (static_cast<double>(kCountsPerMotorRev) * kCableRatio[i]);
}

// DAC codes per actuator N·m at amplifier gain g: 1 / (η Kt g) V per N·m · codes per V.
constexpr double dac_codes_per_Nm(std::size_t i, double amp_gain_A_per_V) noexcept {
  const double volts_per_Nm = 1.0 / (kCableRatio[i] * kTorqueConstant_Nm_per_A * amp_gain_A_per_V);
  return volts_per_Nm * static_cast<double>(kDacHalfRange_codes) / kDacFullScale_V;
}

}  // namespace haptos::boards::phantom
