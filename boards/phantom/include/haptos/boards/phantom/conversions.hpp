// Fixed-point conversions of the PHANToM 1.0A drive chain (phantom_tables.hpp):
//
//   counts → actuator angle   θ_i = dir_i · counts_i · 2π / (4096 η_i)          (rad, Q28)
//   actuator → URDF joints    q = C θ,  C = [[1,0,0],[0,1,0],[0,-1,1]]            (the drive file's
//                             [coupling]: motor 3 turns the ABSOLUTE elbow angle, URDF joint3 is
//                             q3 − q2, shared/models/phantom10a.urdf)
//   URDF torque → actuator    τ_a = Cᵀ τ   (power: τ_aᵀ θ̇ = τᵀ q̇ with q̇ = C θ̇)
//   actuator torque → DAC     code = 0x8000 + dir_i · round(τ_a,i · s · codes_per_Nm_i), clamped,
//                             codes_per_Nm_i = 32768 / (10 V · η_i Kt g), s the thermal scale
//   DAC → motor current       i = (code − 0x8000) · 10 V / 32768 · g   (the thermal model's input)
//
// Formats: angles QJointPos (Q28 rad, 3.7e-9 rad); torques QTorque (Q19 N·m, 1.9e-6 N·m); the
// count scale Q31 rad/count (1.2e-4 rad in 2^31: 4e-6 relative) and the code scale Q16
// codes/N·m (~2e4, 1.5e-5 codes); currents QCurrent (Q24 A, ±128 A, 6e-8 A).
// Rounding: an angle is one rounding of counts × scale (0.5 LSB + |counts| × 0.5 LSB of the scale,
// below 2e-6 rad at the 7.3e3 counts of 1 rad: 1.5 % of a count); a DAC code is one rounding.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/phantom/phantom_tables.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/robot/formats.hpp"

namespace haptos::boards::phantom {

using robot::QJointPos;
using robot::QTorque;
using QRadPerCount = fx::Q<31>;
using QCodesPerNm = fx::Q<16>;
using QCurrent = fx::Q<24>;
using QAmpGain = fx::Q<24>;  // A/V
using QFraction = fx::Q<30>;

template <class T>
using ActuatorArray = std::array<T, kPhantomJoints>;

// The drive chain at one amplifier gain, in the formats above (made once at open()).
struct DriveScales {
  ActuatorArray<QRadPerCount> rad_per_count{};
  ActuatorArray<QCodesPerNm> codes_per_Nm{};
  QCurrent amps_per_code{};  // the same for every axis: full scale · g / 32768
};

// From phantom_tables.hpp at amplifier gain g; call it in a constant expression (constexpr
// variable) so that no double arithmetic is left for the target.
constexpr DriveScales drive_scales(double amp_gain_A_per_V) noexcept {
  DriveScales s;
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    s.rad_per_count[i] = QRadPerCount::from_double(rad_per_count(i));
    s.codes_per_Nm[i] = QCodesPerNm::from_double(dac_codes_per_Nm(i, amp_gain_A_per_V));
  }
  s.amps_per_code = QCurrent::from_double(kDacFullScale_V * amp_gain_A_per_V /
                                          static_cast<double>(kDacHalfRange_codes));
  return s;
}

// The scales at the default amplifier gain, folded at compile time.
inline constexpr DriveScales kDefaultDriveScales = drive_scales(kDefaultAmpGain_A_per_V);

[[nodiscard]] QJointPos actuator_angle(const DriveScales& s, std::size_t i,
                                       std::int32_t counts) noexcept;
// The counter value at actuator angle θ (the inkwell preset): round(θ / scale) · dir.
[[nodiscard]] std::int32_t counts_at(const DriveScales& s, std::size_t i,
                                     QJointPos theta_rad) noexcept;

[[nodiscard]] ActuatorArray<QJointPos> joints_from_actuators(
    const ActuatorArray<QJointPos>& theta_rad) noexcept;
[[nodiscard]] ActuatorArray<QTorque> actuator_torques(
    const ActuatorArray<QTorque>& tau_joint_Nm) noexcept;

[[nodiscard]] std::uint16_t dac_code(const DriveScales& s, std::size_t i, QTorque tau_actuator_Nm,
                                     QFraction scale) noexcept;
[[nodiscard]] QCurrent motor_current(const DriveScales& s, std::uint16_t code) noexcept;

}  // namespace haptos::boards::phantom
