// LDLᵀ factorisation of an SPD matrix up to 12x12 without square roots, and the solve A x = b.
//
// Stored as C = L D (lower triangular, C_ii = D_i) of the equilibrated S = P⁻¹ A P⁻¹ (spd.hpp), so
// A = P C D⁻¹ Cᵀ P. The unit factor L has
// entries up to sqrt(A_ii / D_j) (100 for a condition number of 1e4), which no single Q format
// holds with precision, while |C_ij| = |L_ij| D_j <= sqrt(S_ii D_j) <= 1 fits Q30 like a Cholesky
// factor. L_ij = C_ij / D_j is formed on the fly in int64 (Q30 with 33 bits of headroom) only as a
// multiplier inside the factorisation.
// Solve: C u = b (forward, dividing by D), then Cᵀ x = D u (backward), in block floating point.
//
// Each pivot is divided into once: the factorisation stores 1/D_j with 32 significant bits
// (relative error <= 2^-32, below the 2^-29 of the solve's mantissas) and every L_ij and every
// step of both substitutions multiplies by it. A 64-bit division costs tens of cycles on a PC
// and is a library call on a Cortex-M4; the multiply is one 64x64 -> 128 product on a 64-bit
// host and two 32x32 -> 64 products elsewhere, with the same result bit for bit. The
// reciprocal itself is one hardware division on a 64-bit host and a table-seeded Newton–Raphson
// without any division on a 32-bit MCU (pivot_reciprocal), again the same bits. The scaled
// matrix is formed directly in Q60 (an exact shift), the precision the factorisation sums in.
//
// A factor may cover only the leading n x n block of its N x N storage (ldlt_factor_leading):
// a 3-joint arm in 6-joint storage then costs a 3x3 factorisation and solve, not a padded 6x6.
// With the block size as a Dim<n> (a robot's joint count) every loop is unrolled and the factor
// lives in registers until it is stored: the same numbers, bit for bit, about a fifth faster for
// a 6x6 on a PC (tests/bench/firmware/robot_bench.cpp, minv_v), where the factor and the solve
// are bound by the latency of their dependent steps rather than by their arithmetic. Three more
// things cost as much as the arithmetic there (measured with perf on minv_v): clearing and copying
// the whole storage (a PC runs those as microcoded string instructions), helpers such as
// bit_width and saturate called out of line once the unrolled 6x6 exceeded the compiler's inline
// budget (HAPTOS_FX_FLATTEN), and a copy of b and x through an fx::Vec, whose element stores a
// block load cannot forward (the array overloads of ldlt_solve). Without them a 3x3 factor and
// solve take about 0.6 of the time and a 6x6 about 0.85, with the same bits.
#pragma once

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "haptos/fx/bfp.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/spd.hpp"
#include "haptos/fx/vec.hpp"

