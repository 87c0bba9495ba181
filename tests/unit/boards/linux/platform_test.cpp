// The Linux platform: absolute-deadline sleeps and the compute-time histogram behind the exit
// statistics (p50/p99 upper bin edges, exact maximum).
#include <gtest/gtest.h>

#include <memory>

#include "haptos/boards/linux/platform.hpp"

namespace haptos::boards::linux_platform {
namespace {

constexpr std::uint64_t kNsPerMs = 1'000'000;

TEST(Platform, SleepUntilReachesTheDeadline) {
  const std::uint64_t deadline_ns = monotonic_ns() + 20 * kNsPerMs;
  sleep_until_ns(deadline_ns);
  // clock_nanosleep(TIMER_ABSTIME) never returns early without a signal.
  EXPECT_GE(monotonic_ns(), deadline_ns);
}

TEST(Platform, PastDeadlineReturnsAtOnce) {
  const std::uint64_t start_ns = monotonic_ns();
  sleep_until_ns(start_ns - 1);
  // Bound: a scheduling quantum on a loaded machine, far below a second.
  EXPECT_LT(monotonic_ns() - start_ns, 500 * kNsPerMs);
}

TEST(Platform, HistogramQuantilesAreBinEdges) {
  auto h = std::make_unique<ComputeHistogram>();
  // 99 samples of 1000 ns and one of 9000 ns: p50 and p99 are in the 1000 ns bin (upper edge
  // 1050 ns with 50 ns bins), the maximum is exact.
  for (int i = 0; i < 99; ++i) {
    histogram_add(*h, 1000);
  }
  histogram_add(*h, 9000);
  EXPECT_EQ(h->samples, 100U);
  EXPECT_EQ(histogram_quantile_ns(*h, 0.5), 1000 + kComputeBin_ns);
  EXPECT_EQ(histogram_quantile_ns(*h, 0.99), 9000U) << "rank 99 is the 100th sample";
  EXPECT_EQ(histogram_quantile_ns(*h, 0.98), 1000 + kComputeBin_ns);
  EXPECT_EQ(histogram_quantile_ns(*h, 1.0), 9000U);
}

TEST(Platform, HistogramClampsLongTimesButKeepsTheMaximum) {
  auto h = std::make_unique<ComputeHistogram>();
  constexpr std::uint32_t kHuge_ns = 50'000'000;  // 50 ms, beyond the 1 ms histogram range
  histogram_add(*h, kHuge_ns);
  EXPECT_EQ(h->counts[kComputeBins - 1], 1U);
  EXPECT_EQ(histogram_quantile_ns(*h, 0.5), kHuge_ns) << "never more than the exact maximum";
  const ComputeHistogram empty{};
  EXPECT_EQ(histogram_quantile_ns(empty, 0.5), 0U);
}

TEST(Platform, StopFlag) {
  EXPECT_FALSE(stop_requested());
  request_stop();
  EXPECT_TRUE(stop_requested());
}

}  // namespace
}  // namespace haptos::boards::linux_platform
