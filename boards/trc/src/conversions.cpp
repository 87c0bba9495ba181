// PUMA 560 / TRC004 conversions in fixed point (ref trc.md §3–4; see conversions.hpp).
#include "haptos/boards/trc/conversions.hpp"

#include <cstdint>

namespace haptos::boards::trc {
namespace {

constexpr std::int64_t kUrad_per_rad = 1000000;
constexpr std::int64_t kDacTorqueDen = kMotorScaleDen * kUrad_per_rad;  // µN·m · centi-counts

// round(x / 2^bits), ties towards +inf.
constexpr std::int32_t round_shift(std::int64_t x, unsigned bits) {
  return static_cast<std::int32_t>((x + (std::int64_t{1} << (bits - 1U))) >> bits);
}

// round(num / den) for den > 0, ties away from zero.
constexpr std::int64_t div_round(std::int64_t num, std::int64_t den) {
  return num >= 0 ? (num + den / 2) / den : -((-num + den / 2) / den);
}

}  // namespace

std::array<std::int32_t, kTrcJoints> unwrap_update(
    EncoderUnwrap& u, const std::array<std::uint16_t, kTrcJoints>& raw) noexcept {
  std::array<std::int32_t, kTrcJoints> moved{};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    if (!u.started) {
      u.counts[j] = static_cast<std::int16_t>(raw[j]);
    } else {
      // The signed 16-bit difference is the motion as long as it stays below 2^15 per read.
      const auto delta =
          static_cast<std::int16_t>(static_cast<std::uint16_t>(raw[j] - u.last_raw[j]));
      u.counts[j] += delta;
      moved[j] = delta < 0 ? -delta : delta;
    }
    u.last_raw[j] = raw[j];
  }
  u.started = true;
  return moved;
}

void unwrap_preset(EncoderUnwrap& u, std::size_t j, std::uint16_t value) noexcept {
  if (j >= kTrcJoints) {
    return;
  }
  u.counts[j] = static_cast<std::int16_t>(value);
  u.last_raw[j] = value;
}

std::int32_t encoder_angle_urad(TrcRevision rev, std::size_t j, std::int32_t counts) noexcept {
  const std::int64_t rel = static_cast<std::int64_t>(counts) - kEncOffset_counts[j];
  return round_shift(rel * enc_scale_Q16(rev, j), kEncScaleFrac_bits);
}

std::array<std::int32_t, kTrcJoints> joint_angles_urad(
    TrcRevision rev, const std::array<std::int32_t, kTrcJoints>& counts) noexcept {
  std::array<std::int32_t, kTrcJoints> theta{};
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    theta[j] = encoder_angle_urad(rev, j, counts[j]);
  }
  constexpr std::size_t k2 = 1;
  constexpr std::size_t k3 = 2;
  constexpr std::size_t k4 = 3;
  constexpr std::size_t k5 = 4;
  constexpr std::size_t k6 = 5;
  std::array<std::int32_t, kTrcJoints> q = theta;
  q[k2] = theta[k2] - kHalfPi_urad;
  q[k3] = theta[k3] + kHalfPi_urad;
  q[k5] =
      theta[k5] - round_shift(static_cast<std::int64_t>(theta[k4]) * kC45_Q30, kCouplingFrac_bits);
  // q6 uses the uncoupled θ5 (ROBOT.C).
  q[k6] = theta[k6] - round_shift(static_cast<std::int64_t>(theta[k4]) * kC46_Q30 +
                                      static_cast<std::int64_t>(theta[k5]) * kC56_Q30,
                                  kCouplingFrac_bits);
  return q;
}

std::uint16_t preset_counts(TrcRevision rev, std::size_t j, std::int32_t theta_urad) noexcept {
  // trunc(θ / scale) with scale = scale_Q16 / 2^16 µrad per count; C++ division truncates.
  const std::int64_t counts =
      (static_cast<std::int64_t>(theta_urad) << kEncScaleFrac_bits) / enc_scale_Q16(rev, j);
  return static_cast<std::uint16_t>(counts + kEncOffset_counts[j]);
}

std::uint16_t dac_code(std::size_t j, std::int32_t tau_uNm) noexcept {
  // trunc(τ·motorScale) before the offset (ROBOT.C's (long) cast), then clamp.
  const std::int64_t delta =
      static_cast<std::int64_t>(tau_uNm) * kMotorScale_ccounts_per_Nm[j] / kDacTorqueDen;
  const std::int64_t code = delta + kDacZeroCode;
  if (code < 0) {
    return 0;
  }
  if (code > kDacMaxCode) {
    return kDacMaxCode;
  }
  return static_cast<std::uint16_t>(code);
}

std::int32_t dac_torque_uNm(std::size_t j, std::uint16_t code) noexcept {
  const std::int64_t delta = static_cast<std::int64_t>(code) - kDacZeroCode;
  const std::int64_t scale = kMotorScale_ccounts_per_Nm[j];
  const std::int64_t tau = div_round(delta * kDacTorqueDen, scale < 0 ? -scale : scale);
  return static_cast<std::int32_t>(scale < 0 ? -tau : tau);
}

}  // namespace haptos::boards::trc
