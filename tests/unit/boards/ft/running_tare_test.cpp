// The running-mean tare shared by the ATI and OptoForce drivers (boards/ft running_tare.hpp): the
// mean after exactly n samples, rounded to nearest with ties away from zero (fx::detail::div_round),
// restarted afterwards, and no overflow at the int32 extremes.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "haptos/boards/ft/running_tare.hpp"

namespace haptos::boards::ft {
namespace {

TEST(RunningTare, TheMeanComesWithTheNthSampleRoundedAwayFromZero) {
  RunningTare<3> t;
  std::array<std::int32_t, 3> mean = {7, 7, 7};
  // Sums 3, -3, 4 over 2 samples: 1.5 -> 2, -1.5 -> -2, 2 exactly.
  EXPECT_FALSE(tare_add(t, {1, -1, 2}, 2, mean));
  EXPECT_EQ(mean, (std::array<std::int32_t, 3>{7, 7, 7}));  // untouched before the n-th
  EXPECT_TRUE(tare_add(t, {2, -2, 2}, 2, mean));
  EXPECT_EQ(mean, (std::array<std::int32_t, 3>{2, -2, 2}));
  EXPECT_EQ(t.taken, 0U);  // restarted: the next tare starts from nothing
  EXPECT_FALSE(tare_add(t, {10, 10, 10}, 2, mean));
  EXPECT_EQ(t.sum[0], 10);
}

TEST(RunningTare, ZeroSamplesMeansOne) {
  RunningTare<1> t;
  std::array<std::int32_t, 1> mean{};
  EXPECT_TRUE(tare_add(t, {-5}, 0, mean));
  EXPECT_EQ(mean[0], -5);
}

TEST(RunningTare, Int32ExtremesDoNotOverflow) {
  constexpr std::uint32_t kSamples = 1U << 16U;  // the ATI driver's largest tare
  constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
  constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();
  RunningTare<2> t;
  std::array<std::int32_t, 2> mean{};
  bool done = false;
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    done = tare_add(t, {kMin, kMax}, kSamples, mean);
  }
  EXPECT_TRUE(done);
  EXPECT_EQ(mean[0], kMin);
  EXPECT_EQ(mean[1], kMax);
}

}  // namespace
}  // namespace haptos::boards::ft