namespace haptos::fx {

namespace detail {
// 1/D for a pivot D = d 2^-30 (Q30 raw d >= 1) as m 2^-shift: m = round(2^shift / d) in
// (2^31, 2^32], shift = 31 + bit_width(d) in [32, 62]. Zero (m = 0) for a block past the factor.
struct PivotReciprocal {
  std::uint64_t m = 0;
  int shift = 0;
};

inline constexpr int kReciprocalBits = 31;  // m > 2^31: 32 significant bits

// m = round(2^shift / d) = round(2^63 / d_n) for the pivot normalised to d_n = d 2^(32 - bits) in
// [2^31, 2^32), without a division (a 64-bit one is a library call on a Cortex-M4,
// __aeabi_uldivmod, a bit-serial loop). Newton–Raphson on y = 1/x,
// x = d_n 2^-32 in [1/2, 1): y' = y + y (1 - x y) squares the relative error 1 - x y.
//   start   y0 = 1 / (midpoint of x's interval of width 2^-9, indexed by x's 8 bits after the
//           leading one), 16 bits in Q15: |1 - x y0| <= 2^-9 + 2^-16;
//   step 1  y1 in Q31 (32x16 -> 64 products): |1 - x y1| <= 2^-17.6, and y1 <= 1 / x (Newton on
//           1/x approaches from below after one step, floor rounding keeps it there);
//   step 2  y2 in Q31 (32x32 -> 64 products, the error word's low 14 bits dropped): within 1.1 of
//           2^63 / d_n, from below;
//   then    the remainder r = 2^63 - m d_n (exact in uint64) corrects m upward until
//           2 r < d_n, i.e. m = round(2^63 / d_n) (no tie exists: 2^64 / d_n is never odd).
// The result equals the division's bit for bit: ldlt_test checks every seed interval's ends and
// random pivots of each width, and all 2^31 - 1 pivots were compared once (no difference).
inline constexpr int kReciprocalTableBits = 8;
inline constexpr std::size_t kReciprocalTableSize = std::size_t{1} << kReciprocalTableBits;
inline constexpr int kReciprocalSeedFracBits = 15;  // y0 in Q15: (1, 2) needs 16 bits

[[nodiscard]] consteval std::array<std::uint16_t, kReciprocalTableSize> reciprocal_seeds() {
  // Interval k is x in [1/2 + k 2^-9, 1/2 + (k + 1) 2^-9): midpoint (2^9 + 2 k + 1) 2^-10, and
  // y0 = 2^15 / midpoint = 2^25 / (2^9 + 2 k + 1), rounded.
  constexpr int kMidpointFracBits = kReciprocalTableBits + 2;
  constexpr std::uint64_t kNumerator = std::uint64_t{1}
                                       << (kReciprocalSeedFracBits + kMidpointFracBits);
  std::array<std::uint16_t, kReciprocalTableSize> seeds{};
  for (std::size_t k = 0; k < kReciprocalTableSize; ++k) {
    const std::uint64_t midpoint = (kReciprocalTableSize * 2U) + 2U * k + 1U;
    seeds[k] = static_cast<std::uint16_t>(div_round_mag(kNumerator, midpoint));
  }
  return seeds;
}
inline constexpr std::array<std::uint16_t, kReciprocalTableSize> kReciprocalSeeds =
    reciprocal_seeds();

[[nodiscard]] HAPTOS_FX_INLINE constexpr std::uint64_t reciprocal_q63(std::uint32_t d_n) noexcept {
  constexpr int kWordBits = 32;
  constexpr int kIndexShift = kWordBits - 1 - kReciprocalTableBits;
  constexpr int kStep1Bits = kWordBits + kReciprocalSeedFracBits;  // x y0 in Q47
  constexpr int kStep1Shift = kStep1Bits + kReciprocalSeedFracBits - kReciprocalBits;
  constexpr int kStep2Bits = kWordBits + kReciprocalBits;  // x y1 in Q63
  constexpr int kErrorDrop = 14;  // e2 < 2^45.4: e2 >> 14 < 2^32, so y1 (e2 >> 14) < 2^64
  constexpr int kStep2Shift = kStep2Bits - kErrorDrop;
  const std::uint64_t x = d_n;
  const std::uint64_t y0 = kReciprocalSeeds[(d_n >> kIndexShift) & (kReciprocalTableSize - 1U)];
  // Step 1: e1 = 2^47 - x y0, |e1| < 2^38.2; y0 e1 < 2^54.2 (signed: y0 may lie above 1/x).
  const auto e1 = static_cast<std::int64_t>((std::uint64_t{1} << kStep1Bits) - x * y0);
  const std::uint64_t y1 =
      (y0 << (kReciprocalBits - kReciprocalSeedFracBits)) +
      static_cast<std::uint64_t>((static_cast<std::int64_t>(y0) * e1) >> kStep1Shift);
  // Step 2: y1 <= 2^63 / x, so e2 = 2^63 - x y1 >= 0 (x y1 <= 2^63 fits a uint64).
  const std::uint64_t e2 = (std::uint64_t{1} << kStep2Bits) - x * y1;
  std::uint64_t m = y1 + ((y1 * (e2 >> kErrorDrop)) >> kStep2Shift);
  // Correction: m <= 2^63 / x, so r = 2^63 - m x lies in [0, 1.1 x); each step moves m up by
  // one while 2 r >= x (r may then turn negative, hence signed).
  auto r = static_cast<std::int64_t>((std::uint64_t{1} << kStep2Bits) - m * x);
  constexpr int kCorrections = 2;
  for (int step = 0; step < kCorrections; ++step) {
    const bool up = 2 * r >= static_cast<std::int64_t>(x);
    m += up ? 1U : 0U;
    r -= up ? static_cast<std::int64_t>(x) : 0;
  }
  return m;
}

// The reciprocal of a pivot d_raw >= 1 by the Newton–Raphson above (the MCU's form)...
[[nodiscard]] constexpr PivotReciprocal pivot_reciprocal_newton(std::int32_t d_raw) noexcept {
  constexpr int kWordBits = 32;
  const auto d = static_cast<std::uint32_t>(d_raw);
  const int bits = static_cast<int>(std::bit_width(d));
  return PivotReciprocal{reciprocal_q63(d << (kWordBits - bits)), kReciprocalBits + bits};
}

// ...and by a division, the same m. A 64-bit host divides in hardware faster than the Newton
// chain runs (robot_bench minv_v on the development PC, an AMD Zen 5, min of 10 interleaved
// repetitions: with the Newton form the factor and solve took 1.16x as long for the PHANToM's
// 3x3 and 1.12x / 1.14x for the PUMA's / UR5e's 6x6, while KDL took the same), so the host keeps
// the division; the 128-bit integer type marks the 64-bit targets here, as in mul_reciprocal.
[[nodiscard]] constexpr PivotReciprocal pivot_reciprocal_divide(std::int32_t d_raw) noexcept {
  const auto d = static_cast<std::uint64_t>(d_raw);
  const int shift = kReciprocalBits + static_cast<int>(std::bit_width(d));
  return PivotReciprocal{div_round_mag(std::uint64_t{1} << shift, d), shift};
}

[[nodiscard]] constexpr PivotReciprocal pivot_reciprocal(std::int32_t d_raw) noexcept {
#if defined(__SIZEOF_INT128__)
  return pivot_reciprocal_divide(d_raw);
#else
  return pivot_reciprocal_newton(d_raw);
#endif
}

// round(x / D) for x != INT64_MIN, ties away from zero: round(|x| m 2^-shift) with the sign of x.
// Portable form: |x| m (up to 95 bits) is split at bit 31, and high = floor(|x| m 2^-31) < 2^64
// holds all the rounding needs, since the half added, 2^(shift-1), is a multiple of 2^31
// (shift >= 32); floor((h + 2^(k-1)) / 2^k) = (floor(h / 2^(k-1)) + 1) / 2 never carries out.
[[nodiscard]] constexpr std::int64_t mul_reciprocal_split(std::int64_t x,
                                                          PivotReciprocal r) noexcept {
  constexpr int kSplit = 31;
  constexpr std::uint64_t kLowMask = (std::uint64_t{1} << kSplit) - 1U;
  const std::uint64_t mag = magnitude(x);  // < 2^63: (mag >> 31) m < 2^64, (mag & mask) m < 2^63
  const std::uint64_t high = (mag >> kSplit) * r.m + (((mag & kLowMask) * r.m) >> kSplit);
  const int down = r.shift - kSplit;  // >= 1
  const std::uint64_t q = ((high >> (down - 1)) + 1U) >> 1U;
  return x < 0 ? -static_cast<std::int64_t>(q) : static_cast<std::int64_t>(q);
}

// The same value: on 64-bit hosts one 64x64 -> 128 multiply, floor((x m + 2^(shift-1) - [x < 0])
// / 2^shift), which is the same rounding rule (ldlt_test checks the two agree bit for bit).
[[nodiscard]] constexpr std::int64_t mul_reciprocal(std::int64_t x, PivotReciprocal r) noexcept {
#if defined(__SIZEOF_INT128__)
  __extension__ using Int128 = __int128;
  constexpr int kSignShift = 63;
  constexpr int kWordBits = 64;
  const Int128 p = Int128{x} * static_cast<std::int64_t>(r.m) +
                   ((std::int64_t{1} << (r.shift - 1)) + (x >> kSignShift));
  // p >> shift from its two words (shift in [32, 62]): the quotient fits an int64 (|q| <= |x|,
  // d >= 1), so the bits above the low word are copies of its sign.
  const auto low = static_cast<std::uint64_t>(p);
  const auto high = static_cast<std::uint64_t>(p >> kWordBits);
  return static_cast<std::int64_t>((high << (kWordBits - r.shift)) | (low >> r.shift));
#else
  return mul_reciprocal_split(x, r);
#endif
}

// a - l c in wrapping two's complement. For an SPD input no term or sum leaves int64 (|L_ik C_jk|
// <= 1 in Q60); an indefinite one that passes the scaling test can make them wrap before a pivot
// fails, and that must stay defined behaviour (the same bits as the plain expression otherwise).
[[nodiscard]] HAPTOS_FX_INLINE constexpr std::int64_t sub_product(std::int64_t a, std::int64_t l,
                                                                  std::int32_t c) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) -
                                   static_cast<std::uint64_t>(l) * static_cast<std::uint64_t>(c));
}

