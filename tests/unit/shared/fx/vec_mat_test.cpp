// Vectors, matrices and the wide accumulator: every product is ONE rounding of the exact sum,
// checked against a 128-bit integer reference (not against double, which could not tell a
// second rounding from none), over 1e5 random entries per operation; saturation and flags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fx_test_support.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/fx/mat.hpp"
#include "haptos/fx/vec.hpp"

namespace haptos::fx {
namespace {

using testing::kSamples;
using testing::kSeed;
using testing::lsb;
using testing::MaxError;
using testing::Rng;

class FxVecMatTest : public testing::StickyTest {};

using testing::Int128;
using testing::reference_round;

template <std::size_t N, int kF>
Vec<N, Q<kF>> random_vec(Rng& rng, int shift) {
  Vec<N, Q<kF>> v;
  for (std::size_t i = 0; i < N; ++i) {
    v[i] = Q<kF>::from_raw(static_cast<std::int32_t>(rng()) >> shift);
  }
  return v;
}

template <std::size_t R, std::size_t C, int kF>
Mat<R, C, Q<kF>> random_mat(Rng& rng, int shift) {
  Mat<R, C, Q<kF>> m;
  for (auto& x : m.e) {
    x = Q<kF>::from_raw(static_cast<std::int32_t>(rng()) >> shift);
  }
  return m;
}

TEST_F(FxVecMatTest, AccumulatorIsExactBeyondInt64) {
  // 12 products of max * max: 12 * 2^62 overflows int64 four times over.
  Accum<60> acc;
  Int128 exact = 0;
  for (int i = 0; i < 12; ++i) {
    acc.add_product(Q30::max(), Q30::max());
    exact += Int128{Q30::max().raw} * Q30::max().raw;
  }
  EXPECT_FALSE(acc.fits_int64());
  EXPECT_EQ(round<Q<0>>(acc).raw, reference_round(exact, 60));  // 48: in range after all
  EXPECT_EQ(round<Q8>(acc).raw, reference_round(exact, 52));
  EXPECT_EQ(sticky(), Status::kNone);
  EXPECT_EQ(round<Q30>(acc), Q30::max());
  EXPECT_EQ(sticky(), Status::kOverflow);
  clear_sticky();
  for (int i = 0; i < 12; ++i) {
    acc.sub_product(Q30::max(), Q30::max());
  }
  EXPECT_TRUE(acc.fits_int64());
  EXPECT_EQ(round<Q30>(acc), Q30::zero());
}

TEST_F(FxVecMatTest, DotIsOneRoundingOfTheExactSum) {
  Rng rng(kSeed + 50);
  for (int i = 0; i < kSamples / 12; ++i) {
    const auto a = random_vec<12, 30>(rng, static_cast<int>(rng() % 8));
    const auto b = random_vec<12, 16>(rng, static_cast<int>(rng() % 16));
    Int128 exact = 0;
    for (std::size_t k = 0; k < 12; ++k) {
      exact += Int128{a[k].raw} * b[k].raw;
    }
    ASSERT_EQ(dot<Q16>(a, b).raw, reference_round(exact, 30));
    ASSERT_EQ(dot<Q24>(a, b).raw, reference_round(exact, 22));
  }
}

TEST_F(FxVecMatTest, CrossAndNormMatchTheirDefinitions) {
  Rng rng(kSeed + 51);
  MaxError norm_err;
  for (int i = 0; i < kSamples / 3; ++i) {
    const auto a = random_vec<3, 30>(rng, 2);
    const auto b = random_vec<3, 30>(rng, 2);
    const Vec<3, Q30> c = cross(a, b);
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t p = (k + 1) % 3;
      const std::size_t q = (k + 2) % 3;
      const Int128 exact = Int128{a[p].raw} * b[q].raw - Int128{a[q].raw} * b[p].raw;
      ASSERT_EQ(c[k].raw, reference_round(exact, 30));
    }
    const auto v = random_vec<6, 16>(rng, static_cast<int>(rng() % 20));
    double sq = 0;
    for (std::size_t k = 0; k < 6; ++k) {
      sq += v[k].to_double() * v[k].to_double();
    }
    if (std::sqrt(sq) < Q16::max().to_double()) {
      norm_err.add(norm(v).to_double() - std::sqrt(sq), std::sqrt(sq));
    }
  }
  testing::expect_within("norm Vec<6, Q16>", norm_err, lsb<16>(), 0.5 + 1e-6);
  // Twelve entries of 0.5: the largest sum of squares whose root fits Q30 (2^62 raw).
  Vec<12, Q30> big;
  big.e.fill(Q30::from_double(-0.5));
  EXPECT_NEAR(norm(big).to_double(), 0.5 * std::sqrt(12.0), 0.5 * lsb<30>());
  EXPECT_EQ(sticky(), Status::kNone);
  // Twelve of lowest(): the sum of squares needs 66 bits and the root saturates.
  big.e.fill(Q30::lowest());
  EXPECT_EQ(norm(big), Q30::max());
  EXPECT_EQ(sticky(), Status::kOverflow);
}

TEST_F(FxVecMatTest, MatmulAndMatvecRoundOncePerElement) {
  Rng rng(kSeed + 52);
  for (int i = 0; i < kSamples / 36; ++i) {
    const auto a = random_mat<6, 6, 24>(rng, static_cast<int>(rng() % 8));
    const auto b = random_mat<6, 6, 30>(rng, 1);
    const auto x = random_vec<6, 16>(rng, 8);
    const Mat<6, 6, Q24> ab = matmul<Q24>(a, b);
    const Mat<6, 6, Q16> abt = matmul_transposed<Q16>(a, b);
    const Vec<6, Q16> ax = matvec<Q16>(a, x);
    const Vec<6, Q16> atx = matvec_transposed<Q16>(a, x);
    for (std::size_t r = 0; r < 6; ++r) {
      Int128 sx = 0;
      Int128 stx = 0;
      for (std::size_t k = 0; k < 6; ++k) {
        sx += Int128{a(r, k).raw} * x[k].raw;
        stx += Int128{a(k, r).raw} * x[k].raw;
      }
      ASSERT_EQ(ax[r].raw, reference_round(sx, 24));
      ASSERT_EQ(atx[r].raw, reference_round(stx, 24));
      for (std::size_t c = 0; c < 6; ++c) {
        Int128 s = 0;
        Int128 st = 0;
        for (std::size_t k = 0; k < 6; ++k) {
          s += Int128{a(r, k).raw} * b(k, c).raw;
          st += Int128{a(r, k).raw} * b(c, k).raw;
        }
        ASSERT_EQ(ab(r, c).raw, reference_round(s, 30));
        ASSERT_EQ(abt(r, c).raw, reference_round(st, 38));
      }
    }
    ASSERT_EQ(transpose(transpose(a)), a);
    ASSERT_EQ(matmul<Q24>(a, (Mat<6, 6, Q30>::identity())), a);
  }
}

TEST_F(FxVecMatTest, ElementwiseOperationsSaturateWithFlag) {
  Vec<3, Q16> v{{Q16::max(), Q16::from_int(1), Q16::lowest()}};
  const Vec<3, Q16> w{{Q16::one(), Q16::one(), -Q16::one()}};
  EXPECT_EQ(sticky(), Status::kNone);
  const Vec<3, Q16> s = v + w;
  EXPECT_EQ(s[0], Q16::max());
  EXPECT_EQ(s[1], Q16::from_int(2));
  EXPECT_EQ(s[2], Q16::lowest());
  EXPECT_EQ(sticky(), Status::kOverflow);
  clear_sticky();
  EXPECT_EQ((v - v), (Vec<3, Q16>{}));
  EXPECT_EQ(scale<Q16>(w, Q30::from_double(0.5))[2], Q16::from_double(-0.5));
  EXPECT_EQ((w * Q16::from_int(3))[0], Q16::from_int(3));
  EXPECT_EQ(convert<Q24>(w)[1], Q24::one());
  Mat<2, 2, Q16> m = Mat<2, 2, Q16>::identity();
  m(0, 1) = Q16::from_int(2);
  EXPECT_EQ(m.row(0)[1], Q16::from_int(2));
  EXPECT_EQ(m.col(1)[0], Q16::from_int(2));
  EXPECT_EQ(sticky(), Status::kNone);
}

}  // namespace
}  // namespace haptos::fx
