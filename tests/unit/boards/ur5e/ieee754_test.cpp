// The integer-only binary64 conversions against their double twin, the host's IEEE arithmetic.
// Tolerances: encoding must be bit-exact (IEEE division is correctly rounded, and so is
// binary64_from_scaled); decoding may differ from llround(x · scale) computed in long double by
// at most 1 LSB, because that reference rounds the product itself (64-bit mantissa) before
// llround, while the codec rounds the exact product once.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "haptos/boards/ur5e/ieee754.hpp"

namespace ur = haptos::boards::ur5e;

namespace {

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

std::int64_t decode(double x, std::uint32_t scale) {
  std::int64_t out = 0;
  EXPECT_EQ(ur::scaled_from_binary64(bits(x), scale, out), ur::Ieee754Status::kOk) << x;
  return out;
}

TEST(Ieee754, DecodesExactValuesExactly) {
  EXPECT_EQ(decode(0.0, ur::kMicroPerUnit), 0);
  EXPECT_EQ(decode(-0.0, ur::kMicroPerUnit), 0);
  EXPECT_EQ(decode(1.0, ur::kMicroPerUnit), 1'000'000);
  EXPECT_EQ(decode(-2.5, ur::kMicroPerUnit), -2'500'000);
  EXPECT_EQ(decode(0.125, ur::kMilliPerUnit), 125);
  EXPECT_EQ(decode(100.002, ur::kNanoPerUnit), 100'002'000'000);
  // Ties round half away from zero; ties need an exact half, hence scale 1 and powers of two.
  EXPECT_EQ(decode(0.5, 1), 1);
  EXPECT_EQ(decode(-0.5, 1), -1);
  EXPECT_EQ(decode(0.25, 1), 0);
}

TEST(Ieee754, DecodeMatchesTheDoubleTwinWithinOneLsb) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  std::uniform_real_distribution<double> exponent(-12.0, 3.0);
  std::int64_t worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const double x = i % 2 == 0 ? angle(rng) : std::pow(10.0, exponent(rng)) * (i % 4 == 1 ? 1 : -1);
    for (const std::uint32_t scale : {ur::kMicroPerUnit, ur::kNanoPerUnit, 1U, 7U}) {
      const long double product = static_cast<long double>(x) * scale;
      const auto reference = static_cast<std::int64_t>(std::llround(product));
      const std::int64_t got = decode(x, scale);
      const std::int64_t diff = got > reference ? got - reference : reference - got;
      worst = diff > worst ? diff : worst;
    }
  }
  EXPECT_LE(worst, 1);
}

TEST(Ieee754, NonFiniteAndHugeValuesAreFlagged) {
  std::int64_t out = 5;
  EXPECT_EQ(ur::scaled_from_binary64(bits(std::numeric_limits<double>::quiet_NaN()), 1, out),
            ur::Ieee754Status::kNotFinite);
  EXPECT_EQ(out, 0);
  EXPECT_EQ(ur::scaled_from_binary64(bits(-std::numeric_limits<double>::infinity()), 1, out),
            ur::Ieee754Status::kNotFinite);
  EXPECT_EQ(ur::scaled_from_binary64(bits(1e300), ur::kMicroPerUnit, out),
            ur::Ieee754Status::kSaturated);
  EXPECT_EQ(out, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(ur::scaled_from_binary64(bits(-1e19), 1, out), ur::Ieee754Status::kSaturated);
  EXPECT_EQ(out, std::numeric_limits<std::int64_t>::min());
  std::int32_t out32 = 0;
  EXPECT_EQ(ur::scaled32_from_binary64(bits(3000.0), ur::kMicroPerUnit, out32),
            ur::Ieee754Status::kSaturated);
  EXPECT_EQ(out32, std::numeric_limits<std::int32_t>::max());
  // Subnormals round to zero.
  EXPECT_EQ(ur::scaled_from_binary64(1U, ur::kNanoPerUnit, out), ur::Ieee754Status::kOk);
  EXPECT_EQ(out, 0);
}

TEST(Ieee754, EncodeIsBitExactAgainstIeeeDivision) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> small(-2'147'483'648LL, 2'147'483'647LL);
  std::uniform_int_distribution<std::int64_t> wide(-(1LL << 53), 1LL << 53);
  int mismatches = 0;
  for (int i = 0; i < 50000; ++i) {
    const std::int64_t v = i % 2 == 0 ? small(rng) : wide(rng);
    for (const std::uint32_t scale : {ur::kMicroPerUnit, ur::kNanoPerUnit, 1U, 3U, 1000U}) {
      const double reference = static_cast<double>(v) / static_cast<double>(scale);
      if (ur::binary64_from_scaled(v, scale) != bits(reference)) {
        ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(ur::binary64_from_scaled(0, ur::kMicroPerUnit), bits(0.0));
  EXPECT_EQ(ur::binary64_from_scaled(500, 1), bits(500.0));
  EXPECT_EQ(ur::binary64_from_scaled(-150'000'000, ur::kMicroPerUnit), bits(-150.0));
}

TEST(Ieee754, RoundTripsTorquesThroughTheWire) {
  // Firmware µN·m → wire double → µN·m is the identity over the UR5e's ±150 N·m.
  for (std::int64_t tau = -150'000'000; tau <= 150'000'000; tau += 999'983) {
    std::int64_t back = 0;
    ASSERT_EQ(ur::scaled_from_binary64(ur::binary64_from_scaled(tau, ur::kMicroPerUnit),
                                       ur::kMicroPerUnit, back),
              ur::Ieee754Status::kOk);
    EXPECT_EQ(back, tau);
  }
}

}  // namespace
