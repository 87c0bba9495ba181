// Block floating point for the linear solves: a vector of int32 mantissas sharing one binary
// exponent, and the triangular substitutions over Q30 factors that keep it normalised.
//
// The solves scale the matrix to entries below 1 (A = 2^E S) so the factor fits Q30, but the
// solution of a system with condition number κ can be κ times larger than its right-hand side:
// no fixed format holds it for every matrix. So the intermediate vectors are mantissas below
// 2^29 with a common exponent that grows (shifting all mantissas right) whenever a new entry
// would not fit; errors are then relative to the vector's largest entry, as in floating point.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/vec.hpp"

// The bodies of those loops inline into the kernel (as the loops they replace were) when
// optimising for speed; a size-optimised MCU image keeps them as the compiler chooses.
// HAPTOS_FX_FLATTEN marks a whole kernel (the LDLᵀ factor and solve) whose every call, down to
// bit_width and saturate, belongs inline: the unrolled 6x6 factor is large enough that the
// compiler's size budget would otherwise call those one-instruction helpers out of line.
#if defined(__GNUC__) && !defined(__OPTIMIZE_SIZE__)
#define HAPTOS_FX_INLINE __attribute__((always_inline))
#define HAPTOS_FX_FLATTEN __attribute__((flatten))
#else
#define HAPTOS_FX_INLINE
#define HAPTOS_FX_FLATTEN
#endif

namespace haptos::fx {
// A block size known at compile time (ldlt.hpp): the factor and the solve do the same arithmetic,
// bit for bit, as for a run-time n, with every index a constant.
template <std::size_t kN>
using Dim = std::integral_constant<std::size_t, kN>;
}  // namespace haptos::fx

namespace haptos::fx::detail {

// The loops of the solves over a block of n indices, in order. For a run-time n a plain loop; for
// a Dim<k> one call per index with the index a constant, so that no array of the factorisation or
// the substitutions needs an address and their entries stay in registers: the 3- and 6-joint
// solves are bound by the latency of their dependent steps, to which every store and reload adds.
template <typename Body>
constexpr void for_each_index(std::size_t n, Body&& body) {
  for (std::size_t i = 0; i < n; ++i) {
    body(i);
  }
}
template <typename Body, std::size_t... kI>
HAPTOS_FX_INLINE constexpr void for_each_constant(Body& body, std::index_sequence<kI...> /*i*/) {
  (body(Dim<kI>{}), ...);
}
template <std::size_t kN, typename Body>
HAPTOS_FX_INLINE constexpr void for_each_index(Dim<kN> /*n*/, Body&& body) {
  for_each_constant(body, std::make_index_sequence<kN>{});
}

// The same while body(i) returns true: false when one returned false (the later ones not called).
template <typename Body>
[[nodiscard]] constexpr bool for_each_index_while(std::size_t n, Body&& body) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!body(i)) {
      return false;
    }
  }
  return true;
}
template <typename Body, std::size_t... kI>
[[nodiscard]] HAPTOS_FX_INLINE constexpr bool for_each_constant_while(
    Body& body, std::index_sequence<kI...> /*i*/) {
  return (body(Dim<kI>{}) && ...);
}
template <std::size_t kN, typename Body>
[[nodiscard]] HAPTOS_FX_INLINE constexpr bool for_each_index_while(Dim<kN> /*n*/, Body&& body) {
  return for_each_constant_while(body, std::make_index_sequence<kN>{});
}

// body(i) for i in [first, last) within a block of n: a loop from first for a run-time n; for a
// Dim<k>, every index of the block tested against the bounds (which fold to constants there).
template <typename Body>
constexpr void for_each_index_in(std::size_t first, std::size_t last, std::size_t /*n*/,
                                 Body&& body) {
  for (std::size_t i = first; i < last; ++i) {
    body(i);
  }
}
template <std::size_t kN, typename Body>
HAPTOS_FX_INLINE constexpr void for_each_index_in(std::size_t first, std::size_t last, Dim<kN> n,
                                                  Body&& body) {
  for_each_index(n, [&](std::size_t i) HAPTOS_FX_INLINE {
    if (i >= first && i < last) {
      body(i);
    }
  });
}

// n + 1 in the kind of n (the count of the indices up to and including n).
[[nodiscard]] constexpr std::size_t count_through(std::size_t n) noexcept {
  return n + 1U;
}
template <std::size_t kN>
[[nodiscard]] constexpr Dim<kN + 1U> count_through(Dim<kN> /*n*/) noexcept {
  return {};
}

inline constexpr int kBfpMantissaBits = 29;  // |m| <= 2^29: 11 products of 2^30 x 2^29 fit int64
inline constexpr std::int64_t kBfpMantissaMax = std::int64_t{1} << kBfpMantissaBits;
inline constexpr int kQ30Bits = 30;