// round(x 2^-30), ties away from zero, for |x| < 2^62 (every sum of the factorisation).
[[nodiscard]] constexpr std::int64_t round_q60_to_q30(std::int64_t x) noexcept {
  constexpr int kSignShift = 63;
  constexpr std::int64_t kHalf = std::int64_t{1} << (kQ30Bits - 1);
  // (wrapping, as sub_product: only a sum of an indefinite input comes near 2^63)
  const std::uint64_t up = static_cast<std::uint64_t>(x) + static_cast<std::uint64_t>(kHalf) +
                           static_cast<std::uint64_t>(x >> kSignShift);
  return static_cast<std::int64_t>(up) >> kQ30Bits;
}
}  // namespace detail

template <std::size_t N>
struct LdltFactor {
  // C = L D, lower triangle; D_i = c(i, i). Upper triangle zero, or L_ji as raw Q26 in c(i, j)
  // for i < j when factored with the multipliers (fx/ldlt_shared.hpp: ldlt_factor_with_l).
  Mat<N, N, Q30> c;
  std::array<int, N> exp2{};  // A = P C D⁻¹ Cᵀ P with P = diag(2^exp2_i) (spd.hpp)
  std::array<detail::PivotReciprocal, N> d_inv{};  // 1 / D_i
  std::size_t n = N;  // the factored leading block; c, exp2 and d_inv are zero past it
  SolveStatus status = SolveStatus::kNotPositiveDefinite;  // kOk once factored
  bool l_upper = false;  // the upper triangle holds Lᵀ, every entry below 32 (ldlt_factor_with_l)
};

