// Shared by the fx unit tests: the fixed seed, random Q values, and how a measured maximum error
// is checked and printed ("fx measured: ..." lines, the figures the headers quote; the bounds are
// the ones the headers document).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>

#include "haptos/fx/q.hpp"
#include "haptos/fx/status.hpp"

namespace haptos::fx::testing {

using Rng = std::mt19937_64;
inline constexpr std::uint64_t kSeed = 20240611;  // fixed: every run draws the same inputs
inline constexpr int kSamples = 100000;

template <int kF>
[[nodiscard]] double lsb() {
  return std::ldexp(1.0, -kF);
}

[[nodiscard]] inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// A uniformly random raw over the whole int32 range.
template <int kF>
[[nodiscard]] Q<kF> random_q(Rng& rng) {
  return Q<kF>::from_raw(static_cast<std::int32_t>(static_cast<std::uint32_t>(rng())));
}

// The largest |error| seen, and the input where it occurred.
struct MaxError {
  double worst = 0.0;
  double at = 0.0;
  void add(double err, double input) {
    if (std::fabs(err) > worst) {
      worst = std::fabs(err);
      at = input;
    }
  }
};

// Prints the measurement in absolute units and in LSB of the result format, records it as a test
// property, and checks it against the documented bound (in LSB).
inline void expect_within(const std::string& name, const MaxError& e, double lsb_abs,
                          double bound_lsb) {
  std::printf("fx measured: %-40s max error %.3g (%.3f LSB) at %.9g\n", name.c_str(), e.worst,
              e.worst / lsb_abs, e.at);
  ::testing::Test::RecordProperty(name + " max error LSB", std::to_string(e.worst / lsb_abs));
  EXPECT_LE(e.worst, bound_lsb * lsb_abs) << name << " at input " << e.at;
}

__extension__ typedef __int128 Int128;  // GCC and Clang on 64-bit hosts; exact for 12 products

// round(sum 2^-s) with ties away from zero, saturated to int32: the reference for one rounding.
inline std::int32_t reference_round(Int128 sum, int s) {
  Int128 q = sum;
  if (s > 0) {
    const Int128 d = Int128{1} << s;
    q = sum / d;
    const Int128 r = sum % d;
    if (2 * (r < 0 ? -r : r) >= d) {
      q += sum < 0 ? -1 : 1;
    }
  } else {
    q = sum * (Int128{1} << -s);
  }
  const Int128 hi = INT32_MAX;
  const Int128 lo = INT32_MIN;
  return static_cast<std::int32_t>(q > hi ? hi : (q < lo ? lo : q));
}

// Clears the sticky word around a test body so that flags from other tests do not leak in.
class StickyTest : public ::testing::Test {
 protected:
  void SetUp() override { clear_sticky(); }
  void TearDown() override { clear_sticky(); }
};

}  // namespace haptos::fx::testing
