// M⁻¹ v without block floating point: an LDLᵀ factor that also keeps its multipliers L, and a
// solve that substitutes through L in plain int64 with one scale for the whole solve, chosen
// before it (firmware/robot mass_factor / mass_solve, the shipped robots' 3 and 6 joints).
//
// ldlt.hpp's solve divides in every row of both substitutions (C u = b and Cᵀ x = D u with
// C = L D) and renormalises its block-floating-point vector after every row that grows it: each
// row's step waits for a 64x64 -> 128 multiply by the reciprocal and a normalisation after the
// previous one (perf on robot_bench minv_v: 43 % of factor + solve for the PUMA).
// Here the factorisation (ldlt.hpp, the same C, exponents and reciprocals, bit for bit) also
// stores L_ji above the diagonal of its C storage, in Q26 (|L| < 32; f.l_upper says all fit), and
// the solve runs
//   b scaled by the factor's row exponents (A = P S P, spd.hpp) to B_i = b_i 2^(t - e_i) in Q56,
//   |B| < 2^51: 3 bits of room for z to grow;
//   forward   z_i = B_i - Σ_{j<i} L_ij z_j            (L z = B, L unit lower triangular);
//   diagonal  w_i = z_i / D_i 2^-G                     (every row at once: no dependent chain),
//             G = max_i log2(1 / D_i) rounded up plus kSharedGrowthSlack: w and y are kept G
//             bits below z's scale, the room for them to grow, and z keeps its full precision
//             (the small residuals of an ill-conditioned direction are divided by small pivots);
//   backward  y_i = w_i - Σ_{j>i} L_ji y_j            (Lᵀ y = w), x_i = y_i 2^(G - e_i),
// with z, w and y in Q30 and the sums in Q56: one multiply and a subtraction per row after the
// previous row, and no reciprocal, in either substitution. With |z|, |w|, |y| < 2^28 and
// |L| < 2^31 raw no sum leaves int64 (2^54 + 11 2^59 < 2^63 up to 12x12). Whether they stayed
// below 2^28 is checked once, on the OR of all their magnitudes, after the solve (the arithmetic
// wraps rather than overflows meanwhile, as sub_product in ldlt.hpp); when not (or when an L
// did not fit Q26), ldlt.hpp's solve runs instead on the same factor. The fixed scales cost a few
// of the largest entry's 28 bits: errors relative to ||x||∞, as with block floating point, a few
// bits larger (tests/unit/shared/fx/ldlt_shared_test.cpp bounds them).
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/bfp.hpp"
#include "haptos/fx/ldlt.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/spd.hpp"

namespace haptos::fx {

// ldlt_factor_leading for a block size fixed at compile time, storing L as well: the same status
// and the same C, exp2 and d_inv, plus Lᵀ above the diagonal for ldlt_solve_with_l.
template <std::size_t N, int kF, std::size_t kN>
constexpr SolveStatus ldlt_factor_with_l(const Mat<N, N, Q<kF>>& a, Dim<kN> n, LdltFactor<N>& f,
                                         Q30 pivot_min_rel = kDefaultPivotMinRel) noexcept {
  static_assert(kN <= N, "ldlt_factor_with_l: the block must fit the storage");
  return detail::ldlt_factor_count<N, kF, Dim<kN>, true>(a, n, f, pivot_min_rel);
}

namespace detail {
inline constexpr int kSharedRhsBits = 54;       // |B_i| < 2^(54 - kSharedForwardSlack) in Q56
inline constexpr int kSharedForwardSlack = 3;   // growth of z = L⁻¹ B over B, in bits
inline constexpr int kSharedLFracBits = kLUpperFracBits;            // L in Q26
inline constexpr int kSharedSumBits = kQ30Bits + kSharedLFracBits;  // Q56 sums
inline constexpr int kSharedFitBits = 28;       // |z|, |w|, |x| < 2^28 in Q30
inline constexpr int kSharedGrowthSlack = 2;    // growth of y = L⁻ᵀ w over max 1 / D_i z
inline constexpr int kReciprocalTopShift = 62;  // shift of 1 / D for D in [1/2, 1) (ldlt.hpp)

// log2 of the largest 1 / D_i, rounded up: 1 / D_i <= 2^(62 - shift_i) for d_i >= 2^(bits - 1).
template <std::size_t N, std::size_t kN>
[[nodiscard]] HAPTOS_FX_INLINE constexpr int reciprocal_growth_bits(const LdltFactor<N>& f,
                                                                    Dim<kN> n) noexcept {
  int shift_min = kReciprocalTopShift;
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    shift_min = f.d_inv[i].shift < shift_min ? f.d_inv[i].shift : shift_min;
  });
  return kReciprocalTopShift - shift_min;
}

// a - l v in wrapping two's complement, l an int32 (sub_product for the other operand order).
[[nodiscard]] HAPTOS_FX_INLINE constexpr std::int64_t sub_product_l(std::int64_t a, std::int32_t l,
                                                                    std::int64_t v) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) -
                                   static_cast<std::uint64_t>(std::int64_t{l}) *
                                       static_cast<std::uint64_t>(v));
}

// round(x 2^-26) of a Q56 sum to Q30 (arithmetic shift of a wrapped sum: defined, and checked).
[[nodiscard]] HAPTOS_FX_INLINE constexpr std::int64_t q56_to_q30(std::int64_t x) noexcept {
  constexpr std::uint64_t kHalf = std::uint64_t{1} << (kSharedLFracBits - 1);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(x) + kHalf) >> kSharedLFracBits;
}

