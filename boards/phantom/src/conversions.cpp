#include "haptos/boards/phantom/conversions.hpp"

namespace haptos::boards::phantom {

QJointPos actuator_angle(const DriveScales& s, std::size_t i, std::int32_t counts) noexcept {
  const QJointPos magnitude = fx::mul<QJointPos>(fx::Q<0>::from_raw(counts), s.rad_per_count[i]);
  return kDirection[i] < 0 ? -magnitude : magnitude;
}

std::int32_t counts_at(const DriveScales& s, std::size_t i, QJointPos theta_rad) noexcept {
  const fx::Q<0> counts = fx::div<fx::Q<0>>(theta_rad, s.rad_per_count[i]);
  return kDirection[i] < 0 ? -counts.raw : counts.raw;
}

ActuatorArray<QJointPos> joints_from_actuators(const ActuatorArray<QJointPos>& theta_rad) noexcept {
  return {theta_rad[0], theta_rad[1], theta_rad[2] - theta_rad[1]};
}

ActuatorArray<QTorque> actuator_torques(const ActuatorArray<QTorque>& tau_joint_Nm) noexcept {
  return {tau_joint_Nm[0], tau_joint_Nm[1] - tau_joint_Nm[2], tau_joint_Nm[2]};
}

std::uint16_t dac_code(const DriveScales& s, std::size_t i, QTorque tau_actuator_Nm,
                       QFraction scale) noexcept {
  const QTorque scaled = fx::mul<QTorque>(tau_actuator_Nm, scale);
  // Codes in Q0: one rounding of τ × codes/N·m; the clamp below keeps the DAC's range (a torque
  // beyond the amplifier's full scale is the amplifier's saturation).
  const fx::Q<0> codes = fx::mul<fx::Q<0>>(scaled, s.codes_per_Nm[i]);
  const std::int64_t signed_codes = kDirection[i] < 0 ? -std::int64_t{codes.raw} : codes.raw;
  std::int64_t code = kDacZeroCode + signed_codes;
  code = code > kDacCodeMax ? kDacCodeMax : (code < kDacCodeMin ? kDacCodeMin : code);
  return static_cast<std::uint16_t>(code);
}

QCurrent motor_current(const DriveScales& s, std::uint16_t code) noexcept {
  const std::int32_t offset_codes = static_cast<std::int32_t>(code) - kDacZeroCode;
  return fx::mul_int(s.amps_per_code, offset_codes);
}

}  // namespace haptos::boards::phantom
