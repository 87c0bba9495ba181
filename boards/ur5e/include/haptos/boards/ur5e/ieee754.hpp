// IEEE-754 binary64 bit patterns <-> scaled integers, without floating point.
//
// RTDE carries joint angles, velocities, poses, torques and the controller time as big-endian
// binary64 (rtde.md §4). The firmware never computes in floating point (DESIGN §3), so the board
// converts at the boundary: a decoded double x becomes round(x · scale) as an integer (scale 10^6
// turns rad into µrad, N·m into µN·m; 10^9 turns s into ns), and an integer n becomes the binary64
// nearest to n / scale. Both are exact integer algorithms over the bit fields (sign, 11-bit
// exponent, 52-bit fraction); their double twin is the host's own arithmetic (tests).
#pragma once

#include <cstdint>

namespace haptos::boards::ur5e {

enum class Ieee754Status : std::uint8_t {
  kOk = 0,
  kSaturated = 1,  // |x · scale| beyond int64: clipped to the int64 range
  kNotFinite = 2,  // NaN or ±inf: out is 0
};

// round(x · scale), half away from zero, for the double with bit pattern `bits`; scale >= 1.
// Error: at most 0.5 LSB of the result (exact rounding of the exact product).
[[nodiscard]] Ieee754Status scaled_from_binary64(std::uint64_t bits, std::uint32_t scale,
                                                 std::int64_t& out) noexcept;

// The same, saturated further to int32 (kSaturated when clipped).
[[nodiscard]] Ieee754Status scaled32_from_binary64(std::uint64_t bits, std::uint32_t scale,
                                                   std::int32_t& out) noexcept;

// The binary64 nearest to value / scale (round to nearest, ties to even); scale >= 1.
// Exact: the same bits as the correctly rounded IEEE division (double)value / scale for
// |value| <= 2^53.
[[nodiscard]] std::uint64_t binary64_from_scaled(std::int64_t value, std::uint32_t scale) noexcept;

// Scales used by the board.
inline constexpr std::uint32_t kMicroPerUnit = 1'000'000;     // rad -> µrad, N·m -> µN·m, m -> µm
inline constexpr std::uint32_t kNanoPerUnit = 1'000'000'000;  // s -> ns
inline constexpr std::uint32_t kMilliPerUnit = 1'000;         // Hz -> mHz

}  // namespace haptos::boards::ur5e
