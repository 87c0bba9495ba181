// The LDLᵀ pieces solve_test.cpp does not see on its own (ldlt.hpp): the pivot reciprocals that
// replace the divisions, the factor of a leading block, the compile-time block sizes, and the
// thresholds at the edge.
//
// Bounds: a reciprocal m = round(2^shift / d) with m > 2^31 is within 2^-32 relative of 1/d, so
// round(x m 2^-shift) is within 1/2 + |x / d| 2^-32 of x / d (one rounding plus the reciprocal's
// error); the 64-bit-host product and the portable split must agree bit for bit, because the
// MCU image runs the split and the self-test compares its results with the host's exactly.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "fx_test_support.hpp"
#include "haptos/fx/ldlt.hpp"
#include "spd_reference.hpp"

namespace haptos::fx {
namespace {

using testing::Int128;
using testing::kSamples;
using testing::kSeed;
using testing::Rng;

class FxLdltTest : public testing::StickyTest {};

constexpr double kReciprocalRel = 0x1p-32;  // m has 32 significant bits

// x drawn over every magnitude an LDLᵀ sum takes (up to 2^62), and the int64 extremes.
std::int64_t draw_sum(Rng& rng) {
  constexpr int kKinds = 4;
  constexpr unsigned kMaxBits = 63;
  switch (rng() % kKinds) {
    case 0:
      return std::numeric_limits<std::int64_t>::max() - static_cast<std::int64_t>(rng() % 1024U);
    case 1:
      return std::numeric_limits<std::int64_t>::min() + 1 +
             static_cast<std::int64_t>(rng() % 1024U);
    default: {
      const unsigned bits = static_cast<unsigned>(rng() % kMaxBits);
      const auto mag = bits == 0 ? 0 : static_cast<std::int64_t>(rng() >> (kMaxBits - bits + 1U));
      return rng() % 2 == 0 ? mag : -mag;
    }
  }
}

// Every pivot width (1 to 31 bits): the host product equals the split, and both are within the
// bound of the exact quotient.
TEST_F(FxLdltTest, ReciprocalMultiplyMatchesThePortableSplitAndTheQuotient) {
  Rng rng(kSeed + 95);
  double worst_lsb = 0;
  for (int t = 0; t < kSamples; ++t) {
    const unsigned bits = 1U + static_cast<unsigned>(rng() % 31U);
    const auto d = static_cast<std::int32_t>((std::uint64_t{1} << (bits - 1U)) |
                                             (rng() & ((std::uint64_t{1} << (bits - 1U)) - 1U)));
    const detail::PivotReciprocal r = detail::pivot_reciprocal(d);
    ASSERT_GT(r.m, std::uint64_t{1} << 31) << "d " << d;
    ASSERT_LE(r.m, std::uint64_t{1} << 32) << "d " << d;
    const std::int64_t x = draw_sum(rng);
    const std::int64_t got = detail::mul_reciprocal(x, r);
    ASSERT_EQ(got, detail::mul_reciprocal_split(x, r)) << "x " << x << " d " << d;
    const Int128 q_floor = Int128{x} / d;  // toward zero
    const double exact = static_cast<double>(q_floor) +
                         static_cast<double>(Int128{x} - q_floor * d) / static_cast<double>(d);
    const double err = std::fabs(static_cast<double>(got) - exact);
    const double bound = 0.5 + std::fabs(exact) * kReciprocalRel;
    ASSERT_LE(err, bound * (1 + 1e-12)) << "x " << x << " d " << d;
    worst_lsb = std::max(worst_lsb, err / bound);
  }
  std::printf("fx measured: ldlt reciprocal multiply               max error %.3f of its bound\n",
              worst_lsb);
}

// The MCU's division-free reciprocal (Newton–Raphson from a table, ldlt.hpp) equals the host's
// division bit for bit (tolerance zero: the self-test compares the MCU's solutions with the host's
// exactly): at both ends of every seed interval and next to them, at every power of two and its
// neighbours, at the largest pivot, and at random pivots of every width. (All 2^31 - 1 pivots
// were compared once, offline: no mismatch.)
TEST_F(FxLdltTest, NewtonReciprocalEqualsTheDivision) {
  constexpr int kPivotBits = 31;
  constexpr std::uint64_t kPivotMax = (std::uint64_t{1} << kPivotBits) - 1U;
  std::vector<std::uint64_t> pivots;
  // Seed interval k of the normalised pivot: [2^31 + k 2^23, 2^31 + (k + 1) 2^23), and the same
  // intervals at every width that resolves them (a pivot of b bits normalises by a left shift of
  // 32 - b).
  constexpr int kWordBits = 32;
  constexpr int kIndexShift = kWordBits - 1 - detail::kReciprocalTableBits;
  for (int bits = kWordBits - kIndexShift; bits <= kPivotBits; ++bits) {
    const int down = kWordBits - bits;
    for (std::uint64_t k = 0; k <= detail::kReciprocalTableSize; ++k) {
      const std::uint64_t edge = ((std::uint64_t{1} << kPivotBits) + (k << kIndexShift)) >> down;
      for (const std::uint64_t d : {edge - 1U, edge, edge + 1U}) {
        pivots.push_back(d);
      }
    }
  }
  for (int bits = 0; bits <= kPivotBits; ++bits) {
    const std::uint64_t p = std::uint64_t{1} << bits;
    for (const std::uint64_t d : {p - 1U, p, p + 1U}) {
      pivots.push_back(d);
    }
  }
  Rng rng(kSeed + 98);
  for (int t = 0; t < kSamples; ++t) {
    const unsigned bits = 1U + static_cast<unsigned>(rng() % kPivotBits);
    pivots.push_back((std::uint64_t{1} << (bits - 1U)) |
                     (rng() & ((std::uint64_t{1} << (bits - 1U)) - 1U)));
  }
  std::size_t checked = 0;
  for (const std::uint64_t d : pivots) {
    if (d == 0 || d > kPivotMax) {
      continue;
    }
    const auto d_raw = static_cast<std::int32_t>(d);
    const detail::PivotReciprocal newton = detail::pivot_reciprocal_newton(d_raw);
    const detail::PivotReciprocal divide = detail::pivot_reciprocal_divide(d_raw);
    ASSERT_EQ(newton.m, divide.m) << "d " << d;
    ASSERT_EQ(newton.shift, divide.shift) << "d " << d;
    ++checked;
  }
  std::printf("fx measured: ldlt Newton reciprocal                 %zu pivots, 0 differ\n",
              checked);
}

// Negation symmetry (ties away from zero) and exact quotients.
TEST_F(FxLdltTest, ReciprocalMultiplyRoundsLikeFx) {
  const detail::PivotReciprocal three = detail::pivot_reciprocal(3);
  EXPECT_EQ(detail::mul_reciprocal(9, three), 3);
  EXPECT_EQ(detail::mul_reciprocal(-9, three), -3);
  const detail::PivotReciprocal two = detail::pivot_reciprocal(2);
  EXPECT_EQ(detail::mul_reciprocal(5, two), 3) << "2.5 rounds away from zero";
  EXPECT_EQ(detail::mul_reciprocal(-5, two), -3);
  EXPECT_EQ(detail::mul_reciprocal_split(-5, two), -3);
  const detail::PivotReciprocal one = detail::pivot_reciprocal(1);
  constexpr std::int64_t kBig = std::numeric_limits<std::int64_t>::max();
  EXPECT_EQ(detail::mul_reciprocal(kBig, one), kBig);
  EXPECT_EQ(detail::mul_reciprocal(-kBig, one), -kBig);
}

// A 3x3 system in the leading block of 6x6 storage: the same bits as a 3x3 factor, whatever the
// rest of the storage and of b hold; x is zero past the block.
TEST_F(FxLdltTest, LeadingBlockFactorIsTheSmallFactor) {
  Rng rng(kSeed + 96);
  constexpr std::size_t kSmall = 3;
  constexpr std::size_t kBig = 6;
  for (int t = 0; t < 200; ++t) {
    const testing::MatD<kSmall> ad = testing::random_spd<kSmall>(rng, 10.0, 1e3);
    Mat<kSmall, kSmall, Q24> a3;
    Mat<kBig, kBig, Q24> a6;
    for (auto& e : a6.e) {
      e = Q24::from_raw(static_cast<std::int32_t>(rng()));  // garbage past the block
    }
    Vec<kSmall, Q16> b3;
    Vec<kBig, Q16> b6;
    for (auto& e : b6.e) {
      e = Q16::from_raw(static_cast<std::int32_t>(rng()));
    }
    for (std::size_t i = 0; i < kSmall; ++i) {
      for (std::size_t j = 0; j < kSmall; ++j) {
        a3(i, j) = a6(i, j) = Q24::from_double(ad[i][j]);
      }
      b3[i] = b6[i] = Q16::from_double(testing::uniform(rng, -1.0, 1.0));
    }
    LdltFactor<kSmall> f3;
    LdltFactor<kBig> f6;
    ASSERT_EQ(ldlt_factor(a3, f3), SolveStatus::kOk);
    ASSERT_EQ(ldlt_factor_leading(a6, kSmall, f6), SolveStatus::kOk);
    Vec<kSmall, Q20> x3;
    Vec<kBig, Q20> x6;
    ASSERT_EQ(ldlt_solve(f3, b3, x3), SolveStatus::kOk);
    ASSERT_EQ(ldlt_solve(f6, b6, x6), SolveStatus::kOk);
    for (std::size_t i = 0; i < kSmall; ++i) {
      ASSERT_EQ(x6[i], x3[i]) << "trial " << t << " entry " << i;
    }
    for (std::size_t i = kSmall; i < kBig; ++i) {
      ASSERT_EQ(x6[i], Q20::zero()) << "trial " << t << " entry " << i;
    }
  }
  EXPECT_EQ(sticky(), Status::kNone);
}

// The factor writes every entry of its storage (ldlt.hpp stores it once instead of clearing it
// first): a 3x3 block factored into storage that held a 6x6 factor, by the run-time and the
// compile-time block size, equals a factor into fresh storage bit for bit (tolerance zero), zero
// past the block; the solve on plain arrays, in place (x in b's storage), gives the Vec solution.
TEST_F(FxLdltTest, AFactorOverwritesAllOfAStaleStorageAndArraysSolveInPlace) {
  Rng rng(kSeed + 99);
  constexpr std::size_t kSmall = 3;
  constexpr std::size_t kBig = 6;
  for (int t = 0; t < 100; ++t) {
    const testing::MatD<kBig> big = testing::random_spd<kBig>(rng, 10.0, 1e3);
    const testing::MatD<kSmall> small = testing::random_spd<kSmall>(rng, 10.0, 1e3);
    Mat<kBig, kBig, Q24> a_big;
    Mat<kBig, kBig, Q24> a_small;
    for (std::size_t i = 0; i < kBig; ++i) {
      for (std::size_t j = 0; j < kBig; ++j) {
        a_big(i, j) = Q24::from_double(big[i][j]);
        a_small(i, j) = i < kSmall && j < kSmall ? Q24::from_double(small[i][j])
                                                 : Q24::from_raw(static_cast<std::int32_t>(rng()));
      }
    }
    LdltFactor<kBig> fresh;
    ASSERT_EQ(ldlt_factor_leading(a_small, kSmall, fresh), SolveStatus::kOk);
    LdltFactor<kBig> stale_run;
    LdltFactor<kBig> stale_dim;
    ASSERT_EQ(ldlt_factor(a_big, stale_run), SolveStatus::kOk);
    ASSERT_EQ(ldlt_factor(a_big, stale_dim), SolveStatus::kOk);
    ASSERT_EQ(ldlt_factor_leading(a_small, kSmall, stale_run), SolveStatus::kOk);
    ASSERT_EQ(ldlt_factor_leading(a_small, Dim<kSmall>{}, stale_dim), SolveStatus::kOk);
    for (const LdltFactor<kBig>* f : {&stale_run, &stale_dim}) {
      ASSERT_EQ(f->n, kSmall);
      ASSERT_EQ(f->exp2, fresh.exp2) << "trial " << t;
      for (std::size_t i = 0; i < kBig; ++i) {
        ASSERT_EQ(f->d_inv[i].m, fresh.d_inv[i].m) << "trial " << t << " pivot " << i;
        ASSERT_EQ(f->d_inv[i].shift, fresh.d_inv[i].shift) << "trial " << t << " pivot " << i;
        for (std::size_t j = 0; j < kBig; ++j) {
          ASSERT_EQ(f->c(i, j), fresh.c(i, j)) << "trial " << t << " C(" << i << "," << j << ")";
          if (i >= kSmall || j > i) {
            ASSERT_EQ(f->c(i, j), Q30::zero()) << "trial " << t << " C(" << i << "," << j << ")";
          }
        }
      }
    }
    Vec<kBig, Q16> b;
    for (std::size_t i = 0; i < kBig; ++i) {
      b[i] = Q16::from_double(testing::uniform(rng, -1.0, 1.0));
    }
    Vec<kBig, Q16> x_vec;
    ASSERT_EQ(ldlt_solve(fresh, b, x_vec), SolveStatus::kOk);
    std::array<Q16, kBig> in_place_run = b.e;
    std::array<Q16, kBig> in_place_dim = b.e;
    ASSERT_EQ(ldlt_solve(fresh, in_place_run, in_place_run), SolveStatus::kOk);
    ASSERT_EQ(ldlt_solve(fresh, in_place_dim, Dim<kSmall>{}, in_place_dim), SolveStatus::kOk);
    EXPECT_EQ(in_place_run, x_vec.e) << "trial " << t;
    EXPECT_EQ(in_place_dim, x_vec.e) << "trial " << t;
    EXPECT_NE(x_vec, (Vec<kBig, Q16>{})) << "trial " << t;
  }
  EXPECT_EQ(sticky(), Status::kNone);
}

// A pivot that passes a zero threshold but rounds to zero in Q30 has no reciprocal: the factor
// refuses it instead of dividing by zero later.
TEST_F(FxLdltTest, PivotBelowHalfAnLsbIsNearSingularEvenWithoutAThreshold) {
  // Nearly rank one: the second pivot is 6108220 LSB of Q60, 0.006 LSB of Q30 (found by search
  // over the exact recurrence; the reciprocal multiply rounds L_10 the same way here).
  Mat<2, 2, Q30> a;
  a(0, 0) = Q30::from_raw(905361635);
  a(1, 0) = a(0, 1) = Q30::from_raw(755029379);
  a(1, 1) = Q30::from_raw(629659289);
  LdltFactor<2> f;
  EXPECT_EQ(ldlt_factor(a, f, Q30::zero()), SolveStatus::kNearSingular);
  EXPECT_TRUE(any(sticky(), Status::kSingular));
  Vec<2, Q16> x;
  x[0] = Q16::one();
  EXPECT_EQ(ldlt_solve(f, Vec<2, Q16>{}, x), SolveStatus::kNearSingular);
  EXPECT_EQ(x, (Vec<2, Q16>{}));
}

// The compile-time block size (Dim<k>, the unrolled kernels the robots use) does the run-time
// block's arithmetic: factor (C, exponents, reciprocals, status) and solution are the same bit for
// bit (tolerance zero), for well and badly conditioned blocks, indefinite ones and garbage past the
// block, in 6- and 12-entry storage.
template <std::size_t kStore, std::size_t kN>
void expect_compile_time_block_matches(Rng& rng, int trials) {
  for (int t = 0; t < trials; ++t) {
    const double kappa = t % 2 == 0 ? 1e2 : 1e5;
    const testing::MatD<kN> ad = testing::random_spd<kN>(rng, 10.0, kappa);
    Mat<kStore, kStore, Q24> a;
    for (auto& e : a.e) {
      e = Q24::from_raw(static_cast<std::int32_t>(rng()));  // garbage past the block
    }
    Vec<kStore, Q16> b;
    for (auto& e : b.e) {
      e = Q16::from_raw(static_cast<std::int32_t>(rng()));
    }
    for (std::size_t i = 0; i < kN; ++i) {
      for (std::size_t j = 0; j < kN; ++j) {
        a(i, j) = Q24::from_double(ad[i][j]);
      }
      b[i] = Q16::from_double(testing::uniform(rng, -1.0, 1.0));
    }
    if (t % 5 == 4) {  // every fifth block indefinite: the failure paths must agree too
      a(kN - 1, kN - 1) = Q24::from_raw(-a(kN - 1, kN - 1).raw);
    }
    LdltFactor<kStore> f_run;
    LdltFactor<kStore> f_dim;
    const SolveStatus st_run = ldlt_factor_leading(a, kN, f_run);
    const SolveStatus st_dim = ldlt_factor_leading(a, Dim<kN>{}, f_dim);
    ASSERT_EQ(st_dim, st_run) << "trial " << t;
    ASSERT_EQ(f_dim.n, f_run.n) << "trial " << t;
    ASSERT_EQ(f_dim.exp2, f_run.exp2) << "trial " << t;
    for (std::size_t i = 0; i < kStore; ++i) {
      ASSERT_EQ(f_dim.d_inv[i].m, f_run.d_inv[i].m) << "trial " << t << " pivot " << i;
      ASSERT_EQ(f_dim.d_inv[i].shift, f_run.d_inv[i].shift) << "trial " << t << " pivot " << i;
      for (std::size_t j = 0; j < kStore; ++j) {
        ASSERT_EQ(f_dim.c(i, j), f_run.c(i, j)) << "trial " << t << " C(" << i << "," << j << ")";
      }
    }
    Vec<kStore, Q20> x_run;
    Vec<kStore, Q20> x_dim;
    ASSERT_EQ(ldlt_solve(f_dim, b, Dim<kN>{}, x_dim), ldlt_solve(f_run, b, x_run));
    ASSERT_EQ(x_dim, x_run) << "trial " << t;
  }
}

TEST_F(FxLdltTest, CompileTimeBlockSizeGivesTheRunTimeFactorAndSolution) {
  Rng rng(kSeed + 97);
  constexpr int kTrials = 200;
  expect_compile_time_block_matches<6, 6>(rng, kTrials);
  expect_compile_time_block_matches<6, 3>(rng, kTrials);
  expect_compile_time_block_matches<12, 6>(rng, kTrials);
  expect_compile_time_block_matches<12, 12>(rng, kTrials);
}

// A factor of another size than the Dim a solve is compiled for is solved as its own size.
TEST_F(FxLdltTest, CompileTimeSolveOfAnotherSizeFallsBackToTheFactorsSize) {
  Rng rng(kSeed + 98);
  const testing::MatD<3> ad = testing::random_spd<3>(rng, 10.0, 1e3);
  Mat<6, 6, Q24> a;
  Vec<6, Q16> b;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      a(i, j) = Q24::from_double(ad[i][j]);
    }
    b[i] = Q16::from_double(testing::uniform(rng, -1.0, 1.0));
  }
  LdltFactor<6> f;
  ASSERT_EQ(ldlt_factor_leading(a, std::size_t{3}, f), SolveStatus::kOk);
  Vec<6, Q20> x_run;
  Vec<6, Q20> x_dim;
  ASSERT_EQ(ldlt_solve(f, b, x_run), SolveStatus::kOk);
  ASSERT_EQ(ldlt_solve(f, b, Dim<6>{}, x_dim), SolveStatus::kOk);
  EXPECT_EQ(x_dim, x_run);
  EXPECT_NE(x_run, (Vec<6, Q20>{}));
}

}  // namespace
}  // namespace haptos::fx
