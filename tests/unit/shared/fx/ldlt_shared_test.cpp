// fx/ldlt_shared.hpp: the factor that keeps L (the same C, exponents and reciprocals as
// ldlt.hpp, plus Lᵀ above the diagonal) and the solve through L in one fixed scale, against a
// double solve of the same quantised system and against ldlt.hpp's solve where it falls back.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include "fx_test_support.hpp"
#include "haptos/fx/ldlt.hpp"
#include "haptos/fx/ldlt_shared.hpp"
#include "spd_reference.hpp"

namespace haptos::fx {
namespace {

using testing::kSeed;
using testing::Rng;

class FxLdltSharedTest : public testing::StickyTest {};

constexpr double kQ26Lsb = 0x1p-26;
constexpr double kQ30Lsb = 0x1p-30;
constexpr double kReciprocalRel = 0x1p-32;  // m has 32 significant bits (ldlt.hpp)
// The solve's error unit: N κ(A) 2^-26 (κ(A) >= κ(S) bounds the growth through L and D⁻¹ that
// the scales leave room for; 2^-26 is the 28 bits of the largest entry less the rounding of z,
// w and y), beyond the output's own rounding. The worst case measured reaches 18 % of it.
constexpr double kSolveUnit = 0x1p-26;
constexpr double kOutHalfLsb = 0x1p-17;  // x in Q16: |x| up to 1e4 for the mass-like systems

template <std::size_t kStore, std::size_t kN>
struct System {
  testing::MatD<kN> a_d{};
  Mat<kStore, kStore, Q24> a;
  std::array<Q16, kStore> b{};
};

template <std::size_t kStore, std::size_t kN>
System<kStore, kN> quantised(Rng& rng, const testing::MatD<kN>& ad) {
  System<kStore, kN> s;
  for (std::size_t i = 0; i < kN; ++i) {
    for (std::size_t j = 0; j < kN; ++j) {
      s.a(i, j) = Q24::from_double(ad[i][j]);
      s.a_d[i][j] = s.a(i, j).to_double();
    }
    s.b[i] = Q16::from_double(testing::uniform(rng, -1.0, 1.0));
  }
  return s;
}

// The factor with L equals ldlt_factor_leading's in every stored bit below and on the diagonal,
// and its upper triangle holds L_ji = C_ji / D_i in Q26: within half an LSB of Q26 of the
// quotient of the stored entries, plus L's own rounding to Q30 before it (ldlt.hpp), the
// quotient's error (C_ji rounded to Q30, divided by D_i; L comes from the unrounded sum) and
// the reciprocal's 2^-32.
template <std::size_t kStore, std::size_t kN>
void expect_factor_with_l(const Mat<kStore, kStore, Q24>& a, double& max_l_err) {
  LdltFactor<kStore> plain;
  LdltFactor<kStore> with_l;
  const SolveStatus st = ldlt_factor_leading(a, Dim<kN>{}, plain);
  ASSERT_EQ(ldlt_factor_with_l(a, Dim<kN>{}, with_l), st);
  ASSERT_EQ(with_l.exp2, plain.exp2);
  EXPECT_FALSE(plain.l_upper);
  for (std::size_t i = 0; i < kStore; ++i) {
    ASSERT_EQ(with_l.d_inv[i].m, plain.d_inv[i].m);
    ASSERT_EQ(with_l.d_inv[i].shift, plain.d_inv[i].shift);
    for (std::size_t j = 0; j <= i; ++j) {
      ASSERT_EQ(with_l.c(i, j), plain.c(i, j)) << "C(" << i << "," << j << ")";
    }
  }
  if (st != SolveStatus::kOk || !with_l.l_upper) {
    return;
  }
  for (std::size_t i = 0; i < kN; ++i) {
    const double d = plain.c(i, i).to_double();
    for (std::size_t j = i + 1; j < kN; ++j) {
      const double l_stored = with_l.c(i, j).raw * kQ26Lsb;
      const double l_quotient = plain.c(j, i).to_double() / d;
      const double err = std::abs(l_stored - l_quotient);
      const double bound =
          kQ26Lsb / 2 + kQ30Lsb / 2 + kQ30Lsb / 2 / d + std::abs(l_quotient) * kReciprocalRel;
      ASSERT_LE(err, bound) << "L(" << j << "," << i << ")";
      max_l_err = err > max_l_err ? err : max_l_err;
    }
  }
}

TEST_F(FxLdltSharedTest, FactorWithLStoresTheSameFactorAndItsMultipliers) {
  Rng rng(kSeed + 211);
  constexpr int kTrials = 300;
  double max_l_err = 0.0;
  for (int t = 0; t < kTrials; ++t) {
    const double kappa = t % 3 == 0 ? 1e2 : (t % 3 == 1 ? 1e4 : 1e6);
    auto s6 = quantised<6, 6>(rng, testing::random_spd<6>(rng, 10.0, kappa));
    auto s3 = quantised<6, 3>(rng, testing::mass_matrix_like<3>(rng));
    if (t % 7 == 6) {  // indefinite: the same failure, and no L
      s6.a(5, 5) = Q24::from_raw(-s6.a(5, 5).raw);
    }
    expect_factor_with_l<6, 6>(s6.a, max_l_err);
    expect_factor_with_l<6, 3>(s3.a, max_l_err);
  }
  std::printf("fx measured: ldlt_factor_with_l  max |L_Q26 - C/D| %.3e\n", max_l_err);
}

// The solve through L against a double solve of the quantised system (eigenvalues down to 1e-3,
// as solve_test; x in Q16, whose range holds every solution), ||x - x*||∞ / ||x*||∞
// <= N κ(A) 2^-26 beyond the output's rounding; where the fast path does not fit (the system
// grew beyond the scale, or an L beyond Q26), the answer is ldlt_solve's, bit for bit.
template <std::size_t kStore, std::size_t kN>
void check_solve(const System<kStore, kN>& s, double& max_rel, double& max_ratio, int& fast,
                 int& fallback) {
  LdltFactor<kStore> f;
  if (ldlt_factor_with_l(s.a, Dim<kN>{}, f) != SolveStatus::kOk) {
    return;
  }
  std::array<Q16, kStore> x{};
  std::array<Q16, kStore> x_fast{};
  std::array<Q16, kStore> x_plain{};
  ASSERT_EQ(ldlt_solve_with_l(f, s.b, Dim<kN>{}, x), SolveStatus::kOk);
  ASSERT_EQ(ldlt_solve(f, s.b, x_plain), SolveStatus::kOk);
  if (!f.l_upper || !detail::ldlt_solve_with_l_fits(f, s.b, Dim<kN>{}, x_fast)) {
    ++fallback;
    ASSERT_EQ(x, x_plain);
    return;
  }
  ++fast;
  ASSERT_EQ(x, x_fast);
  testing::VecD<kN> b_d{};
  for (std::size_t i = 0; i < kN; ++i) {
    b_d[i] = s.b[i].to_double();
  }
  const testing::VecD<kN> x_ref = testing::solve_spd(s.a_d, b_d);
  const double ref_norm = testing::max_abs(x_ref);
  double err = 0.0;
  for (std::size_t i = 0; i < kN; ++i) {
    err = std::max(err, std::abs(x[i].to_double() - x_ref[i]));
  }
  for (std::size_t i = kN; i < kStore; ++i) {
    ASSERT_EQ(x[i].raw, 0);
  }
  const double rel = std::max(0.0, err - kOutHalfLsb) / ref_norm;
  const double bound = static_cast<double>(kN) * testing::condition_number(s.a_d) * kSolveUnit;
  ASSERT_LE(rel, bound) << "kappa " << testing::condition_number(s.a_d);
  max_rel = rel > max_rel ? rel : max_rel;
  max_ratio = rel / bound > max_ratio ? rel / bound : max_ratio;
}

TEST_F(FxLdltSharedTest, SolveThroughLMatchesTheDoubleSolveOrIsLdltSolve) {
  Rng rng(kSeed + 223);
  constexpr int kTrials = 300;
  const char* kNames[] = {"6x6 kappa 1e2", "6x6 kappa 1e4", "6x6 mass-like", "3x3 mass-like"};
  std::array<double, 4> max_rel{};
  std::array<double, 4> max_ratio{};
  std::array<int, 4> fast{};
  std::array<int, 4> fallback{};
  for (int t = 0; t < kTrials; ++t) {
    check_solve(quantised<6, 6>(rng, testing::random_spd<6>(rng, 10.0, 1e2)), max_rel[0],
                max_ratio[0], fast[0], fallback[0]);
    check_solve(quantised<6, 6>(rng, testing::random_spd<6>(rng, 10.0, 1e4)), max_rel[1],
                max_ratio[1], fast[1], fallback[1]);
    check_solve(quantised<6, 6>(rng, testing::mass_matrix_like<6>(rng)), max_rel[2],
                max_ratio[2], fast[2], fallback[2]);
    check_solve(quantised<6, 3>(rng, testing::mass_matrix_like<3>(rng)), max_rel[3],
                max_ratio[3], fast[3], fallback[3]);
  }
  for (std::size_t k = 0; k < max_rel.size(); ++k) {
    std::printf("fx measured: ldlt_solve_with_l %-14s max rel %.3e (%.3f of bound), fast %d, "
                "fallback %d\n",
                kNames[k], max_rel[k], max_ratio[k], fast[k], fallback[k]);
    // the mass-matrix-like systems are what the fast path is for: it must take them
    if (k >= 2) {
      EXPECT_EQ(fallback[k], 0) << kNames[k];
    }
  }
}

// An L beyond Q26 (|L_21| = 64: a pivot 2^-14 of its row's diagonal, coupled to the next row)
// leaves l_upper false, and the solve is ldlt_solve's.
TEST_F(FxLdltSharedTest, AMultiplierBeyondQ26FallsBackToLdltSolve) {
  constexpr double kD1 = 0x1p-14;
  constexpr std::array<std::array<double, 3>, 3> kL = {
      {{1.0, 0.0, 0.0}, {0.9, 1.0, 0.0}, {0.5, 64.0, 1.0}}};
  constexpr std::array<double, 3> kD = {0.5, kD1, 0.5};
  Mat<3, 3, Q24> a;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      double sum = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        sum += kL[i][k] * kD[k] * kL[j][k];
      }
      a(i, j) = Q24::from_double(sum);
    }
  }
  LdltFactor<3> f;
  ASSERT_EQ(ldlt_factor_with_l(a, Dim<3>{}, f), SolveStatus::kOk);
  EXPECT_FALSE(f.l_upper);
  const std::array<Q16, 3> b = {Q16::from_double(0.25), Q16::from_double(-0.5),
                                Q16::from_double(0.75)};
  std::array<Q20, 3> x{};
  std::array<Q20, 3> x_plain{};
  ASSERT_EQ(ldlt_solve_with_l(f, b, Dim<3>{}, x), SolveStatus::kOk);
  ASSERT_EQ(ldlt_solve(f, b, x_plain), SolveStatus::kOk);
  EXPECT_EQ(x, x_plain);
}