// value_i = m[i] * 2^(exp2 - 30)
template <std::size_t N>
struct Bfp {
  std::array<std::int32_t, N> m{};
  int exp2 = 0;
};

// Scale that brings a largest magnitude `top` (> 0) to [2^(bits-1), 2^bits): value * 2^shift.
[[nodiscard]] constexpr int normalising_shift(std::uint64_t top, int bits) noexcept {
  return bits - static_cast<int>(std::bit_width(top));
}

// x 2^s rounded (ties away from zero) for a result known to fit an int32: scale_pow2_sat (q.hpp)
// without its saturation, inline in the unrolled loops. Only x = 0 comes with s >= 32.
[[nodiscard]] HAPTOS_FX_INLINE constexpr std::int32_t mantissa_shift(std::int64_t x,
                                                                     int s) noexcept {
  constexpr int kInt32Bits = 32;
  if (s >= 0) {
    return s >= kInt32Bits ? 0 : static_cast<std::int32_t>(x * (std::int64_t{1} << s));
  }
  return -s > kMaxRightShift ? 0 : static_cast<std::int32_t>(round_shift(x, -s));
}

// The vector c_i = v_i 2^-e_i (v in any Q format) as a normalised Bfp; false for the zero vector.
// Only the first n entries are read; the rest of `out` is zero.
// (The entries as a plain array: a caller that holds them so, a robot's JointArray, then needs
// no copy, whose element-wise stores and block reload a PC cannot forward.)
template <std::size_t N, int kF, typename Count = std::size_t>
[[nodiscard]] constexpr bool to_bfp(const std::array<Q<kF>, N>& v, const std::array<int, N>& e,
                                    Bfp<N>& out, Count n = N) noexcept {
  bool any_nonzero = false;
  int top = 0;  // the largest bit_width(v_i) - e_i
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    const int bits = static_cast<int>(std::bit_width(magnitude(v[i].raw)));
    if (bits != 0 && (!any_nonzero || bits - e[i] > top)) {
      top = bits - e[i];
      any_nonzero = true;
    }
  });
  out.exp2 = 0;
  if (!any_nonzero) {
    out.m.fill(0);
    return false;
  }
  const int shift = kBfpMantissaBits - top;
  // bit_width(v_i) - e_i <= top: |m_i| <= 2^29 needs no saturation. Each entry of the storage is
  // written once (zero past n) rather than cleared first, so that the unrolled loops keep the
  // mantissas in registers.
  for_each_index(Dim<N>{}, [&](auto i) HAPTOS_FX_INLINE {
    out.m[i] = i < n ? mantissa_shift(v[i].raw, shift - e[i]) : 0;
  });
  // c_i = raw 2^-F 2^-e_i = m_i 2^-shift 2^-F = m_i 2^(exp2 - 30)
  out.exp2 = kQ30Bits - shift - kF;
  return true;
}
template <std::size_t N, int kF, typename Count = std::size_t>
[[nodiscard]] constexpr bool to_bfp(const Vec<N, Q<kF>>& v, const std::array<int, N>& e,
                                    Bfp<N>& out, Count n = N) noexcept {
  return to_bfp(v.e, e, out, n);
}

// The same vector with each entry times 2^-e_i, renormalised to one exponent.
template <std::size_t N>
[[nodiscard]] constexpr Bfp<N> unscale(const Bfp<N>& v, const std::array<int, N>& e) noexcept {
  Bfp<N> out;
  bool any_nonzero = false;
  int top = 0;
  for (std::size_t i = 0; i < N; ++i) {
    const int bits = static_cast<int>(std::bit_width(magnitude(v.m[i])));
    if (bits != 0 && (!any_nonzero || bits - e[i] > top)) {
      top = bits - e[i];
      any_nonzero = true;
    }
  }
  if (!any_nonzero) {
    return out;
  }
  const int shift = kBfpMantissaBits - top;
  for (std::size_t i = 0; i < N; ++i) {
    out.m[i] = scale_pow2_sat(v.m[i], shift - e[i]);
  }
  out.exp2 = v.exp2 - shift;
  return out;
}

// Stores q (a mantissa at v's exponent, possibly too large) as entry i, raising v's exponent and
// shifting the entries already stored, [first, last), when it does not fit.
template <std::size_t N, typename Count = std::size_t>
constexpr void bfp_store(Bfp<N>& v, std::size_t i, std::int64_t q, std::size_t first,
                         std::size_t last, Count n = N) noexcept {
  const std::uint64_t mag = magnitude(q);
  int grow = 0;
  if (mag > static_cast<std::uint64_t>(kBfpMantissaMax)) {
    grow = static_cast<int>(std::bit_width(mag)) - kBfpMantissaBits;
    for_each_index_in(first, last, n, [&](std::size_t k) HAPTOS_FX_INLINE {
      v.m[k] = static_cast<std::int32_t>(round_shift(v.m[k], grow));
    });
    v.exp2 += grow;
  }
  v.m[i] = static_cast<std::int32_t>(round_shift(q, grow));
}

