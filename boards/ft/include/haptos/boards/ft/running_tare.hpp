// The running-mean tare both F/T drivers take: the ATI's software bias over its next n fresh
// records (ft_driver.hpp, issue 6: one record keeps its noise sample as an offset, the mean of n
// leaves σ/√n) and the OptoForce's offset from its first n samples, the sensor at rest (seed 002
// §5.4). Samples are summed per channel in int64 and the mean is rounded to nearest, ties away from
// zero (fx::detail::div_round). Firmware side: header only, no heap.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "haptos/fx/q.hpp"

namespace haptos::boards::ft {

template <std::size_t kChannels>
struct RunningTare {
  std::array<std::int64_t, kChannels> sum{};
  std::uint32_t taken = 0;  // samples summed since the tare began
};

template <std::size_t kChannels>
void tare_restart(RunningTare<kChannels>& t) noexcept {
  t = RunningTare<kChannels>{};
}

// Adds one sample (int32 channels: with n ≤ 2^31 samples the int64 sums cannot wrap). When it is
// the n-th, writes the rounded mean into `mean`, restarts the tare and returns true.
template <std::size_t kChannels>
bool tare_add(RunningTare<kChannels>& t, const std::array<std::int32_t, kChannels>& sample,
              std::uint32_t n, std::array<std::int32_t, kChannels>& mean) noexcept {
  const std::uint32_t samples = n == 0U ? 1U : n;
  for (std::size_t a = 0; a < kChannels; ++a) {
    t.sum[a] += sample[a];
  }
  ++t.taken;
  if (t.taken < samples) {
    return false;
  }
  for (std::size_t a = 0; a < kChannels; ++a) {
    // |sum| ≤ n · 2^31, so the mean is an int32 again.
    mean[a] = static_cast<std::int32_t>(fx::detail::div_round(t.sum[a], std::int64_t{samples}));
  }
  tare_restart(t);
  return true;
}

}  // namespace haptos::boards::ft
