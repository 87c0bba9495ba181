// The exact accumulator (accum.hpp) on the sums the kinematics and dynamics kernels form: the
// carry from the add's overflow flag must keep lo + wraps 2^64 equal to the exact sum, and the
// short rounding path must give exactly what the general path (detail::round_accum) and a
// 128-bit integer reference give — the same value and the same sticky flags — for sums that stay
// small, sums at the int32 extremes that wrap int64, and results that saturate.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <limits>

#include "fx_test_support.hpp"
#include "haptos/fx/accum.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/status.hpp"

namespace haptos::fx {
namespace {

using testing::Int128;
using testing::kSeed;
using testing::reference_round;
using testing::Rng;

constexpr int kTrials = 200000;
constexpr int kMaxTerms = 9;  // the longest sum a kernel forms (a 3x3 inertia times a vector)
constexpr int kWordBits = 64;

class FxAccumTest : public testing::StickyTest {};

// A raw drawn from the whole int32 range, a small range, or one of the extremes: the extremes
// make sums of nine products wrap int64 in both directions.
std::int32_t draw_raw(Rng& rng) {
  constexpr int kKinds = 4;
  constexpr std::uint64_t kSmallSpan = 2001U;
  constexpr std::int64_t kSmallOffset = 1000;
  switch (rng() % kKinds) {
    case 0:
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(rng()));
    case 1:
      return static_cast<std::int32_t>(static_cast<std::int64_t>(rng() % kSmallSpan) -
                                       kSmallOffset);
    case 2:
      return std::numeric_limits<std::int32_t>::min();
    default:
      return std::numeric_limits<std::int32_t>::max();
  }
}

Int128 held(std::int64_t lo, std::int32_t wraps) {
  return Int128{lo} + Int128{wraps} * (Int128{1} << kWordBits);
}

// Does the exact sum round outside int32 (then the result saturates and raises kOverflow)?
bool saturates(Int128 sum, int s) {
  const Int128 d = Int128{1} << s;
  Int128 q = sum / d;
  const Int128 r = sum % d;
  if (2 * (r < 0 ? -r : r) >= d) {
    q += sum < 0 ? -1 : 1;
  }
  return q > INT32_MAX || q < INT32_MIN;
}

template <int kFa, int kFb, int kFout>
void expect_exact_and_one_rounding(Rng& rng) {
  constexpr int kShift = kFa + kFb - kFout;
  int wrapped = 0;
  int saturated = 0;
  for (int t = 0; t < kTrials; ++t) {
    Accum<kFa + kFb> acc;
    Int128 exact = 0;
    const int terms = 1 + static_cast<int>(rng() % kMaxTerms);
    for (int k = 0; k < terms; ++k) {
      const auto a = Q<kFa>::from_raw(draw_raw(rng));
      const auto b = Q<kFb>::from_raw(draw_raw(rng));
      const Int128 p = Int128{a.raw} * b.raw;
      if (rng() % 2 == 0) {
        acc.add_product(a, b);
        exact += p;
      } else {
        acc.sub_product(a, b);
        exact -= p;
      }
    }
    ASSERT_TRUE(held(acc.lo, acc.wraps) == exact) << "trial " << t << ": the sum is not exact";
    wrapped += acc.fits_int64() ? 0 : 1;
    clear_sticky();
    const auto got = round<Q<kFout>>(acc);
    const Status got_flags = sticky();
    clear_sticky();
    const std::int32_t general = detail::round_accum(acc, kShift);
    const Status general_flags = sticky();
    clear_sticky();
    const bool over = saturates(exact, kShift);
    saturated += over ? 1 : 0;
    ASSERT_EQ(got.raw, reference_round(exact, kShift)) << "trial " << t;
    ASSERT_EQ(got.raw, general) << "trial " << t;
    ASSERT_EQ(got_flags, general_flags) << "trial " << t;
    ASSERT_EQ(got_flags, over ? Status::kOverflow : Status::kNone) << "trial " << t;
  }
  // Both the short path and the general one were taken, and both directions of failure.
  EXPECT_GT(wrapped, 0);
  EXPECT_GT(saturated, 0);
  EXPECT_LT(saturated, kTrials);
}

TEST_F(FxAccumTest, ExactSumAndOneRoundingForEveryKernelFormat) {
  Rng rng(kSeed + 90);
  expect_exact_and_one_rounding<30, 23, 23>(rng);  // rotations of velocities
  expect_exact_and_one_rounding<30, 17, 17>(rng);  // rotations of accelerations
  expect_exact_and_one_rounding<26, 17, 19>(rng);  // link inertia times acceleration -> force
  expect_exact_and_one_rounding<23, 24, 19>(rng);  // velocity times momentum -> force
  expect_exact_and_one_rounding<28, 24, 24>(rng);  // positions times first moments -> inertia
  expect_exact_and_one_rounding<30, 30, 30>(rng);  // rotation products
}

// Raw r at 31 fraction bits is r / 2 LSB of Q30: odd r are the ties, which go away from zero.
TEST_F(FxAccumTest, TiesRoundAwayFromZeroOnTheShortPath) {
  const std::int64_t raws[] = {1, -1, 3, -3, 5, -5, 2, -2};
  const std::int32_t want[] = {1, -1, 2, -2, 3, -3, 1, -1};
  for (std::size_t k = 0; k < sizeof raws / sizeof raws[0]; ++k) {
    Accum<31> s;
    s.add_raw(raws[k]);
    EXPECT_EQ(round<Q30>(s).raw, want[k]) << raws[k] << " / 2 LSB";
  }
  EXPECT_EQ(sticky(), Status::kNone);
}

// The carry of the overflow flag, one add at a time, at the very edges of int64.
TEST_F(FxAccumTest, WrapsCountEachCrossingOfTheInt64Range) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  Accum<60> acc;
  acc.add_raw(kMax);
  acc.add_raw(1);  // 2^63: one wrap up
  EXPECT_EQ(acc.wraps, 1);
  EXPECT_TRUE(held(acc.lo, acc.wraps) == Int128{kMax} + 1);
  acc.sub_raw(1);  // back below 2^63: one wrap down
  EXPECT_EQ(acc.wraps, 0);
  EXPECT_EQ(acc.lo, kMax);
  acc.sub_raw(kMax);
  acc.sub_raw(kMax);
  acc.sub_raw(2);  // -2^63 - 1: one wrap down
  EXPECT_EQ(acc.wraps, -1);
  EXPECT_TRUE(held(acc.lo, acc.wraps) == -Int128{kMax} - 2);
}

}  // namespace
}  // namespace haptos::fx
