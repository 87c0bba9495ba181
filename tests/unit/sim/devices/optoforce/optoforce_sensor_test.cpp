// The OptoForce emulator through the firmware's driver (boards/ft optoforce.hpp): the hand's
// wrench survives counts, offset, drift, noise and the load's weight at any orientation once the
// driver has taken its offset from the first 100 samples (seed 002 §5.4) and removes the weight
// through the adjoint. Tolerances: one count of quantisation (0.1 N, 1 mN·m), the noise averaged
// in the offset (σ/√100) and 4σ of one sample's noise, the drift since the offset (σ_d √t over the
// run), and the load model's Q16 rounding (< 1e-4 N).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "haptos/boards/ft/optoforce.hpp"
#include "haptos/devices/optoforce/optoforce_sensor.hpp"

namespace haptos::devices::optoforce {
namespace {

namespace ft = boards::ft;

constexpr double kRate_Hz = 1000.0;
constexpr double kDt_s = 1.0 / kRate_Hz;
constexpr double kCountForce_N = 0.1;  // one count: 200 N / 2000
constexpr double kCountTorque_Nm = 0.001;
constexpr double kNoiseSigmas = 4.0;

fx::Rot3 to_fixed(const Eigen::Matrix3d& R) {
  fx::Rot3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(static_cast<std::size_t>(i), static_cast<std::size_t>(j)) = fx::Q30::from_double(R(i, j));
    }
  }
  return r;
}

PoseD pose(double rx, double ry, const Eigen::Vector3d& p) {
  PoseD T;
  T.R = (Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()))
            .toRotationMatrix();
  T.p = p;
  return T;
}

TEST(OptoSensor, ConfigSetsRateAndReplies) {
  OptoSensor s = make_opto_sensor(OptoSensorOptions{});
  std::array<std::uint8_t, ft::kOptoConfig_B> cmd{};
  ft::encode_opto_config({ft::opto_speed_code(1000), 0, ft::kOptoZeroRemove}, cmd);
  const auto reply = opto_configure(s, cmd.data(), cmd.size());
  std::uint8_t err = 1;
  ASSERT_TRUE(ft::decode_opto_reply(reply.data(), reply.size(), err));
  EXPECT_EQ(err, 0);
  // 1 kHz: a frame every millisecond; at the default 100 Hz every tenth.
  int frames = 0;
  const PoseD T;
  for (int k = 0; k < 100; ++k) {
    frames += opto_sample(s, k * kDt_s, kDt_s, Vector6::Zero(), T, T).has_value() ? 1 : 0;
  }
  EXPECT_EQ(frames, 100);
  ft::encode_opto_config({ft::kOptoSpeedDefault, ft::kOptoFilterDefault, ft::kOptoZeroRemove}, cmd);
  static_cast<void>(opto_configure(s, cmd.data(), cmd.size()));
  frames = 0;
  for (int k = 100; k < 200; ++k) {
    frames += opto_sample(s, k * kDt_s, kDt_s, Vector6::Zero(), T, T).has_value() ? 1 : 0;
  }
  EXPECT_EQ(frames, 10);
  cmd[5] = 9;  // a filter code beyond 6, checksum now wrong too: rejected
  const auto bad = opto_configure(s, cmd.data(), cmd.size());
  ASSERT_TRUE(ft::decode_opto_reply(bad.data(), bad.size(), err));
  EXPECT_EQ(err, 1);
}

