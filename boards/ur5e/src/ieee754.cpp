// Exact integer conversions between binary64 bit patterns and scaled integers (ieee754.hpp).
// 128-bit intermediates are two uint64 words: 32-bit targets have no __int128.
#include "haptos/boards/ur5e/ieee754.hpp"

namespace haptos::boards::ur5e {
namespace {

constexpr std::uint32_t kFractionBits = 52;
constexpr std::uint64_t kFractionMask = (std::uint64_t{1} << kFractionBits) - 1U;
constexpr std::uint64_t kHiddenBit = std::uint64_t{1} << kFractionBits;
constexpr std::uint32_t kExponentMask = 0x7FFU;
constexpr std::int32_t kExponentBias = 1023;
// Value = mantissa · 2^(biased − kMantissaShift) for normal numbers (bias + 52 fraction bits).
constexpr std::int32_t kMantissaShift = kExponentBias + static_cast<std::int32_t>(kFractionBits);
constexpr std::uint32_t kSignShift = 63;
constexpr std::uint32_t kWordBits = 64;
constexpr std::uint32_t kHalfWordBits = 32;
constexpr std::uint64_t kLowHalfMask = 0xFFFF'FFFFULL;
constexpr std::uint64_t kInt64MaxMagnitude = 0x7FFF'FFFF'FFFF'FFFFULL;
// A significand plus one rounding bit: 53 + 1 bits.
constexpr std::uint32_t kSignificandWithRound = kFractionBits + 2;
// Long-division steps: the leading quotient bit appears within 32 steps (scale < 2^32), then 54
// more bits are generated.
constexpr std::uint32_t kMaxDivisionSteps = kHalfWordBits + kSignificandWithRound + 2;

struct U128 {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;
};

// a (< 2^53) · b (< 2^32) as 128 bits.
U128 mul_53x32(std::uint64_t a, std::uint32_t b) {
  const std::uint64_t a_lo = a & kLowHalfMask;
  const std::uint64_t a_hi = a >> kHalfWordBits;
  const std::uint64_t p_lo = a_lo * b;
  const std::uint64_t p_hi = a_hi * b;
  U128 r;
  r.lo = p_lo + (p_hi << kHalfWordBits);
  r.hi = (p_hi >> kHalfWordBits) + (r.lo < p_lo ? 1U : 0U);
  return r;
}

// round(v / 2^s) half up, for s in 1..127; returns false when the result exceeds 64 bits.
bool shift_right_round(const U128& v, std::uint32_t s, std::uint64_t& out) {
  // Add 2^(s-1), then shift.
  U128 r = v;
  if (s - 1U < kWordBits) {
    const std::uint64_t add = std::uint64_t{1} << (s - 1U);
    const std::uint64_t lo = r.lo + add;
    r.hi += lo < r.lo ? 1U : 0U;
    r.lo = lo;
  } else {
    r.hi += std::uint64_t{1} << (s - 1U - kWordBits);
  }
  if (s >= kWordBits) {
    out = r.hi >> (s - kWordBits);
    return true;
  }
  if ((r.hi >> s) != 0U) {
    return false;
  }
  out = (r.lo >> s) | (r.hi << (kWordBits - s));
  return true;
}

std::uint32_t bit_length(std::uint64_t v) {
  std::uint32_t n = 0;
  for (std::uint32_t i = 0; i < kWordBits && v != 0U; ++i) {
    v >>= 1U;
    ++n;
  }
  return n;
}

}  // namespace

Ieee754Status scaled_from_binary64(std::uint64_t bits, std::uint32_t scale,
                                   std::int64_t& out) noexcept {
  out = 0;
  const bool negative = (bits >> kSignShift) != 0U;
  const auto biased = static_cast<std::uint32_t>((bits >> kFractionBits) & kExponentMask);
  const std::uint64_t fraction = bits & kFractionMask;
  if (biased == kExponentMask) {
    return Ieee754Status::kNotFinite;
  }
  // Subnormals have no hidden bit and the exponent of biased = 1.
  const std::uint64_t mantissa = biased == 0U ? fraction : fraction | kHiddenBit;
  const std::int32_t exponent =
      (biased == 0U ? 1 : static_cast<std::int32_t>(biased)) - kMantissaShift;
  const U128 product = mul_53x32(mantissa, scale == 0U ? 1U : scale);
  std::uint64_t magnitude = 0;
  bool fits = true;
  if (exponent >= 0) {
    const auto e = static_cast<std::uint32_t>(exponent);
    fits = product.hi == 0U && e < kWordBits && (product.lo >> (kWordBits - 1U - e)) == 0U;
    magnitude = fits ? product.lo << e : 0U;
  } else {
    const auto s = static_cast<std::uint32_t>(-exponent);
    // Past 2^-128 of the product every finite double rounds to 0 (the product is < 2^85).
    constexpr std::uint32_t kMaxShift = 2 * kWordBits - 1U;
    fits = s > kMaxShift || shift_right_round(product, s, magnitude);
  }
  if (!fits || magnitude > kInt64MaxMagnitude) {
    out = negative ? -static_cast<std::int64_t>(kInt64MaxMagnitude) - 1
                   : static_cast<std::int64_t>(kInt64MaxMagnitude);
    return Ieee754Status::kSaturated;
  }
  out = negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
  return Ieee754Status::kOk;
}

Ieee754Status scaled32_from_binary64(std::uint64_t bits, std::uint32_t scale,
                                     std::int32_t& out) noexcept {
  std::int64_t wide = 0;
  Ieee754Status status = scaled_from_binary64(bits, scale, wide);
  constexpr std::int64_t kMax = 0x7FFF'FFFF;
  constexpr std::int64_t kMin = -kMax - 1;
  if (wide > kMax || wide < kMin) {
    wide = wide > kMax ? kMax : kMin;
    status = Ieee754Status::kSaturated;
  }
  out = static_cast<std::int32_t>(wide);
  return status;
}

std::uint64_t binary64_from_scaled(std::int64_t value, std::uint32_t scale) noexcept {
  if (value == 0) {
    return 0;
  }
  const std::uint64_t sign = value < 0 ? std::uint64_t{1} << kSignShift : 0U;
  // |value| without overflow for INT64_MIN.
  const std::uint64_t m =
      value < 0 ? ~static_cast<std::uint64_t>(value) + 1U : static_cast<std::uint64_t>(value);
  const std::uint64_t d = scale == 0U ? 1U : scale;
  std::uint64_t q = m / d;
  std::uint64_t r = m % d;
  std::int32_t exp2 = 0;  // value / scale = (q + r/d) · 2^exp2
  bool sticky = false;
  // Quotient bits until q holds the significand plus a rounding bit.
  for (std::uint32_t i = 0; i < kMaxDivisionSteps && bit_length(q) < kSignificandWithRound; ++i) {
    r <<= 1U;
    q <<= 1U;
    if (r >= d) {
      r -= d;
      q |= 1U;
    }
    --exp2;
  }
  sticky = r != 0U;
  const std::uint32_t length = bit_length(q);
  if (length > kSignificandWithRound) {
    const std::uint32_t k = length - kSignificandWithRound;
    sticky = sticky || (q & ((std::uint64_t{1} << k) - 1U)) != 0U;
    q >>= k;
    exp2 += static_cast<std::int32_t>(k);
  }
  // Round to nearest, ties to even, on the last (rounding) bit.
  const bool round_bit = (q & 1U) != 0U;
  q >>= 1U;
  ++exp2;
  if (round_bit && (sticky || (q & 1U) != 0U)) {
    ++q;
    if (q == (kHiddenBit << 1U)) {
      q >>= 1U;
      ++exp2;
    }
  }
  // q in [2^52, 2^53): value = q · 2^exp2; |value| < 2^63 and scale < 2^32 keep it normal.
  const auto biased = static_cast<std::uint64_t>(exp2 + kMantissaShift);
  return sign | (biased << kFractionBits) | (q & kFractionMask);
}

}  // namespace haptos::boards::ur5e
