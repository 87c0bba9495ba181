// The F/T driver: scaling to mN / uN·m, bias, sequence gaps and duplicates, stale -> fault.
#include "haptos/boards/ft/ft_driver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace haptos::boards::ft {
namespace {

struct Feed {
  FtConfig config{};
  FtDriverState state{};

  FtReading push(const RdtRecord& r) {
    std::array<std::uint8_t, kRdtRecord_B> b{};
    encode_rdt(r, b);
    return ft_update(config, state, b.data(), b.size());
  }
};

RdtRecord record(std::uint32_t seq, std::int32_t fx, std::int32_t tz, std::uint32_t status = 0) {
  RdtRecord r{};
  r.rdt_sequence = seq;
  r.ft_sequence = seq * 4;
  r.status = status;
  // fz = 2 fx, computed wide: tests pass fx up to INT32_MAX to reach saturation.
  r.force_counts = {fx, -fx, static_cast<std::int32_t>(std::clamp<std::int64_t>(
                                 2 * std::int64_t{fx}, INT32_MIN, INT32_MAX))};
  r.torque_counts = {0, tz, tz};
  return r;
}

// At the default 1e6 counts per unit, 1000 counts are exactly 1 mN and 1 count is 1 uN·m.
TEST(FtDriver, DefaultScaleIsExact) {
  Feed f;
  const FtReading r = f.push(record(1, 1234000, -56789));
  EXPECT_EQ(r.status, wire::FtStatus::kOk);
  EXPECT_TRUE(r.fresh);
  EXPECT_EQ(r.force_sensor_mN[0], 1234);
  EXPECT_EQ(r.force_sensor_mN[1], -1234);
  EXPECT_EQ(r.force_sensor_mN[2], 2468);
  EXPECT_EQ(r.torque_sensor_uNm[1], -56789);
}

// Rounded to nearest, ties away from zero: the error is at most half an output LSB.
TEST(FtDriver, ScalingRoundsToNearest) {
  bool clipped = false;
  EXPECT_EQ(ft_counts_to_mN(1499, kDefaultCountsPerN, clipped), 1);
  EXPECT_EQ(ft_counts_to_mN(1500, kDefaultCountsPerN, clipped), 2);
  EXPECT_EQ(ft_counts_to_mN(-1500, kDefaultCountsPerN, clipped), -2);
  EXPECT_EQ(ft_counts_to_uNm(7, 1000000000U, clipped), 0) << "1e9 counts/N·m: 7 counts = 7 nN·m";
  EXPECT_EQ(ft_counts_to_uNm(500, 1000000000U, clipped), 1);
  EXPECT_FALSE(clipped);
  EXPECT_EQ(ft_counts_to_mN(std::numeric_limits<std::int32_t>::max(), 1U, clipped),
            std::numeric_limits<std::int32_t>::max());
  EXPECT_TRUE(clipped);
}

TEST(FtDriver, OverflowingScaleReportsSaturated) {
  Feed f;
  f.config.counts_per_N = 100;  // 1e7 counts = 100 kN = 1e8 mN fits; 2^31 counts does not
  const FtReading r = f.push(record(1, std::numeric_limits<std::int32_t>::max(), 0));
  EXPECT_EQ(r.status, wire::FtStatus::kSaturated);
  EXPECT_EQ(r.force_sensor_mN[0], std::numeric_limits<std::int32_t>::max());
}

TEST(FtDriver, BiasZeroesTheNextFreshRecord) {
  Feed f;
  f.config.bias_average_records = 1;
  ft_request_bias(f.state);
  EXPECT_EQ(f.push(record(1, 5000000, 300)).force_sensor_mN[0], 0);
  const FtReading r = f.push(record(2, 5001000, 310));
  EXPECT_EQ(r.force_sensor_mN[0], 1);
  EXPECT_EQ(r.force_sensor_mN[2], 2);
  EXPECT_EQ(r.torque_sensor_uNm[2], 10);
}

// The tare is the mean of bias_average_records fresh records (here 4: 1000, 2000, 3000, 6000
// counts, mean 3000 = 3 mN); until the 4th the first record is the zero. Duplicates do not count.
TEST(FtDriver, BiasIsTheMeanOfTheConfiguredRecords) {
  Feed f;
  f.config.bias_average_records = 4;
  ft_request_bias(f.state);
  EXPECT_EQ(f.push(record(1, 1000, 10)).force_sensor_mN[0], 0);
  EXPECT_EQ(f.push(record(2, 2000, 20)).force_sensor_mN[0], 1) << "provisional zero: record 1";
  EXPECT_FALSE(f.push(record(2, 9000000, 0)).fresh) << "a duplicate is not averaged";
  EXPECT_EQ(f.push(record(3, 3000, 30)).force_sensor_mN[0], 2);
  const FtReading done = f.push(record(4, 6000, 61));
  EXPECT_EQ(done.force_sensor_mN[0], 3) << "6000 - mean 3000 counts";
  EXPECT_EQ(done.force_sensor_mN[2], 6);
  EXPECT_EQ(done.torque_sensor_uNm[2], 31) << "61 - round(121 / 4) = 61 - 30";
  EXPECT_FALSE(f.state.bias_requested);
  EXPECT_EQ(f.push(record(5, 3000, 30)).force_sensor_mN[0], 0);
}

// With the sensor's white noise (σ 1/16 N = 62 500 counts, the sim ATI's default) the default
// 64-record tare leaves σ/8 = 7.8 mN per axis: over 200 tares the offsets' RMS lies within 20 %
// of it (the RMS of 200 normal samples is within ±10 % of σ at 2.8 standard errors), while a
// one-record tare leaves σ itself, 62.5 mN.
TEST(FtDriver, AveragedTareLeavesNoiseOverRootN) {
  constexpr double kSigma_counts = 62500.0;
  constexpr int kTares = 200;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, kSigma_counts);
  for (const std::uint32_t n : {1U, kDefaultBiasAverage_records}) {
    double sum_sq_mN2 = 0.0;
    std::uint32_t seq = 0;
    for (int t = 0; t < kTares; ++t) {
      Feed f;
      f.config.bias_average_records = n;
      ft_request_bias(f.state);
      for (std::uint32_t k = 0; k < n; ++k) {
        f.push(record(++seq, static_cast<std::int32_t>(std::lround(noise(rng))), 0));
      }
      const double offset_mN = -f.push(record(++seq, 0, 0)).force_sensor_mN[0];
      sum_sq_mN2 += offset_mN * offset_mN;
    }
    const double rms_mN = std::sqrt(sum_sq_mN2 / kTares);
    const double expected_mN = kSigma_counts / 1000.0 / std::sqrt(static_cast<double>(n));
    EXPECT_NEAR(rms_mN, expected_mN, 0.2 * expected_mN) << n << " records";
  }
}

