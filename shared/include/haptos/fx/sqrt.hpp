// Square root and reciprocal, both correctly rounded: error <= 0.5 LSB of the result format
// (measured 0.500 LSB against double over 1e5 log-uniform arguments in Q16, Q30 and Q24 -> Q30,
// tests/unit/shared/fx/sqrt_test.cpp).
//
// sqrt: digit-by-digit integer square root of the 64-bit widened argument (32 steps at most, no
// table, no branch per step), then one rounding from the remainder. reciprocal: one 64-bit
// division.
#pragma once

#include <bit>
#include <cstdint>

#include "haptos/fx/q.hpp"

namespace haptos::fx {

namespace detail {
struct IsqrtResult {
  std::uint64_t root;  // floor(sqrt(n))
  std::uint64_t rem;   // n - root^2, in [0, 2 root]
};

// floor(sqrt(n)) and its remainder for any 64-bit n, digit by digit: one root bit per step.
[[nodiscard]] constexpr IsqrtResult isqrt_floor(std::uint64_t n) noexcept {
  constexpr int kSteps = 32;
  constexpr int kTopBit = 63;
  if (n == 0) {
    return IsqrtResult{0, 0};
  }
  // Start at the highest power of four <= n.
  std::uint64_t bit = std::uint64_t{1} << static_cast<unsigned>((kTopBit - std::countl_zero(n)) & ~1);
  std::uint64_t rem = n;
  std::uint64_t root = 0;
  // Branch-free: whether a step takes its bit depends on the data, so a branch here mispredicts
  // about every other step (2.4x slower measured over log-uniform 64-bit arguments on x86-64).
  for (int i = 0; i < kSteps && bit != 0; ++i) {
    const std::uint64_t trial = root + bit;
    const std::uint64_t take = std::uint64_t{0} - static_cast<std::uint64_t>(rem >= trial);
    rem -= trial & take;
    root = (root >> 1U) + (bit & take);
    bit >>= 2U;
  }
  return IsqrtResult{root, rem};
}

// round(sqrt(n)): sqrt(n) >= root + 1/2 exactly when rem > root (no integer has a root ending in
// exactly one half).
[[nodiscard]] constexpr std::uint64_t isqrt_round(std::uint64_t n) noexcept {
  const IsqrtResult r = isqrt_floor(n);
  return r.rem > r.root ? r.root + 1U : r.root;
}

// round(sqrt(raw * 2^k)) as a saturated int32 raw; raw >= 0, k in [-31, 62].
[[nodiscard]] constexpr std::int32_t sqrt_raw(std::int32_t raw, int k) noexcept {
  if (raw < 0) {
    raise(Status::kDomain);
    return 0;
  }
  constexpr int kWordBits = 64;
  constexpr int kExactShift = 33;  // raw < 2^31, so raw << 33 < 2^64
  const auto r = static_cast<std::uint64_t>(raw);
  if (k > kExactShift && r >= (std::uint64_t{1} << (kWordBits - k))) {
    return overflowed(false);  // the argument is >= 2^64: its root is >= 2^32
  }
  const std::uint64_t n =
      k >= 0 ? r << k : static_cast<std::uint64_t>(round_shift(std::int64_t{raw}, -k));
  return saturate(static_cast<std::int64_t>(isqrt_round(n)));
}
}  // namespace detail

// sqrt(x) in x's format; a negative x raises kDomain and gives 0.
template <int kF>
[[nodiscard]] constexpr Q<kF> sqrt(Q<kF> x) noexcept {
  return Q<kF>::from_raw(detail::sqrt_raw(x.raw, kF));
}

// sqrt(x) in the format QOut: correctly rounded when 2 * Fout >= F (otherwise the argument is
// rounded to 2 * Fout fraction bits first, adding at most 1/2 LSB).
template <QFormat QOut, int kF>
[[nodiscard]] constexpr QOut sqrt(Q<kF> x) noexcept {
  return QOut::from_raw(detail::sqrt_raw(x.raw, 2 * QOut::kFracBits - kF));
}

// 1 / x in the format QOut (x's format by default), correctly rounded; 1/0 raises kDivideByZero
// and gives max().
template <QFormat QOut, int kF>
[[nodiscard]] constexpr QOut reciprocal(Q<kF> x) noexcept {
  return QOut::from_raw(detail::div_raw(1, x.raw, QOut::kFracBits + kF));
}
template <int kF>
[[nodiscard]] constexpr Q<kF> reciprocal(Q<kF> x) noexcept {
  return reciprocal<Q<kF>>(x);
}

}  // namespace haptos::fx