// rhs mantissa at exponent `from` as a Q60 term at exponent `to` >= from.
[[nodiscard]] constexpr std::int64_t align_q60(std::int32_t m, int from, int to) noexcept {
  const int drop = to - from;
  constexpr int kMaxDrop = 62;
  if (drop > kMaxDrop) {
    return 0;
  }
  return round_shift(std::int64_t{m} * (std::int64_t{1} << kQ30Bits), drop);
}

// round(acc / T_ii), the one division per row of the substitutions: exact by default; the LDLᵀ
// solve multiplies by the reciprocals its factorization stored instead (ldlt.hpp).
template <std::size_t N>
struct DivideByDiagonal {
  const Mat<N, N, Q30>& t;
  [[nodiscard]] constexpr std::int64_t operator()(std::int64_t acc, std::size_t i) const noexcept {
    return div_round(acc, t(i, i).raw);
  }
};

// Solves T u = r for lower-triangular T (Q30, entries of magnitude <= 1, row norms <= 1,
// positive diagonal) on its leading n x n block, dividing by T's diagonal with `divide`. u starts
// at r's exponent; its entries past n are zero.
template <std::size_t N, typename Count, typename Divide>
[[nodiscard]] constexpr Bfp<N> forward_substitute(const Mat<N, N, Q30>& t, const Bfp<N>& r, Count n,
                                                  Divide divide) noexcept {
  Bfp<N> u;
  u.exp2 = r.exp2;
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    // |Σ T_ij u_j| <= |T_i| |u| <= sqrt(11) 2^59: no wrap.
    std::int64_t acc = align_q60(r.m[i], r.exp2, u.exp2);
    for_each_index(i, [&](auto j) HAPTOS_FX_INLINE { acc -= std::int64_t{t(i, j).raw} * u.m[j]; });
    bfp_store(u, i, divide(acc, i), 0, i, n);
  });
  return u;
}
template <std::size_t N>
[[nodiscard]] constexpr Bfp<N> forward_substitute(const Mat<N, N, Q30>& t,
                                                  const Bfp<N>& r) noexcept {
  return forward_substitute(t, r, std::size_t{N}, DivideByDiagonal<N>{t});
}

// Solves Tᵀ x = r for the same T, from the last row of the leading n x n block up.
template <std::size_t N, typename Count, typename Divide>
[[nodiscard]] constexpr Bfp<N> backward_substitute(const Mat<N, N, Q30>& t, const Bfp<N>& r,
                                                   Count n, Divide divide) noexcept {
  Bfp<N> x;
  x.exp2 = r.exp2;
  for_each_index(n, [&](std::size_t k) HAPTOS_FX_INLINE {
    const std::size_t i = n - 1U - k;
    // |Σ T_ji x_j| <= |column below i| |x| <= sqrt(11) sqrt(11) 2^59 < 2^63: no wrap.
    std::int64_t acc = align_q60(r.m[i], r.exp2, x.exp2);
    for_each_index_in(i + 1U, n, n, [&](std::size_t j) HAPTOS_FX_INLINE {
      acc -= std::int64_t{t(j, i).raw} * x.m[j];
    });
    bfp_store(x, i, divide(acc, i), i + 1U, n, n);
  });
  return x;
}
template <std::size_t N>
[[nodiscard]] constexpr Bfp<N> backward_substitute(const Mat<N, N, Q30>& t,
                                                   const Bfp<N>& r) noexcept {
  return backward_substitute(t, r, std::size_t{N}, DivideByDiagonal<N>{t});
}

// Entry i times 2^-e_i, in the format QOut, saturating; entries past n are zero.
// Into a plain array, each entry of its storage written once.
template <QFormat QOut, std::size_t N, typename Count = std::size_t>
constexpr void from_bfp_to(const Bfp<N>& v, const std::array<int, N>& e, Count n,
                           std::array<QOut, N>& out) noexcept {
  for_each_index(Dim<N>{}, [&](auto i) HAPTOS_FX_INLINE {
    out[i] =
        i < n ? QOut::from_raw(scale_pow2_sat(v.m[i], v.exp2 - kQ30Bits - e[i] + QOut::kFracBits))
              : QOut{};
  });
}
template <QFormat QOut, std::size_t N, typename Count = std::size_t>
[[nodiscard]] constexpr Vec<N, QOut> from_bfp(const Bfp<N>& v, const std::array<int, N>& e,
                                              Count n = N) noexcept {
  Vec<N, QOut> out;
  from_bfp_to(v, e, n, out.e);
  return out;
}

}  // namespace haptos::fx::detail