namespace detail {
// The row length of the factorisation's local arrays: the block's for a Dim<k> (a 3-joint arm
// in 6-joint storage keeps 3x3 arrays, all in registers), the storage's for a run-time count.
template <std::size_t N, typename Count>
inline constexpr std::size_t kBlockStorage = N;
template <std::size_t N, std::size_t kN>
inline constexpr std::size_t kBlockStorage<N, Dim<kN>> = kN;

// Equilibrates and factors the leading n x n block of `a` (lower triangle read) into f, which
// comes in zeroed; a failure raises kSingular and returns why. The scaled
// S_ij = A_ij 2^(30 - F - e_i - e_j) (spd.hpp) is formed directly in Q60, where the shift is never
// negative (e_i + e_j <= 32 - F for int32 diagonals) and therefore exact.
// n is a std::size_t or a Dim<k> (bfp.hpp: for_each_index): the same arithmetic either way. The
// factor is built in local arrays (registers for a Dim) and stored once at the end.
// With kWithL (fx/ldlt_shared.hpp) the multipliers L_ji are also stored above the diagonal in
// Q26 (kLUpperFracBits) and f.l_upper says whether all fit an int32; C, exp2 and d_inv are the
// same bits either way.
inline constexpr int kLUpperFracBits = 26;  // |L| < 32
inline constexpr int kLUpperBits = 31;      // |L_ji raw| < 2^31

template <std::size_t N, int kF, typename Count, bool kWithL = false>
[[nodiscard]] HAPTOS_FX_FLATTEN constexpr SolveStatus ldlt_scaled(const Mat<N, N, Q<kF>>& a,
                                                                  Count n, LdltFactor<N>& f,
                                                                  Q30 pivot_min_rel) noexcept {
  constexpr int kQ60Shift = kQ30Bits + kSpdTopBits - kF;  // S_ij in Q60: A_ij << (this - e_i - e_j)
  constexpr int kOverTwoBits = 2 * kQ30Bits + 2;          // |S_ij| >= 2^61 in Q60: S_ij >= 2
  constexpr std::size_t B = kBlockStorage<N, Count>;      // the local arrays' row length
  std::array<int, B> exp2{};
  const bool diagonal_positive = for_each_index_while(n, [&](auto i) HAPTOS_FX_INLINE {
    if (a(i, i).raw <= 0) {
      return false;
    }
    exp2[i] =
        row_exponent(static_cast<int>(std::bit_width(static_cast<std::uint32_t>(a(i, i).raw))), kF);
    return true;
  });
  if (!diagonal_positive) {
    raise(Status::kSingular);
    return SolveStatus::kNotPositiveDefinite;
  }
  std::array<std::int64_t, B * B> s60{};  // S, lower triangle, row-major
  std::int32_t top = 0;                   // max S_ii in Q30 (the pivot floor)
  // The shift lies in [28, 60] for any int32 diagonal (e_i in [-F/2, (32 - F)/2]), so every
  // entry is shifted, zero or not, and one test after the loop finds any |S_ij| >= 2 (a zero
  // entry, which may come with a large shift, counts no bits).
  int widest = 0;  // max over nonzero entries of bit_width(|A_ij|) + shift
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    for_each_index(count_through(i), [&](auto j) HAPTOS_FX_INLINE {
      const int shift = kQ60Shift - exp2[i] - exp2[j];
      const int bits = static_cast<int>(std::bit_width(magnitude(a(i, j).raw)));
      const int width = bits == 0 ? 0 : bits + shift;
      widest = width > widest ? width : widest;
      s60[i * B + j] =
          static_cast<std::int64_t>(static_cast<std::uint64_t>(std::int64_t{a(i, j).raw}) << shift);
    });
    const auto s_ii = static_cast<std::int32_t>(round_q60_to_q30(s60[i * B + i]));
    top = s_ii > top ? s_ii : top;
  });
  if (widest >= kOverTwoBits) {
    raise(Status::kSingular);
    return SolveStatus::kNotPositiveDefinite;
  }
  const std::int64_t floor_q60 = std::int64_t{top} * pivot_min_rel.raw;
  std::array<std::int32_t, B * B> c{};  // C = L D, lower triangle, row-major
  std::array<PivotReciprocal, B> d_inv{};
  std::array<std::int64_t, kWithL ? B * B : 1> l{};  // L in Q30, lower triangle (kWithL)
  SolveStatus st = SolveStatus::kOk;
  const bool factored = for_each_index_while(n, [&](auto i) HAPTOS_FX_INLINE {
    std::array<std::int64_t, B> l_row{};  // L_ik = C_ik / D_k, Q30 in int64
    // S_ij - Σ L_ik C_jk in Q60 for j < i (C_ij, L_ij), then for j = i (the pivot);
    // |L_ik C_jk| = |L_ik L_jk| D_k <= sqrt(S_ii S_jj) <= 1.
    for_each_index(i, [&](auto j) HAPTOS_FX_INLINE {
      std::int64_t acc = s60[i * B + j];
      for_each_index(
          j, [&](auto k) HAPTOS_FX_INLINE { acc = sub_product(acc, l_row[k], c[j * B + k]); });
      l_row[j] = mul_reciprocal(acc, d_inv[j]);
      c[i * B + j] = saturate(round_q60_to_q30(acc));
    });
    if constexpr (kWithL) {
      for_each_index(i, [&](auto j) HAPTOS_FX_INLINE { l[i * B + j] = l_row[j]; });
    }
    std::int64_t pivot_q60 = s60[i * B + i];
    for_each_index(i, [&](auto k) HAPTOS_FX_INLINE {
      pivot_q60 = sub_product(pivot_q60, l_row[k], c[i * B + k]);
    });
    st = check_pivot(pivot_q60, floor_q60);
    const std::int32_t d_raw = saturate(round_q60_to_q30(pivot_q60));
    if (st == SolveStatus::kOk && d_raw == 0) {
      // A threshold pivot_min_rel <= 2^-30 let through a pivot below 1/2 LSB of Q30: it has no
      // reciprocal, and the solve would divide by zero.
      raise(Status::kSingular);
      st = SolveStatus::kNearSingular;
    }
    if (st != SolveStatus::kOk) {
      return false;
    }
    c[i * B + i] = d_raw;
    d_inv[i] = pivot_reciprocal(d_raw);
    return true;
  });
  if (!factored) {
    return st;
  }
  // Every entry of the storage once, element by element (the local arrays are zero past the
  // block and above the diagonal): no bulk clear or copy first, which a PC runs as microcoded
  // string instructions that cost more than a 3x3 factorisation.
  std::uint64_t l_bits = 0;
  for_each_index(Dim<N>{}, [&](auto i) HAPTOS_FX_INLINE {
    constexpr bool kRowInBlock = decltype(i)::value < B;
    for_each_index(Dim<N>{}, [&](auto j) HAPTOS_FX_INLINE {
      constexpr bool kUpper = decltype(j)::value > decltype(i)::value;
      if constexpr (kWithL && kUpper && kRowInBlock && decltype(j)::value < B) {
        // L_ji (j > i: zero past a run-time block, whose rows past n are zero)
        const std::int64_t l26 = round_shift(l[j * B + i], kQ30Bits - kLUpperFracBits);
        l_bits |= magnitude(l26);
        f.c(i, j) = Q30::from_raw(static_cast<std::int32_t>(l26));
      } else if constexpr (kRowInBlock && decltype(j)::value < B) {
        f.c(i, j) = Q30::from_raw(c[i * B + j]);
      } else {
        f.c(i, j) = Q30{};
      }
    });
    if constexpr (kRowInBlock) {
      f.exp2[i] = exp2[i];
      f.d_inv[i] = d_inv[i];
    } else {
      f.exp2[i] = 0;
      f.d_inv[i] = PivotReciprocal{};
    }
  });
  f.l_upper = kWithL && static_cast<int>(std::bit_width(l_bits)) <= kLUpperBits;
  return SolveStatus::kOk;
}

