// Counts <-> joint angles and torque -> DAC code for the PUMA 560 on a TRC004 (ref trc.md §3–4).
// Fixed point throughout: angles in µrad (int32), torques in µN·m (int32), int64 intermediates.
//
// Unwrap: the card's counters are 16 bits and ROBOT.C has no software unwrap (each joint's travel
// fits 65 536 counts with the offsets used, §3). We add one anyway — the counts a joint moves per
// cycle are far below 2^15, so the signed 16-bit difference of successive reads is the true motion
// — so that a glitch, an out-of-window rev-D J6 or a long run cannot fold the angle by 2^16 counts.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/trc/puma_tables.hpp"

namespace haptos::boards::trc {

struct EncoderUnwrap {
  bool started = false;
  std::array<std::uint16_t, kTrcJoints> last_raw{};
  std::array<std::int32_t, kTrcJoints> counts{};  // unwrapped; starts at int16(first raw)
};

// Feeds one read of the six raw counters; returns per-joint |delta| of this read (counts).
// The first read (or the first after a reset) starts at the counters' signed values.
std::array<std::int32_t, kTrcJoints> unwrap_update(
    EncoderUnwrap& u, const std::array<std::uint16_t, kTrcJoints>& raw) noexcept;
// A preset wrote `value` to joint j's counter: restart its unwrap there.
void unwrap_preset(EncoderUnwrap& u, std::size_t j, std::uint16_t value) noexcept;

// θ_j = encoderScale_j · (counts_j − encoderOffset_j), µrad, rounded to nearest.
std::int32_t encoder_angle_urad(TrcRevision rev, std::size_t j, std::int32_t counts) noexcept;

// Joint angles from unwrapped counts: encoder angles, wrist coupling, VAL offsets (§3).
std::array<std::int32_t, kTrcJoints> joint_angles_urad(
    TrcRevision rev, const std::array<std::int32_t, kTrcJoints>& counts) noexcept;

// The preset (write) path of ROBOT.C: counts = trunc(θ / encoderScale) + encoderOffset, θ in
// encoder-angle space (no coupling, no VAL offset, §3 "asymmetry").
std::uint16_t preset_counts(TrcRevision rev, std::size_t j, std::int32_t theta_urad) noexcept;

// DAC code for joint torque τ (§4): trunc(τ·motorScale) + 0x800, clamped to [0x000, 0xFFF].
std::uint16_t dac_code(std::size_t j, std::int32_t tau_uNm) noexcept;
// The joint torque a DAC code commands, µN·m: (code − 0x800) / motorScale (emulator, tests).
std::int32_t dac_torque_uNm(std::size_t j, std::uint16_t code) noexcept;

}  // namespace haptos::boards::trc