// z / D 2^-g in Q30 for |z| < 2^28 raw: z m < 2^60 (wrapping for an unchecked z, then
// rejected); a total shift past 62 leaves 0, as the exact quotient rounds.
[[nodiscard]] HAPTOS_FX_INLINE constexpr std::int64_t divide_q30(std::int64_t z, PivotReciprocal r,
                                                                 int g) noexcept {
  constexpr int kMaxDown = 62;
  const int down_raw = r.shift - kQ30Bits + g;  // in [2, 32] + g
  const int down = down_raw > kMaxDown ? kMaxDown : down_raw;
  const auto p = static_cast<std::int64_t>(static_cast<std::uint64_t>(z) * r.m);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(p) +
                                   (std::uint64_t{1} << (down - 1))) >>
         down;
}

// The fast path; false (x untouched) when an entry outgrew the scale.
template <QFormat QOut, std::size_t N, int kF, std::size_t kN>
[[nodiscard]] HAPTOS_FX_FLATTEN constexpr bool ldlt_solve_with_l_fits(
    const LdltFactor<N>& f, const std::array<Q<kF>, N>& b, Dim<kN> n,
    std::array<QOut, N>& x) noexcept {
  const int growth = reciprocal_growth_bits(f, n) + kSharedGrowthSlack;  // w and y below z
  // The widest b_i 2^-e_i, in bits (as to_bfp in bfp.hpp); a zero b gives x = 0 on the way.
  int top = -kSharedRhsBits;
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    const int bits = static_cast<int>(std::bit_width(magnitude(b[i].raw))) - f.exp2[i];
    top = bits > top ? bits : top;
  });
  const int t = kSharedRhsBits - kSharedForwardSlack - top;
  std::array<std::int64_t, kN> z{};
  std::uint64_t fit_bits = 0;
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    const int shift = t - f.exp2[i];  // |shift| <= 54 + 31 + 16: left ones are exact
    std::int64_t acc =
        shift >= 0
            ? static_cast<std::int64_t>(static_cast<std::uint64_t>(std::int64_t{b[i].raw})
                                        << (shift > kMaxRightShift ? 0 : shift))
            : round_shift(b[i].raw, -shift > kMaxRightShift ? kMaxRightShift : -shift);
    for_each_index(i, [&](auto j) HAPTOS_FX_INLINE {
      acc = sub_product_l(acc, f.c(j, i).raw, z[j]);  // L_ij, stored above the diagonal
    });
    z[i] = q56_to_q30(acc);
    fit_bits |= magnitude(z[i]);
  });
  std::array<std::int64_t, kN> w{};
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    w[i] = divide_q30(z[i], f.d_inv[i], growth);
    fit_bits |= magnitude(w[i]);
  });
  std::array<std::int64_t, kN> y{};
  for_each_index(n, [&](auto k) HAPTOS_FX_INLINE {
    constexpr std::size_t i = kN - 1U - decltype(k)::value;
    std::int64_t acc = static_cast<std::int64_t>(static_cast<std::uint64_t>(w[i])
                                                 << kSharedLFracBits);
    for_each_index(n, [&](auto j) HAPTOS_FX_INLINE {
      if constexpr (decltype(j)::value > i) {
        acc = sub_product_l(acc, f.c(i, j).raw, y[j]);  // L_ji
      }
    });
    y[i] = q56_to_q30(acc);
    fit_bits |= magnitude(y[i]);
  });
  if (static_cast<int>(std::bit_width(fit_bits)) > kSharedFitBits) {
    return false;
  }
  // B = P⁻¹ b 2^(kF + t - 56) in value and S (P x) = P⁻¹ b, so y_i = x_i 2^(e_i + kF + t - 56 - G):
  // x_i in QOut is y_raw 2^(QOut - 30 + 56 - e_i - kF - t + G).
  const int out_shift = QOut::kFracBits + kSharedSumBits - kQ30Bits - kF - t + growth;
  for_each_index(Dim<N>{}, [&](auto i) HAPTOS_FX_INLINE {
    if constexpr (decltype(i)::value < kN) {
      x[i] = QOut::from_raw(scale_pow2_sat(y[i], out_shift - f.exp2[i]));
    } else {
      x[i] = QOut{};
    }
  });
  return true;
}
}  // namespace detail

// x = A⁻¹ b in QOut (saturating) for the factor's kN x kN block; entries of b past kN are not read,
// those of x are zero. Any other factor (another block, one without L, an L too large for Q26,
// a failed one) is solved by ldlt_solve, as is a system that outgrew the fast path's scale:
// always the solution.
template <QFormat QOut, std::size_t N, int kF, std::size_t kN>
constexpr SolveStatus ldlt_solve_with_l(const LdltFactor<N>& f, const std::array<Q<kF>, N>& b,
                                        Dim<kN> n, std::array<QOut, N>& x) noexcept {
  static_assert(kN <= N, "ldlt_solve_with_l: the block must fit the storage");
  if (f.l_upper && f.n == kN && f.status == SolveStatus::kOk &&
      detail::ldlt_solve_with_l_fits(f, b, n, x)) {
    return SolveStatus::kOk;
  }
  return ldlt_solve(f, b, x);
}

}  // namespace haptos::fx
