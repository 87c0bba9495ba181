// A wide accumulator for sums of products, rounded once when read.
//
// Products of two int32 raws are exact in int64 (|a*b| <= 2^62), but a sum of a dozen of them is
// not. Accum keeps the sum modulo 2^64 plus a count of wraps, so the true sum is
// lo + wraps * 2^64 exactly (an extended int64 of 96 bits). Dot products, mat x vec and mat x mat
// use it, so each output element is one rounding of the exact sum of its products.
#pragma once

#include <bit>
#include <cstdint>

#include "haptos/fx/q.hpp"

namespace haptos::fx {

template <int kFrac>
struct Accum {
  static_assert(kFrac >= 0 && kFrac <= 62, "Accum<F>: F fraction bits of a sum of products");
  static constexpr int kFracBits = kFrac;

  std::int64_t lo = 0;     // the sum modulo 2^64, two's complement
  std::int32_t wraps = 0;  // the true sum is lo + wraps * 2^64

  // The carry comes from the add's overflow flag: one branch, never taken while the sum stays
  // within int64 (every kernel's sums do), instead of two compares per add.
  constexpr void add_raw(std::int64_t v) noexcept {
    if (__builtin_add_overflow(lo, v, &lo)) {
      wraps += v > 0 ? 1 : -1;
    }
  }
  constexpr void sub_raw(std::int64_t v) noexcept {
    // -v overflows only for INT64_MIN, which no product or shifted Q reaches (|v| <= 2^62).
    add_raw(-v);
  }
  // + a * b; the formats must add up to this accumulator's.
  template <int kFa, int kFb>
  constexpr void add_product(Q<kFa> a, Q<kFb> b) noexcept {
    static_assert(kFa + kFb == kFrac, "Accum::add_product: Fa + Fb must equal the accumulator's F");
    add_raw(std::int64_t{a.raw} * b.raw);
  }
  template <int kFa, int kFb>
  constexpr void sub_product(Q<kFa> a, Q<kFb> b) noexcept {
    static_assert(kFa + kFb == kFrac, "Accum::sub_product: Fa + Fb must equal the accumulator's F");
    add_raw(-(std::int64_t{a.raw} * b.raw));
  }
  // + x, exactly (x is widened to this accumulator's fraction bits).
  template <int kG>
  constexpr void add(Q<kG> x) noexcept {
    static_assert(kG <= kFrac && kFrac - kG <= 31, "Accum::add: x must widen exactly");
    add_raw(std::int64_t{x.raw} * (std::int64_t{1} << (kFrac - kG)));
  }
  template <int kG>
  constexpr void sub(Q<kG> x) noexcept {
    static_assert(kG <= kFrac && kFrac - kG <= 31, "Accum::sub: x must widen exactly");
    add_raw(-(std::int64_t{x.raw} * (std::int64_t{1} << (kFrac - kG))));
  }
  // True when the sum still fits an int64 (then lo is the sum).
  [[nodiscard]] constexpr bool fits_int64() const noexcept { return wraps == 0; }
};

namespace detail {
// The sum * 2^-s as a saturated int32 raw, one rounding (to nearest, ties away); s may be negative.
template <int kFrac>
[[nodiscard]] constexpr std::int32_t round_accum(const Accum<kFrac>& acc, int s) noexcept {
  if (acc.wraps == 0) {
    return scale_pow2_sat(acc.lo, -s);
  }
  // |sum| >= 2^63. With s <= 32 the result is >= 2^31: out of range.
  constexpr int kSaturatingShift = 32;
  if (s <= kSaturatingShift) {
    return overflowed(acc.wraps < 0);
  }
  // floor(sum / 2^s) = wraps * 2^(64 - s) + floor(lo / 2^s), then round on the dropped bits.
  constexpr int kWordBits = 64;
  if (s >= kWordBits) {
    return saturate(round_shift(acc.wraps, s - kWordBits));  // lo < 2^63 adds < 1/2 at 2^s
  }
  const std::uint64_t mask = (std::uint64_t{1} << s) - 1U;
  const std::uint64_t frac = static_cast<std::uint64_t>(acc.lo) & mask;
  const std::uint64_t half = std::uint64_t{1} << (s - 1);
  const bool up = frac > half || (frac == half && acc.wraps > 0);
  const std::int64_t q = std::int64_t{acc.wraps} * (std::int64_t{1} << (kWordBits - s)) +
                         (acc.lo >> s) + (up ? 1 : 0);
  return saturate(q);
}

// An upper bound on the bits of the sum: |sum| < 2^bits (0 for a zero sum).
template <int kFrac>
[[nodiscard]] constexpr int accum_bit_width(const Accum<kFrac>& acc) noexcept {
  constexpr int kWordBits = 64;
  if (acc.wraps == 0) {
    return static_cast<int>(std::bit_width(magnitude(acc.lo)));
  }
  return kWordBits + static_cast<int>(std::bit_width(magnitude(acc.wraps)));
}
}  // namespace detail

// The accumulated sum in the format QOut: one rounding (to nearest, ties away), saturating.
// A sum below 2^62 whose result fits takes the short path — floor((x + half) / 2^s) for x >= 0,
// floor((x + half - 1) / 2^s) for x < 0, which is the same rule; everything else (a wrapped sum,
// a result that saturates and raises kOverflow, a widening) goes through round_accum.
template <QFormat QOut, int kFrac>
[[nodiscard]] constexpr QOut round(const Accum<kFrac>& acc) noexcept {
  constexpr int kShift = kFrac - QOut::kFracBits;
  if constexpr (kShift >= 1) {
    constexpr std::int64_t kShortPathLimit = std::int64_t{1} << 62;
    constexpr int kSignShift = 63;
    if (acc.wraps == 0 && acc.lo > -kShortPathLimit && acc.lo < kShortPathLimit) {
      constexpr std::int64_t kHalf = std::int64_t{1} << (kShift - 1);
      const std::int64_t q = (acc.lo + kHalf + (acc.lo >> kSignShift)) >> kShift;
      if (q >= detail::kRawMin && q <= detail::kRawMax) {
        return QOut::from_raw(static_cast<std::int32_t>(q));
      }
    }
  }
  return QOut::from_raw(detail::round_accum(acc, kShift));
}

}  // namespace haptos::fx