TEST(OptoSensor, RoundTripWithOffsetDriftAndLoadGravity) {
  OptoSensorOptions o;
  o.offset << 3.0, -2.0, 5.0, 0.05, -0.03, 0.02;  // an uncalibrated sensor
  o.seed = 7;
  OptoSensor s = make_opto_sensor(o);
  std::array<std::uint8_t, ft::kOptoConfig_B> cmd{};
  ft::encode_opto_config({ft::opto_speed_code(1000), 0, ft::kOptoZeroRemove}, cmd);
  static_cast<void>(opto_configure(s, cmd.data(), cmd.size()));
  ft::OptoDriverConfig cfg;
  ft::OptoDriverState st;
  // 100 samples at rest, hand off, sensor upright: the driver takes its offset.
  const PoseD T0 = pose(0.0, 0.0, {0.3, 0.1, 0.5});
  double t = 0.0;
  for (std::uint32_t k = 0; k < ft::kOptoBiasSamples; ++k, t += kDt_s) {
    const auto bytes = opto_sample(s, t, kDt_s, Vector6::Zero(), T0, T0);
    ASSERT_TRUE(bytes.has_value());
    EXPECT_EQ(ft::opto_update(cfg, st, bytes->data(), bytes->size(), to_fixed(T0.R)).status,
              wire::FtStatus::kAbsent);
  }
  // Then the hand pushes at several orientations (1 s each).
  const Vector6 hand = (Vector6() << 12.0, -7.0, 20.0, 0.3, -0.2, 0.1).finished();
  const double run_s = 4.0;
  const double drift_tol_F = o.drift_sigma_per_sqrt_s[0] * std::sqrt(run_s) * kNoiseSigmas;
  const double drift_tol_T = o.drift_sigma_per_sqrt_s[3] * std::sqrt(run_s) * kNoiseSigmas;
  const double tol_F = kCountForce_N + kNoiseSigmas * o.noise_sigma[0] * (1.0 + 0.1) + drift_tol_F;
  const double tol_T = kCountTorque_Nm + kNoiseSigmas * o.noise_sigma[3] * (1.0 + 0.1) + drift_tol_T;
  double worst_F = 0.0;
  double worst_T = 0.0;
  for (const auto& [rx, ry] : {std::pair{0.0, 0.0}, std::pair{1.2, 0.0}, std::pair{0.0, -2.0},
                               std::pair{3.0, 0.5}}) {
    const PoseD Ts = pose(rx, ry, {0.3, 0.1, 0.5});
    PoseD Th = Ts;
    Th.p = Ts.p + Ts.R * Eigen::Vector3d(0.0, -0.03, 0.05);  // the handle point of ur5e.drive.toml
    for (int k = 0; k < 1000; ++k, t += kDt_s) {
      const auto bytes = opto_sample(s, t, kDt_s, hand, Th, Ts);
      ASSERT_TRUE(bytes.has_value());
      const ft::OptoReading r = ft::opto_update(cfg, st, bytes->data(), bytes->size(), to_fixed(Ts.R));
      ASSERT_EQ(r.status, wire::FtStatus::kOk);
      // The expected: the hand's wrench at the sensing origin, sensor axes.
      const Eigen::Matrix3d Rt = Ts.R.transpose();
      const Eigen::Vector3d f = Rt * hand.head<3>();
      const Eigen::Vector3d m = Rt * (hand.tail<3>() + (Th.p - Ts.p).cross(hand.head<3>()));
      for (int a = 0; a < 3; ++a) {
        worst_F = std::max(worst_F, std::fabs(r.force_mN[static_cast<std::size_t>(a)] * 1e-3 - f[a]));
        worst_T = std::max(worst_T, std::fabs(r.torque_uNm[static_cast<std::size_t>(a)] * 1e-6 - m[a]));
      }
    }
  }
  std::printf("optoforce round trip: worst force %.3f N (bound %.3f), torque %.4f N·m (bound %.4f)\n",
              worst_F, tol_F, worst_T, tol_T);
  EXPECT_LE(worst_F, tol_F);
  EXPECT_LE(worst_T, tol_T);
  EXPECT_EQ(st.lost_samples, 0U);
}

TEST(OptoSensor, OverloadBeyondNominalCapacity) {
  OptoSensorOptions o;
  o.noise_sigma.setZero();
  o.drift_sigma_per_sqrt_s.setZero();
  o.load_mass_kg = 0.0;
  OptoSensor s = make_opto_sensor(o);
  std::array<std::uint8_t, ft::kOptoConfig_B> cmd{};
  ft::encode_opto_config({ft::opto_speed_code(1000), 0, ft::kOptoZeroRemove}, cmd);
  static_cast<void>(opto_configure(s, cmd.data(), cmd.size()));
  ft::OptoDriverConfig cfg;
  cfg.load.mass_kg = fx::Q<16>::zero();
  ft::OptoDriverState st;
  const PoseD T;
  double t = 0.0;
  for (std::uint32_t k = 0; k < ft::kOptoBiasSamples; ++k, t += kDt_s) {
    const auto b = opto_sample(s, t, kDt_s, Vector6::Zero(), T, T);
    static_cast<void>(ft::opto_update(cfg, st, b->data(), b->size(), to_fixed(T.R)));
  }
  // 199 N on z: within the 200 N capacity; 210 N: the Fz overload bit and kSaturated.
  Vector6 w = Vector6::Zero();
  w[2] = 199.0;
  auto b = opto_sample(s, t, kDt_s, w, T, T);
  EXPECT_EQ(ft::opto_update(cfg, st, b->data(), b->size(), to_fixed(T.R)).status, wire::FtStatus::kOk);
  w[2] = 210.0;
  b = opto_sample(s, t + kDt_s, kDt_s, w, T, T);
  ft::OptoFrame f;
  ASSERT_TRUE(ft::decode_opto_frame(b->data(), b->size(), f));
  EXPECT_NE(f.status & (ft::kOptoOverloadTzBit << 3U), 0U);  // Fz: bit 7
  EXPECT_EQ(ft::opto_update(cfg, st, b->data(), b->size(), to_fixed(T.R)).status,
            wire::FtStatus::kSaturated);
}

TEST(OptoSensor, RejectsBadOptions) {
  OptoSensorOptions o;
  o.noise_sigma[0] = -1.0;
  EXPECT_THROW(static_cast<void>(make_opto_sensor(o)), std::invalid_argument);
}

}  // namespace
}  // namespace haptos::devices::optoforce
