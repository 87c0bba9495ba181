// The OptoForce HEX-E codec and driver (boards/ft optoforce.hpp): byte-exact frames against the
// layout of devices.md §2.2-2.4, checksum and header rejection, counts -> SI per seed 002 Table 5.2
// (eq. 5.1), the load's weight through the adjoint, the offset from the first 100 samples (§5.4),
// and the status word.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "haptos/boards/ft/optoforce.hpp"

namespace haptos::boards::ft {
namespace {

TEST(OptoFrameCodec, ByteExactAndRoundTrip) {
  OptoFrame f;
  f.counter = 0x1234;
  f.status = 0x0000;
  f.counts = {1, -1, 2000, -10000, 256, 6500};
  std::array<std::uint8_t, kOptoFrame_B> b{};
  encode_opto_frame(f, b);
  const std::array<std::uint8_t, 8> head = {0xAA, 0x07, 0x08, 0x10, 0x12, 0x34, 0x00, 0x00};
  for (std::size_t i = 0; i < head.size(); ++i) {
    EXPECT_EQ(b[i], head[i]) << i;
  }
  EXPECT_EQ(b[8], 0x00);
  EXPECT_EQ(b[9], 0x01);
  EXPECT_EQ(b[10], 0xFF);  // -1
  EXPECT_EQ(b[11], 0xFF);
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < kOptoChecksumAt_B; ++i) {
    sum += b[i];
  }
  EXPECT_EQ(b[20], static_cast<std::uint8_t>((sum >> 8U) & 0xFFU));
  EXPECT_EQ(b[21], static_cast<std::uint8_t>(sum & 0xFFU));
  OptoFrame g;
  ASSERT_TRUE(decode_opto_frame(b.data(), b.size(), g));
  EXPECT_EQ(g, f);
  b[9] ^= 0x01U;  // one bit: the checksum catches it
  EXPECT_FALSE(decode_opto_frame(b.data(), b.size(), g));
  EXPECT_FALSE(decode_opto_frame(b.data(), b.size() - 1, g));
}

TEST(OptoConfigCodec, ChecksumIsDfPlusFields) {
  std::array<std::uint8_t, kOptoConfig_B> b{};
  encode_opto_config({opto_speed_code(100), kOptoFilterDefault, kOptoZeroTare}, b);
  EXPECT_EQ(b[4], 10);  // 100 Hz
  const std::uint16_t cs = 0xDF + 10 + 4 + 255;
  EXPECT_EQ(b[7], cs >> 8U);
  EXPECT_EQ(b[8], cs & 0xFFU);
  OptoConfigCommand c;
  ASSERT_TRUE(decode_opto_config(b.data(), b.size(), c));
  EXPECT_EQ(c.zero, kOptoZeroTare);
  EXPECT_EQ(opto_speed_code(1000), 1);
  EXPECT_EQ(opto_speed_code(333), 3);
  EXPECT_EQ(opto_speed_code(0), 0);
  EXPECT_EQ(opto_speed_code(2000), 0);
}

TEST(OptoCounts, Table52Sensitivity) {
  const OptoSensitivity s;
  // 2000 counts = 200 N, 10000 counts = 10 N·m, 6500 counts = 6.5 N·m (seed 002 Table 5.2).
  const auto w = opto_counts_to_milli(s, {2000, -1000, 1, 10000, -5000, 6500});
  EXPECT_EQ(w[0], 200000);
  EXPECT_EQ(w[1], -100000);
  EXPECT_EQ(w[2], 100);  // one count: 0.1 N
  EXPECT_EQ(w[3], 10000);
  EXPECT_EQ(w[4], -5000);
  EXPECT_EQ(w[5], 6500);
}

TEST(OptoDriver, OffsetThenGravityCompensatedReading) {
  OptoDriverConfig c;
  OptoDriverState s;
  // Sensor z up (R = I): the load's weight is -m g along z: 0.325 kg -> -3.188 N, no moment about
  // the sensor origin (the centre of mass on the z axis).
  const fx::Rot3 I = fx::Rot3::identity();
  const auto g = opto_gravity_milli(c, I);
  EXPECT_NEAR(g[2], -3188, 1);
  EXPECT_EQ(g[3], 0);
  // Sensor turned 90° about x: gravity along the sensor's +y... f_s = Rᵀ g = (0, -9.81 sin, ...).
  const fx::Rot3 Rx = fx::rot_x(fx::Q<28>::from_double(1.5707963267948966));
  const auto g90 = opto_gravity_milli(c, Rx);
  EXPECT_NEAR(g90[1], -3188, 2);
  // m = c x f: (0, 0, 0.035) x (0, -3.188, 0) = (0.1116, 0, 0) N·m.
  EXPECT_NEAR(g90[3], 112, 1);
  // 100 frames of a constant offset (+50 counts on Fx) with the weight: the offset becomes 5 N.
  OptoFrame f;
  f.counts = {50, 0, static_cast<std::int16_t>(-32), 0, 0, 0};  // -3.2 N weight + offset
  std::array<std::uint8_t, kOptoFrame_B> b{};
  for (std::uint32_t k = 0; k < kOptoBiasSamples; ++k) {
    f.counter = static_cast<std::uint16_t>(k);
    encode_opto_frame(f, b);
    EXPECT_EQ(opto_update(c, s, b.data(), b.size(), I).status, wire::FtStatus::kAbsent);
  }
  EXPECT_EQ(s.offset_milli[0], 5000);
  // A push of 10 N on x: reads 10 N (the offset and the weight removed).
  f.counts[0] = 150;
  f.counter = kOptoBiasSamples;
  encode_opto_frame(f, b);
  const OptoReading r = opto_update(c, s, b.data(), b.size(), I);
  EXPECT_EQ(r.status, wire::FtStatus::kOk);
  EXPECT_EQ(r.force_mN[0], 10000);
  EXPECT_EQ(r.force_mN[2], 0);
  // A gap in the counter counts lost samples; an error bit is a fault; a bad frame too.
  f.counter = kOptoBiasSamples + 3;
  f.status = 1U << 10U;
  encode_opto_frame(f, b);
  EXPECT_EQ(opto_update(c, s, b.data(), b.size(), I).status, wire::FtStatus::kFault);
  EXPECT_EQ(s.lost_samples, 2U);
  b[0] = 0x00;
  EXPECT_EQ(opto_update(c, s, b.data(), b.size(), I).status, wire::FtStatus::kFault);
  EXPECT_EQ(s.bad_frames, 1U);
}

}  // namespace
}  // namespace haptos::boards::ft