TEST(FtDriver, GapsAreCountedAndDuplicatesDropped) {
  Feed f;
  f.push(record(100, 1000, 0));
  FtReading r = f.push(record(104, 2000, 0));  // 101..103 lost
  EXPECT_TRUE(r.fresh);
  EXPECT_EQ(f.state.lost_records, 3U);
  r = f.push(record(104, 9000, 0));  // duplicate
  EXPECT_FALSE(r.fresh);
  EXPECT_EQ(r.force_sensor_mN[0], 2) << "the last good reading is kept";
  r = f.push(record(102, 9000, 0));  // reordered old datagram
  EXPECT_FALSE(r.fresh);
  EXPECT_EQ(f.state.stale_records, 2U);
  r = f.push(record(0xFFFFFFFFU, 9000, 0));  // far behind: also stale
  EXPECT_FALSE(r.fresh);
}

TEST(FtDriver, SequenceWrapsAtTwoToThe32) {
  Feed f;
  f.push(record(0xFFFFFFFFU, 1000, 0));
  const FtReading r = f.push(record(0, 3000, 0));
  EXPECT_TRUE(r.fresh);
  EXPECT_EQ(f.state.lost_records, 0U);
  EXPECT_EQ(r.force_sensor_mN[0], 3);
}

TEST(FtDriver, StaleForLongerThanTheLimitIsAFault) {
  Feed f;
  f.push(record(1, 1000, 0));
  for (std::uint32_t k = 0; k < kDefaultStaleLimit_cycles; ++k) {
    ASSERT_EQ(f.push(record(1, 1000, 0)).status, wire::FtStatus::kOk) << "stale cycle " << k;
  }
  const FtReading r = f.push(record(1, 1000, 0));
  EXPECT_EQ(r.status, wire::FtStatus::kFault);
  EXPECT_EQ(r.force_sensor_mN[0], 0) << "a faulted wrench is reported as zero";
  EXPECT_EQ(f.push(record(2, 1000, 0)).status, wire::FtStatus::kOk) << "recovers when fresh";
}

TEST(FtDriver, StatusWordFaultZeroesWrench) {
  Feed f;
  const FtReading r = f.push(record(1, 5000, 7, 0x40000000U));
  EXPECT_EQ(r.status, wire::FtStatus::kFault);
  EXPECT_EQ(r.force_sensor_mN[0], 0);
  const FtReading s = f.push(record(2, 5000, 7, kRdtStatusSaturation));
  EXPECT_EQ(s.status, wire::FtStatus::kSaturated);
  EXPECT_EQ(s.force_sensor_mN[0], 5) << "a saturated wrench is still reported (clipped)";
}

TEST(FtDriver, GarbageBytesAreAFaultAndAbsentIsAbsent) {
  Feed f;
  const std::uint8_t b[3] = {1, 2, 3};
  EXPECT_EQ(ft_update(f.config, f.state, b, sizeof b).status, wire::FtStatus::kFault);
  EXPECT_EQ(ft_absent(f.state).status, wire::FtStatus::kAbsent);
}

}  // namespace
}  // namespace haptos::boards::ft
