// sqrt and reciprocal: correctly rounded (<= 0.5 LSB) against double over 1e5 random arguments
// spanning every magnitude, the integer root exact over the whole 64-bit word, plus the domain and
// division-by-zero edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "fx_test_support.hpp"
#include "haptos/fx/sqrt.hpp"

namespace haptos::fx {
namespace {

using testing::kSamples;
using testing::kSeed;
using testing::lsb;
using testing::MaxError;
using testing::Rng;

class FxSqrtTest : public testing::StickyTest {};

// A positive raw whose magnitude is spread over all 31 bits (log-uniform).
std::int32_t random_positive_raw(Rng& rng) {
  const auto raw = static_cast<std::int32_t>(rng() & 0x7FFFFFFFU) >> (rng() % 31);
  return raw == 0 ? 1 : raw;
}

// Double's sqrt is correctly rounded to 53 bits, far finer than any Q format: the tolerance
// above 0.5 LSB covers only that.
constexpr double kDoubleSlackLsb = 1e-6;

TEST_F(FxSqrtTest, SqrtIsCorrectlyRoundedInEveryFormat) {
  Rng rng(kSeed + 10);
  MaxError e16;
  MaxError e30;
  MaxError e24_to_30;
  for (int i = 0; i < kSamples; ++i) {
    const Q16 a = Q16::from_raw(random_positive_raw(rng));
    e16.add(sqrt(a).to_double() - std::sqrt(a.to_double()), a.to_double());
    const Q30 b = Q30::from_raw(random_positive_raw(rng));
    e30.add(sqrt(b).to_double() - std::sqrt(b.to_double()), b.to_double());
    const Q24 c = Q24::from_raw(random_positive_raw(rng) >> 6);  // below 2: root fits Q30
    e24_to_30.add(sqrt<Q30>(c).to_double() - std::sqrt(c.to_double()), c.to_double());
  }
  testing::expect_within("sqrt Q16", e16, lsb<16>(), 0.5 + kDoubleSlackLsb);
  testing::expect_within("sqrt Q30", e30, lsb<30>(), 0.5 + kDoubleSlackLsb);
  testing::expect_within("sqrt<Q30>(Q24)", e24_to_30, lsb<30>(), 0.5 + kDoubleSlackLsb);
  EXPECT_EQ(sticky(), Status::kNone);
}

TEST_F(FxSqrtTest, SqrtEdges) {
  EXPECT_EQ(sqrt(Q16::zero()), Q16::zero());
  EXPECT_EQ(sqrt(Q16::from_int(4)), Q16::from_int(2));
  EXPECT_EQ(sqrt(Q16::epsilon()).raw, 256);  // sqrt(2^-16) = 2^-8
  EXPECT_NEAR(sqrt(Q16::max()).to_double(), std::sqrt(Q16::max().to_double()), lsb<16>() / 2);
  EXPECT_EQ(sticky(), Status::kNone);
  EXPECT_EQ(sqrt(Q16::from_int(-1)), Q16::zero());
  EXPECT_EQ(sticky(), Status::kDomain);
  clear_sticky();
  EXPECT_EQ(sqrt<Q30>(Q16::from_int(16)), Q30::max());  // 4 does not fit Q30
  EXPECT_EQ(sticky(), Status::kOverflow);
}

// The integer root under every sqrt: floor(sqrt(n)) and n - root^2 exactly, checked by the
// defining inequalities root^2 <= n < (root + 1)^2 in 128-bit arithmetic, for log-uniform 64-bit
// n, every perfect square k^2 with its neighbours k^2 - 1 and k^2 + 1, and the top of the range.
TEST_F(FxSqrtTest, IntegerRootIsExactOverTheWholeWord) {
  const auto check = [](std::uint64_t n) {
    const detail::IsqrtResult r = detail::isqrt_floor(n);
    const auto root = static_cast<unsigned __int128>(r.root);
    ASSERT_LE(root * root, n) << n;
    ASSERT_GT((root + 1U) * (root + 1U), n) << n;
    ASSERT_EQ(r.rem, n - r.root * r.root) << n;
  };
  Rng rng(kSeed);
  constexpr int kWordBits = 64;
  for (int i = 0; i < kSamples; ++i) {
    check(rng() >> (rng() % kWordBits));
    const std::uint64_t k = rng() >> (kWordBits / 2 + rng() % (kWordBits / 2));
    check(k * k);
    check(k * k + 1U);
    if (k > 0) {
      check(k * k - 1U);
    }
  }
  check(0);
  check(~std::uint64_t{0});
  check(std::uint64_t{0xFFFFFFFF} * 0xFFFFFFFF);
}

TEST_F(FxSqrtTest, ReciprocalIsCorrectlyRounded) {
  Rng rng(kSeed + 11);
  MaxError e16;
  MaxError e30_to_16;
  for (int i = 0; i < kSamples; ++i) {
    const std::int32_t sign = (rng() & 1U) != 0U ? -1 : 1;
    const Q16 a = Q16::from_raw(sign * random_positive_raw(rng));
    const double inv = 1.0 / a.to_double();
    if (std::fabs(inv) < Q16::max().to_double()) {
      e16.add(reciprocal(a).to_double() - inv, a.to_double());
    }
    const Q30 b = Q30::from_raw(sign * (random_positive_raw(rng) | (1 << 20)));
    e30_to_16.add(reciprocal<Q16>(b).to_double() - 1.0 / b.to_double(), b.to_double());
  }
  testing::expect_within("reciprocal Q16", e16, lsb<16>(), 0.5 + kDoubleSlackLsb);
  testing::expect_within("reciprocal<Q16>(Q30)", e30_to_16, lsb<16>(), 0.5 + kDoubleSlackLsb);
  EXPECT_EQ(sticky(), Status::kNone);
}

TEST_F(FxSqrtTest, ReciprocalEdges) {
  EXPECT_EQ(reciprocal(Q16::from_int(-4)), Q16::from_double(-0.25));
  EXPECT_EQ(reciprocal(Q16::epsilon()), Q16::max());  // 65536 does not fit
  EXPECT_EQ(sticky(), Status::kOverflow);
  clear_sticky();
  EXPECT_EQ(reciprocal(Q16::zero()), Q16::max());
  EXPECT_EQ(sticky(), Status::kDivideByZero);
}

}  // namespace
}  // namespace haptos::fx
