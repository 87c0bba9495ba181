// The ATI six-axis F/T transducer between the PUMA's flange and the handle (seed 000 §6.3), as the
// sim board sees it: the true wrench the hand transmits through the sensor, in the sensing frame,
// plus bias, drift, noise, injected spikes/overloads and saturation, delivered as the 36-byte Net
// F/T RDT record (devices.md §3.1) the firmware's boards/ft parser reads.
//
// Model (each number stated where it is defined below):
//   w_meas = clip(w_true + b0 + d(t) + n + spikes(t), ±range)
//   w_true = the hand's wrench on the handle moved to the sensor origin, sensor axes, plus the
//            handle's weight when handle_mass_kg > 0 (quasi-static: the handle's inertial forces
//            m·a are neglected — below 0.1 N for a 0.2 kg handle at the 0.5 m/s² of slow haptic
//            motion). Default handle mass 0: the wrench is the hand's only.
//   b0     = a constant bias (the strain gauges' offset the firmware tares, RDT command 0x0042)
//   d(t)   = random-walk drift, σ_d √t per axis
//   n      = white noise, σ per axis, per sample
// Saturation: any axis with |w| above its calibrated range (the drive file's ft_sensor ranges:
// 133.4 N x/y, 266.9 N z, 11.3 N·m) is clipped to the range and the status word gets bit 17
// (transducer saturation) and bit 31 (error summary, which ATI sets with any error; devices.md
// §3.1, §3.3). Random numbers: std::mt19937_64 from a seed, normal deviates by
// std::normal_distribution — deterministic for a given seed on one standard library.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "haptos/model/robot_model.hpp"
#include "haptos/model/types.hpp"

namespace haptos::devices::ati {

using model::PoseD;
using model::Vector6;

// Net F/T counts per unit: 1e6 counts per N and per N·m, the common configuration (devices.md §3.1
// says read cfgcpf/cfgcpt rather than assume; the sim board and the firmware's config must agree).
inline constexpr double kDefaultCountsPerN = 1.0e6;
inline constexpr double kDefaultCountsPerNm = 1.0e6;
// Noise σ per sample. ASSUMPTION: one resolution step of an ATI Delta-class transducer, 1/16 N
// force and 1/1333 N·m torque (ATI's published Delta SI-330-30 resolution; the thesis' sensor model
// is unidentified, robot-models.md §4) — the thesis found this noise large enough to need a first-
// order filter (seed 000 §6.3).
inline constexpr double kDefaultNoiseForce_N = 1.0 / 16.0;
inline constexpr double kDefaultNoiseTorque_Nm = 1.0 / 1333.0;
// Drift: random walk σ per √s. ASSUMPTION: 0.01 N/√s and 0.0005 N·m/√s, i.e. about 0.08 N after a
// 60 s run, the order of the thermal drift strain-gauge sensors show in the first minutes.
inline constexpr double kDefaultDriftForce_N_per_sqrt_s = 0.01;
inline constexpr double kDefaultDriftTorque_Nm_per_sqrt_s = 0.0005;

// Status word bits (devices.md §3.1).
inline constexpr std::uint32_t kStatusErrorSummary = 1U << 31U;
inline constexpr std::uint32_t kStatusSaturation = 1U << 17U;
inline constexpr std::uint32_t kStatusMonitorLatched = 1U << 16U;

// Size of one RDT record (devices.md §3.1).
inline constexpr std::size_t kRdtRecord_B = 36;
using RdtBytes = std::array<std::uint8_t, kRdtRecord_B>;

// [t_begin_s, t_end_s): a wrench added to the sensor output (sensor axes, [f N; m N·m]) — a spike
// when short, an overload when beyond the range — and status bits forced on (e.g. a fault code).
struct AtiInjection {
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  Vector6 wrench_sensor = Vector6::Zero();
  std::uint32_t status_set = 0;
};

struct AtiSensorOptions {
  double counts_per_N = kDefaultCountsPerN;
  double counts_per_Nm = kDefaultCountsPerNm;
  Vector6 noise_sigma =
      (Vector6() << kDefaultNoiseForce_N, kDefaultNoiseForce_N, kDefaultNoiseForce_N,
       kDefaultNoiseTorque_Nm, kDefaultNoiseTorque_Nm, kDefaultNoiseTorque_Nm)
          .finished();
  Vector6 bias = Vector6::Zero();  // constant offset, sensor axes
  Vector6 drift_sigma_per_sqrt_s =
      (Vector6() << kDefaultDriftForce_N_per_sqrt_s, kDefaultDriftForce_N_per_sqrt_s,
       kDefaultDriftForce_N_per_sqrt_s, kDefaultDriftTorque_Nm_per_sqrt_s,
       kDefaultDriftTorque_Nm_per_sqrt_s, kDefaultDriftTorque_Nm_per_sqrt_s)
          .finished();
  double handle_mass_kg = 0.0;
  Eigen::Vector3d handle_com_sensor_m = Eigen::Vector3d::Zero();  // in the sensing frame
  std::uint64_t seed = 1;
  std::vector<AtiInjection> injections;
};

struct AtiSensorModel {
  AtiSensorOptions options;
  Eigen::Vector3d force_range_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_range_Nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d g_base_m_per_s2 = Eigen::Vector3d::Zero();
};

// From the robot's F/T sensor entry (ranges) and gravity. Throws std::invalid_argument (one line)
// when the robot has no F/T sensor or an option is out of range (negative σ, counts ≤ 0, an
// injection with t_end < t_begin).
[[nodiscard]] AtiSensorModel make_ati_sensor(const model::RobotModelD& robot,
                                             const AtiSensorOptions& options);

struct AtiSensorState {
  std::mt19937_64 rng;
  Vector6 drift = Vector6::Zero();
  std::uint32_t rdt_sequence = 0;  // +1 per record
  std::uint32_t ft_sequence = 0;   // +1 per internal sample
};
[[nodiscard]] AtiSensorState make_ati_state(const AtiSensorModel& model);

struct AtiReading {
  Vector6 wrench_true_sensor = Vector6::Zero();  // before bias, drift, noise, injections
  Vector6 wrench_measured = Vector6::Zero();     // what the counts say (clipped)
  std::array<std::int32_t, 6> counts{};          // Fx Fy Fz Tx Ty Tz
  std::uint32_t status = 0;
  RdtBytes rdt{};  // the record, big-endian (boards/ft encode_rdt)
};

// The hand's wrench on the handle ([f; m], base axes, about the handle origin — what sim/operator
// returns) in the sensing frame about its origin, plus the handle's weight (see above).
[[nodiscard]] Vector6 wrench_at_sensor(const AtiSensorModel& model, const Vector6& F_hand_base,
                                       const PoseD& T_base_handle, const PoseD& T_base_sensor);

// One sample at time t_s, dt_s after the previous one (drift step; 0 for the first). Advances the
// RNG and the sequence counters.
[[nodiscard]] AtiReading ati_sample(const AtiSensorModel& model, AtiSensorState& state, double t_s,
                                    double dt_s, const Vector6& F_hand_base,
                                    const PoseD& T_base_handle, const PoseD& T_base_sensor);

}  // namespace haptos::devices::ati