template <std::size_t N, int kF, typename Count, bool kWithL = false>
constexpr SolveStatus ldlt_factor_count(const Mat<N, N, Q<kF>>& a, Count n, LdltFactor<N>& f,
                                        Q30 pivot_min_rel) noexcept {
  static_assert(N <= kMaxDim, "ldlt_factor: up to kMaxDim");
  f.n = n;
  f.l_upper = false;
  f.status = detail::ldlt_scaled<N, kF, Count, kWithL>(a, n, f, pivot_min_rel);  // stores all of f when it succeeds
  if (f.status != SolveStatus::kOk) {
    f.c = Mat<N, N, Q30>{};
    f.exp2 = std::array<int, N>{};
    f.d_inv = std::array<detail::PivotReciprocal, N>{};
  }
  return f.status;
}

template <QFormat QOut, std::size_t N, int kF, typename Count>
HAPTOS_FX_FLATTEN constexpr SolveStatus ldlt_solve_count(const LdltFactor<N>& f,
                                                         const std::array<Q<kF>, N>& b, Count n,
                                                         std::array<QOut, N>& x) noexcept {
  Bfp<N> rhs;
  if (f.status != SolveStatus::kOk || !to_bfp(b, f.exp2, rhs, n)) {
    x = std::array<QOut, N>{};
    return f.status;
  }
  const auto divide = [&f](std::int64_t acc, std::size_t i)
                          HAPTOS_FX_INLINE { return mul_reciprocal(acc, f.d_inv[i]); };
  Bfp<N> du = forward_substitute(f.c, rhs, n, divide);
  for_each_index(n, [&](auto i) HAPTOS_FX_INLINE {
    du.m[i] =
        static_cast<std::int32_t>(round_shift(std::int64_t{f.c(i, i).raw} * du.m[i], kQ30Bits));
  });
  from_bfp_to(backward_substitute(f.c, du, n, divide), f.exp2, n, x);
  return SolveStatus::kOk;
}
}  // namespace detail

