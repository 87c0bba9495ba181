// The RDT record codec against the byte layout of devices.md §3.1, and the status mapping.
#include "haptos/boards/ft/rdt_record.hpp"

#include <gtest/gtest.h>

#include <random>

namespace haptos::boards::ft {
namespace {

TEST(RdtRecord, KnownBytesDecodeBigEndian) {
  std::array<std::uint8_t, kRdtRecord_B> b{};
  // rdt_sequence 0x01020304, ft_sequence 0x0A0B0C0D, status 0x80010000, Fx = -1, Tz = 1000000.
  const std::uint8_t head[] = {1,    2,    3,    4,    0x0A, 0x0B, 0x0C, 0x0D,
                               0x80, 0x01, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0xFF};
  std::copy(std::begin(head), std::end(head), b.begin());
  b[32] = 0x00;
  b[33] = 0x0F;
  b[34] = 0x42;
  b[35] = 0x40;
  RdtRecord r{};
  ASSERT_TRUE(decode_rdt(b.data(), b.size(), r));
  EXPECT_EQ(r.rdt_sequence, 0x01020304U);
  EXPECT_EQ(r.ft_sequence, 0x0A0B0C0DU);
  EXPECT_EQ(r.status, 0x80010000U);
  EXPECT_EQ(r.force_counts[0], -1);
  EXPECT_EQ(r.force_counts[1], 0);
  EXPECT_EQ(r.torque_counts[2], 1000000);
}

TEST(RdtRecord, EncodeDecodeRoundTripsRandomRecords) {
  std::mt19937 rng(3);
  for (int i = 0; i < 2000; ++i) {
    RdtRecord r{};
    r.rdt_sequence = rng();
    r.ft_sequence = rng();
    r.status = rng();
    for (std::size_t a = 0; a < kFtAxes; ++a) {
      r.force_counts[a] = static_cast<std::int32_t>(rng());
      r.torque_counts[a] = static_cast<std::int32_t>(rng());
    }
    std::array<std::uint8_t, kRdtRecord_B> b{};
    encode_rdt(r, b);
    RdtRecord back{};
    ASSERT_TRUE(decode_rdt(b.data(), b.size(), back));
    ASSERT_EQ(back, r);
    EXPECT_EQ(b[kStatusAt_B], static_cast<std::uint8_t>(r.status >> 24U)) << "status MSB first";
  }
}

TEST(RdtRecord, WrongSizeIsRefusedAndOutputUntouched) {
  std::array<std::uint8_t, kRdtRecord_B + 1> b{};
  RdtRecord r{};
  r.status = 77;
  EXPECT_FALSE(decode_rdt(b.data(), kRdtRecord_B - 1, r));
  EXPECT_FALSE(decode_rdt(b.data(), kRdtRecord_B + 1, r));
  EXPECT_FALSE(decode_rdt(nullptr, kRdtRecord_B, r));
  EXPECT_EQ(r.status, 77U);
}

// devices.md §3.1: 0 healthy, 0x80010000 warning, bit 17 saturation, anything else serious.
TEST(RdtRecord, StatusWordMapsToFtStatus) {
  EXPECT_EQ(ft_status_of(0), wire::FtStatus::kOk);
  EXPECT_EQ(ft_status_of(0x80010000U), wire::FtStatus::kOk);
  EXPECT_EQ(ft_status_of(0x00020000U), wire::FtStatus::kSaturated);
  EXPECT_EQ(ft_status_of(0x80020000U), wire::FtStatus::kSaturated);
  EXPECT_EQ(ft_status_of(0x80030000U), wire::FtStatus::kSaturated);
  EXPECT_EQ(ft_status_of(0x80000000U), wire::FtStatus::kFault);
  EXPECT_EQ(ft_status_of(0x00010000U), wire::FtStatus::kFault);
  EXPECT_EQ(ft_status_of(0x90020000U), wire::FtStatus::kFault) << "saturation + CPU error";
  for (unsigned bit = 0; bit < 32; ++bit) {
    const std::uint32_t s = 1U << bit;
    if (s != kRdtStatusSaturation) {
      EXPECT_EQ(ft_status_of(s), wire::FtStatus::kFault) << "bit " << bit;
    }
  }
}

}  // namespace
}  // namespace haptos::boards::ft