// A zero right-hand side gives x = 0 on the fast path; a failed factor gives x = 0 and its status.
TEST_F(FxLdltSharedTest, ZeroRightHandSideAndFailedFactor) {
  Rng rng(kSeed + 227);
  auto s = quantised<6, 6>(rng, testing::random_spd<6>(rng, 10.0, 1e2));
  LdltFactor<6> f;
  ASSERT_EQ(ldlt_factor_with_l(s.a, Dim<6>{}, f), SolveStatus::kOk);
  std::array<Q20, 6> x{};
  x.fill(Q20::from_raw(1));
  EXPECT_TRUE(detail::ldlt_solve_with_l_fits(f, std::array<Q16, 6>{}, Dim<6>{}, x));
  EXPECT_EQ(x, (std::array<Q20, 6>{}));
  s.a(2, 2) = Q24::from_raw(-s.a(2, 2).raw);
  EXPECT_EQ(ldlt_factor_with_l(s.a, Dim<6>{}, f), SolveStatus::kNotPositiveDefinite);
  EXPECT_FALSE(f.l_upper);
  x.fill(Q20::from_raw(1));
  EXPECT_EQ(ldlt_solve_with_l(f, s.b, Dim<6>{}, x), SolveStatus::kNotPositiveDefinite);
  EXPECT_EQ(x, (std::array<Q20, 6>{}));
  EXPECT_NE(static_cast<unsigned>(sticky() & Status::kSingular), 0U);
}

}  // namespace
}  // namespace haptos::fx