// Factors the leading n x n block of the SPD matrix a (any Q format; n <= N, the lower triangle is
// read, nothing past n). On failure f.c is zero, f.status says why (kNotPositiveDefinite: a
// diagonal entry <= 0, an off-diagonal one that scales to 2 or more, or a pivot <= 0;
// kNearSingular: a pivot below pivot_min_rel times the largest scaled diagonal entry) and
// kSingular is raised.
template <std::size_t N, int kF>
constexpr SolveStatus ldlt_factor_leading(const Mat<N, N, Q<kF>>& a, std::size_t n,
                                          LdltFactor<N>& f,
                                          Q30 pivot_min_rel = kDefaultPivotMinRel) noexcept {
  return detail::ldlt_factor_count(a, n < N ? n : N, f, pivot_min_rel);
}

// The same for a block size fixed at compile time (a robot's joint count): the same factor.
template <std::size_t N, int kF, std::size_t kN>
constexpr SolveStatus ldlt_factor_leading(const Mat<N, N, Q<kF>>& a, Dim<kN> n, LdltFactor<N>& f,
                                          Q30 pivot_min_rel = kDefaultPivotMinRel) noexcept {
  static_assert(kN <= N, "ldlt_factor_leading: the block must fit the storage");
  return detail::ldlt_factor_count(a, n, f, pivot_min_rel);
}

