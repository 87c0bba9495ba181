// Damped least squares: x = Γᵀ (Γ Γᵀ + ρ² I)⁻¹ b, the damped pseudo-inverse of seed 002 §3.6,
// for Γ of M x N (M, N up to 12): the minimiser of |Γ x - b|² + ρ² |x|², which stays bounded
// (|x| <= |b| / (2ρ)) as Γ loses rank.
//
// Γ Γᵀ + ρ² I is accumulated exactly (Accum), equilibrated to Q30 below 1 (spd.hpp),
// Cholesky-factored in place and solved in block floating point; x = Γᵀ y is one rounding per
// entry.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/fx/accum.hpp"
#include "haptos/fx/bfp.hpp"
#include "haptos/fx/cholesky.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/spd.hpp"
#include "haptos/fx/vec.hpp"

namespace haptos::fx {

namespace detail {
template <std::size_t M, std::size_t N, int kFg>
[[nodiscard]] constexpr Accum<2 * kFg> gram_entry(const Mat<M, N, Q<kFg>>& g, std::size_t i,
                                                  std::size_t j, Q<kFg> rho) noexcept {
  Accum<2 * kFg> acc;
  for (std::size_t k = 0; k < N; ++k) {
    acc.add_product(g(i, k), g(j, k));
  }
  if (i == j) {
    acc.add_product(rho, rho);
  }
  return acc;
}
}  // namespace detail

// rho is in Γ's format. Returns kNotPositiveDefinite / kNearSingular (and x = 0) only when
// Γ Γᵀ + ρ² I is numerically singular: with ρ = 0 and Γ rank-deficient, or ρ below Γ's
// resolution.
template <QFormat QOut, std::size_t M, std::size_t N, int kFg, int kFb>
constexpr SolveStatus dls_solve(const Mat<M, N, Q<kFg>>& gamma, const Vec<M, Q<kFb>>& b,
                                Q<kFg> rho, Vec<N, QOut>& x,
                                Q30 pivot_min_rel = kDefaultPivotMinRel) noexcept {
  static_assert(M <= kMaxDim && N <= kMaxDim, "dls_solve: up to kMaxDim");
  constexpr int kGramFracBits = 2 * kFg;
  x = Vec<N, QOut>{};
  // Equilibrate A = Γ Γᵀ + ρ² I = P S P as in spd.hpp, from the exact diagonal sums, which are
  // kept for S's diagonal: each Gram entry is formed once, and only the lower triangle (A is
  // symmetric).
  detail::RowExp<M> e{};
  std::array<Accum<kGramFracBits>, M> diag{};
  for (std::size_t i = 0; i < M; ++i) {
    diag[i] = detail::gram_entry(gamma, i, i, rho);
    const int bits = detail::accum_bit_width(diag[i]);
    if (bits == 0) {
      detail::raise(Status::kSingular);
      return SolveStatus::kNotPositiveDefinite;
    }
    e[i] = detail::row_exponent(bits, kGramFracBits);
  }
  Mat<M, M, Q30> s;
  for (std::size_t i = 0; i < M; ++i) {
    for (std::size_t j = 0; j <= i; ++j) {
      const int shift = kGramFracBits - detail::kSpdTopBits + e[i] + e[j];
      s(i, j) = Q30::from_raw(
          detail::round_accum(i == j ? diag[i] : detail::gram_entry(gamma, i, j, rho), shift));
    }
  }
  const SolveStatus st = detail::cholesky_in_place(s, pivot_min_rel);
  if (st != SolveStatus::kOk) {
    return st;
  }
  detail::Bfp<M> rhs;
  if (!detail::to_bfp(b, e, rhs)) {
    return SolveStatus::kOk;
  }
  // y = A⁻¹ b = P⁻¹ S⁻¹ P⁻¹ b, on one exponent.
  const detail::Bfp<M> y = detail::unscale(
      detail::backward_substitute(s, detail::forward_substitute(s, rhs)), e);
  // x_j = Σ_i Γ_ij y_i: raw Γ 2^-Fg times m_i 2^(y.exp2 - 30), to QOut's raw.
  const int out_shift = kFg + detail::kQ30Bits - y.exp2 - QOut::kFracBits;
  for (std::size_t j = 0; j < N; ++j) {
    Accum<kFg + detail::kQ30Bits> acc;
    for (std::size_t i = 0; i < M; ++i) {
      acc.add_raw(std::int64_t{gamma(i, j).raw} * y.m[i]);
    }
    x.e[j] = QOut::from_raw(detail::round_accum(acc, out_shift));
  }
  return SolveStatus::kOk;
}

}  // namespace haptos::fx
