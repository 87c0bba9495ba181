// PUMA 560 constants of the TRC path (ref trc.md §3–4, from Trident ROBOT.C), as fixed-point
// integer tables for the firmware, with the source's decimal value beside each entry.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/trc/registers.hpp"

namespace haptos::boards::trc {

// Card revision: rev E and later count joint 6 at half rate (its scale doubled, §1, §3).
enum class TrcRevision : std::uint8_t { kRevD = 0, kRevE = 1 };

// encoderScale in Q16 micro-radians per count: round(scale_rad_per_count * 1e6 * 65536).
inline constexpr unsigned kEncScaleFrac_bits = 16;
inline constexpr std::array<std::int32_t, kTrcJoints> kEncScaleRevE_Q16_urad_per_count = {
    6576538,    //  +1.0035e-4 rad/count
    -4794352,   //  -7.3156e-5
    7667712,    //  +1.17e-4
    -5417402,   //  -8.2663e-5
    -5726274,   //  -8.7376e-5
    -10732831,  //  -1.6377e-4 (rev E+, half-rate J6)
};
inline constexpr std::int32_t kEncScaleRevDJ6_Q16_urad_per_count = -5366415;  // -8.1885e-5

// encoderOffset (counts): J4's 8000 centres its −110…170° travel in the 16-bit window (§3).
inline constexpr std::array<std::int32_t, kTrcJoints> kEncOffset_counts = {0, 0, 0, 8000, 0, 0};

// Counts per motor revolution (PT index spacing, §3): 250/200-line encoders ×4, J6 ÷2 on rev E+.
inline constexpr std::array<std::int32_t, kTrcJoints> kCountsPerMotorRev = {1000, 800,  1000,
                                                                            1000, 1000, 500};

// Wrist coupling (§3) in Q30: q5 = θ5 − c45·θ4, q6 = θ6 − (c46·θ4 + c56·θ5).
inline constexpr unsigned kCouplingFrac_bits = 30;
inline constexpr std::int32_t kC45_Q30 = 14928984;   //  0.0139037 = 1/G5
inline constexpr std::int32_t kC46_Q30 = -14001701;  // −0.0130401 = −1/G6
inline constexpr std::int32_t kC56_Q30 = 193870529;  //  0.180556 ≈ 13/72

// VAL offsets (§3): q2 = θ2 − π/2, q3 = θ3 + π/2. ROBOT.C writes 1.5708; we use π/2 to the µrad
// (4 µrad apart, 0.05 count of J2), so that the emulator's exact inverse round-trips.
inline constexpr std::int32_t kHalfPi_urad = 1570796;

// motorScale (§4) in centi-counts per joint N·m (the source's two decimals, exact):
// code = trunc(τ·motorScale) + 0x800. Signs include the inverting amplifiers.
inline constexpr std::int32_t kMotorScaleDen = 100;
inline constexpr std::array<std::int32_t, kTrcJoints> kMotorScale_ccounts_per_Nm = {
    1999,   // +19.99
    -1097,  // −10.97
    2265,   // +22.65
    -8480,  // −84.80
    -9768,  // −97.68
    -9500,  // −95.00
};

// The table entries are the decimals they claim (Q16 rounding: |error| ≤ 0.5 LSB).
static_assert(kEncScaleRevE_Q16_urad_per_count[0] == 6576538);

// Encoder scale of joint j for a revision, Q16 µrad per count.
constexpr std::int32_t enc_scale_Q16(TrcRevision rev, std::size_t j) {
  return (rev == TrcRevision::kRevD && j == kTrcJoints - 1) ? kEncScaleRevDJ6_Q16_urad_per_count
                                                            : kEncScaleRevE_Q16_urad_per_count[j];
}

}  // namespace haptos::boards::trc