// Factors the whole SPD matrix a.
template <std::size_t N, int kF>
constexpr SolveStatus ldlt_factor(const Mat<N, N, Q<kF>>& a, LdltFactor<N>& f,
                                  Q30 pivot_min_rel = kDefaultPivotMinRel) noexcept {
  return ldlt_factor_leading(a, Dim<N>{}, f, pivot_min_rel);
}

// x = A⁻¹ b in the format QOut (saturating) for the block the factor covers: entries of b past
// f.n are not read, those of x are zero. A failed factor gives x = 0 and returns its status.
template <QFormat QOut, std::size_t N, int kF>
constexpr SolveStatus ldlt_solve(const LdltFactor<N>& f, const std::array<Q<kF>, N>& b,
                                 std::array<QOut, N>& x) noexcept {
  return detail::ldlt_solve_count(f, b, f.n < N ? f.n : N, x);
}
template <QFormat QOut, std::size_t N, int kF>
constexpr SolveStatus ldlt_solve(const LdltFactor<N>& f, const Vec<N, Q<kF>>& b,
                                 Vec<N, QOut>& x) noexcept {
  return ldlt_solve(f, b.e, x.e);
}

// The same with the block size of the factor known at compile time (the same x, bit for bit);
// a factor of another size is solved as by the run-time form.
// (On plain arrays, b and x in the same storage size as the factor: a robot's JointArray.)
template <QFormat QOut, std::size_t N, int kF, std::size_t kN>
constexpr SolveStatus ldlt_solve(const LdltFactor<N>& f, const std::array<Q<kF>, N>& b, Dim<kN> n,
                                 std::array<QOut, N>& x) noexcept {
  static_assert(kN <= N, "ldlt_solve: the block must fit the storage");
  if (f.n != kN) {
    return ldlt_solve(f, b, x);
  }
  return detail::ldlt_solve_count(f, b, n, x);
}
template <QFormat QOut, std::size_t N, int kF, std::size_t kN>
constexpr SolveStatus ldlt_solve(const LdltFactor<N>& f, const Vec<N, Q<kF>>& b, Dim<kN> n,
                                 Vec<N, QOut>& x) noexcept {
  return ldlt_solve(f, b.e, n, x.e);
}

}  // namespace haptos::fx
