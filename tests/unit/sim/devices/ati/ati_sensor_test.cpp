// The ATI sensor model: statistics, saturation, frames, injections, determinism, RDT bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "haptos/boards/ft/rdt_record.hpp"
#include "haptos/devices/ati/ati_sensor.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/load_robot.hpp"
#include "haptos/model/robot_data.hpp"

namespace haptos::devices::ati {
namespace {

constexpr double kServoPeriod_s = 1.0e-3;

const model::RobotModelD& puma() {
  static const model::RobotModelD robot =
      model::load_robot(std::filesystem::path(HAPTOS_MODELS_DIR) / "puma560.drive.toml");
  return robot;
}

AtiSensorOptions quiet_options() {
  AtiSensorOptions o;
  o.noise_sigma.setZero();
  o.drift_sigma_per_sqrt_s.setZero();
  return o;
}

Vector6 wrench(double fx, double fy, double fz, double mx, double my, double mz) {
  Vector6 w;
  w << fx, fy, fz, mx, my, mz;
  return w;
}

// White noise, no drift: over N = 20000 samples of a zero wrench the mean per axis is within
// 5 σ/√N of 0 and the sample σ within 5 % of the stated σ (the standard error of a sample σ is
// σ/√(2N) = 0.5 %). Count quantization (1e-6 N) is negligible against σ = 1/16 N.
TEST(AtiSensor, NoiseStatisticsMatchStatedSigma) {
  AtiSensorOptions o;
  o.drift_sigma_per_sqrt_s.setZero();
  const AtiSensorModel m = make_ati_sensor(puma(), o);
  AtiSensorState s = make_ati_state(m);
  constexpr int kN = 20000;
  Vector6 sum = Vector6::Zero();
  Vector6 sum_sq = Vector6::Zero();
  for (int i = 0; i < kN; ++i) {
    const AtiReading r =
        ati_sample(m, s, i * kServoPeriod_s, kServoPeriod_s, Vector6::Zero(), PoseD{}, PoseD{});
    sum += r.wrench_measured;
    sum_sq += r.wrench_measured.cwiseProduct(r.wrench_measured);
    ASSERT_EQ(r.status, 0U);
  }
  const Vector6 mean = sum / kN;
  for (int a = 0; a < 6; ++a) {
    const double sigma = o.noise_sigma(a);
    const double sd = std::sqrt(sum_sq(a) / kN - mean(a) * mean(a));
    EXPECT_LT(std::abs(mean(a)), 5.0 * sigma / std::sqrt(kN)) << "axis " << a;
    EXPECT_NEAR(sd, sigma, 0.05 * sigma) << "axis " << a;
  }
}

// Random-walk drift: across 400 seeds the variance of the drift after 5 s is σ_d² t within 25 %
// (the relative standard error of a variance from 400 samples is √(2/400) = 7 %).
TEST(AtiSensor, DriftIsRandomWalkWithStatedRate) {
  AtiSensorOptions o;
  o.noise_sigma.setZero();
  constexpr int kRuns = 400;
  constexpr int kSteps = 5000;  // 5 s
  double sum_sq_fx = 0.0;
  double sum_sq_tz = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    o.seed = 1000U + static_cast<std::uint64_t>(run);
    const AtiSensorModel m = make_ati_sensor(puma(), o);
    AtiSensorState s = make_ati_state(m);
    for (int i = 0; i < kSteps; ++i) {
      static_cast<void>(
          ati_sample(m, s, i * kServoPeriod_s, kServoPeriod_s, Vector6::Zero(), PoseD{}, PoseD{}));
    }
    sum_sq_fx += s.drift(0) * s.drift(0);
    sum_sq_tz += s.drift(5) * s.drift(5);
  }
  const double t_s = kSteps * kServoPeriod_s;
  const double var_fx = kDefaultDriftForce_N_per_sqrt_s * kDefaultDriftForce_N_per_sqrt_s * t_s;
  const double var_tz = kDefaultDriftTorque_Nm_per_sqrt_s * kDefaultDriftTorque_Nm_per_sqrt_s * t_s;
  EXPECT_NEAR(sum_sq_fx / kRuns, var_fx, 0.25 * var_fx);
  EXPECT_NEAR(sum_sq_tz / kRuns, var_tz, 0.25 * var_tz);
}

// Beyond the calibrated range (266.9 N in z, 11.3 N·m) the axis is clipped to the range and the
// status word has bits 17 + 31, which boards/ft maps to FtStatus::kSaturated; within range, 0/kOk.
TEST(AtiSensor, SaturationClipsAndFlagsStatus) {
  const AtiSensorModel m = make_ati_sensor(puma(), quiet_options());
  AtiSensorState s = make_ati_state(m);
  const AtiReading ok =
      ati_sample(m, s, 0.0, 0.0, wrench(100.0, -100.0, 250.0, 0.0, 0.0, 11.0), PoseD{}, PoseD{});
  EXPECT_EQ(ok.status, 0U);
  EXPECT_EQ(boards::ft::ft_status_of(ok.status), wire::FtStatus::kOk);
  EXPECT_NEAR(ok.wrench_measured(2), 250.0, 1e-6);

  const AtiReading over = ati_sample(m, s, 0.0, kServoPeriod_s,
                                     wrench(0.0, 0.0, -300.0, 0.0, 12.0, 0.0), PoseD{}, PoseD{});
  EXPECT_EQ(over.status, kStatusSaturation | kStatusErrorSummary);
  EXPECT_EQ(boards::ft::ft_status_of(over.status), wire::FtStatus::kSaturated);
  EXPECT_NEAR(over.wrench_measured(2), -266.9, 1e-6);
  EXPECT_NEAR(over.wrench_measured(4), 11.3, 1e-6);
  EXPECT_EQ(over.counts[2], -266900000);
}

// A known wrench through a known geometry: sensor frame turned +90° about z, the handle 0.1 m
// along the sensor's z. A hand force (10, 0, 0) N in base axes is (0, −10, 0) N in sensor axes,
// and its moment about the sensor origin, (0, 0, 0.1) m × (10, 0, 0) N = (0, 1, 0) N·m in base
// axes, is (1, 0, 0) N·m in sensor axes. A 0.5 kg handle adds its weight, −4.905 N along base z.
TEST(AtiSensor, WrenchMovedIntoSensorFrame) {
  AtiSensorOptions o = quiet_options();
  const AtiSensorModel m = make_ati_sensor(puma(), o);
  const PoseD T_base_sensor{
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
      Eigen::Vector3d(0.3, 0.2, 0.5)};
  const PoseD T_base_handle{T_base_sensor.R, T_base_sensor.p + Eigen::Vector3d(0.0, 0.0, 0.1)};
  const Vector6 F =
      wrench_at_sensor(m, wrench(10.0, 0.0, 0.0, 0.0, 0.0, 0.0), T_base_handle, T_base_sensor);
  EXPECT_LT((F - wrench(0.0, -10.0, 0.0, 1.0, 0.0, 0.0)).norm(), 1e-12);

  o.handle_mass_kg = 0.5;
  o.handle_com_sensor_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  const AtiSensorModel heavy = make_ati_sensor(puma(), o);
  const Vector6 W = wrench_at_sensor(heavy, Vector6::Zero(), PoseD{}, PoseD{});
  EXPECT_LT((W - wrench(0.0, 0.0, -0.5 * 9.81, 0.0, 0.0, 0.0)).norm(), 1e-12);
}

// On the PUMA (drive file: handle 0.10 m beyond the sensing frame on z6): a hand force
// perpendicular to z6 gives a sensor moment of |f| × 0.10 m, and the force keeps its magnitude.
TEST(AtiSensor, PumaHandleLeverArm) {
  const AtiSensorModel m = make_ati_sensor(puma(), quiet_options());
  model::RobotDataD d = model::make_data(puma());
  model::JointVector q(6);
  q << 0.2, 0.9, -1.2, 0.3, 0.5, 0.2;
  model::forward_kinematics(puma(), d, q);
  const Eigen::Vector3d x6_base = d.T_base_sensor.R.col(0);
  Vector6 F_hand = Vector6::Zero();
  F_hand.head<3>() = 20.0 * x6_base;
  const Vector6 F = wrench_at_sensor(m, F_hand, d.T_base_tool, d.T_base_sensor);
  EXPECT_NEAR(F.head<3>().norm(), 20.0, 1e-12);
  EXPECT_NEAR(F(0), 20.0, 1e-12);
  EXPECT_NEAR(F.tail<3>().norm(), 20.0 * 0.10, 1e-12);
  EXPECT_NEAR(F(4), 20.0 * 0.10, 1e-12);  // z × x = y
}

// Injections add in their interval only, with their status bits; an overload injection saturates.
TEST(AtiSensor, InjectedSpikesAndOverloads) {
  AtiSensorOptions o = quiet_options();
  o.injections = {AtiInjection{0.010, 0.012, wrench(0.0, 30.0, 0.0, 0.0, 0.0, 0.0), 0U},
                  AtiInjection{0.020, 0.030, wrench(500.0, 0.0, 0.0, 0.0, 0.0, 0.0), 0U},
                  AtiInjection{0.040, 0.041, Vector6::Zero(), 1U << 28U}};
  const AtiSensorModel m = make_ati_sensor(puma(), o);
  AtiSensorState s = make_ati_state(m);
  const Vector6 F_hand = wrench(5.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  auto at = [&](double t_s) {
    return ati_sample(m, s, t_s, kServoPeriod_s, F_hand, PoseD{}, PoseD{});
  };
  EXPECT_NEAR(at(0.009).wrench_measured(1), 0.0, 1e-6);
  EXPECT_NEAR(at(0.011).wrench_measured(1), 30.0, 1e-6);
  EXPECT_NEAR(at(0.012).wrench_measured(1), 0.0, 1e-6);
  const AtiReading overload = at(0.025);
  EXPECT_NEAR(overload.wrench_measured(0), 133.4, 1e-6);
  EXPECT_EQ(boards::ft::ft_status_of(overload.status), wire::FtStatus::kSaturated);
  EXPECT_EQ(boards::ft::ft_status_of(at(0.0405).status), wire::FtStatus::kFault);
  EXPECT_EQ(at(0.05).status, 0U);
}

// The same seed gives the same bytes; another seed other noise. Sequences count up by one.
TEST(AtiSensor, DeterministicForSeedAndRdtDecodes) {
  AtiSensorOptions o;
  o.bias = wrench(0.5, -0.2, 1.0, 0.01, 0.0, -0.02);
  const AtiSensorModel m = make_ati_sensor(puma(), o);
  o.seed = 2;
  const AtiSensorModel other = make_ati_sensor(puma(), o);
  AtiSensorState a = make_ati_state(m);
  AtiSensorState b = make_ati_state(m);
  AtiSensorState c = make_ati_state(other);
  const Vector6 F_hand = wrench(3.0, 4.0, -5.0, 0.1, 0.2, 0.3);
  int differing = 0;
  for (int i = 0; i < 100; ++i) {
    const double t_s = i * kServoPeriod_s;
    const AtiReading ra = ati_sample(m, a, t_s, kServoPeriod_s, F_hand, PoseD{}, PoseD{});
    const AtiReading rb = ati_sample(m, b, t_s, kServoPeriod_s, F_hand, PoseD{}, PoseD{});
    const AtiReading rc = ati_sample(other, c, t_s, kServoPeriod_s, F_hand, PoseD{}, PoseD{});
    ASSERT_EQ(ra.rdt, rb.rdt) << "sample " << i;
    differing += ra.rdt != rc.rdt ? 1 : 0;

    boards::ft::RdtRecord rec;
    ASSERT_TRUE(boards::ft::decode_rdt(ra.rdt.data(), ra.rdt.size(), rec));
    EXPECT_EQ(rec.rdt_sequence, static_cast<std::uint32_t>(i + 1));
    EXPECT_EQ(rec.ft_sequence, static_cast<std::uint32_t>(i + 1));
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(rec.force_counts[k], ra.counts[k]);
      EXPECT_EQ(rec.torque_counts[k], ra.counts[k + 3]);
    }
    // Bias shows up in the counts (1e6 per N): measured ≈ true + bias within 6 σ of noise.
    EXPECT_NEAR(rec.force_counts[2] / kDefaultCountsPerN, -5.0 + 1.0, 6.0 * kDefaultNoiseForce_N);
  }
  EXPECT_EQ(differing, 100);
}

TEST(AtiSensor, RejectsBadOptions) {
  AtiSensorOptions o;
  o.noise_sigma(3) = -1.0;
  EXPECT_THROW(static_cast<void>(make_ati_sensor(puma(), o)), std::invalid_argument);
  o = AtiSensorOptions{};
  o.counts_per_N = 0.0;
  EXPECT_THROW(static_cast<void>(make_ati_sensor(puma(), o)), std::invalid_argument);
  o = AtiSensorOptions{};
  o.injections = {AtiInjection{1.0, 0.5, Vector6::Zero(), 0U}};
  EXPECT_THROW(static_cast<void>(make_ati_sensor(puma(), o)), std::invalid_argument);
  model::RobotModelD no_sensor = puma();
  no_sensor.has_ft_sensor = false;
  EXPECT_THROW(static_cast<void>(make_ati_sensor(no_sensor, AtiSensorOptions{})),
               std::invalid_argument);
}

}  // namespace
}  // namespace haptos::devices::ati
