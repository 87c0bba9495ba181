// The OptoForce HEX-E v1 on the UR5e's flange with the handle on it (seed 002 §5.4, Fig. 5.3), as
// the sim board sees it, at its General DAQ protocol (devices.md §2, boards/ft optoforce.hpp):
//
//   w_meas = w_hand + w_load(R) + b0 + d(t) + n,  counts = round(w_meas * counts_nc / nc), int16
//   w_hand  the hand's wrench on the handle moved to the sensing origin, sensor axes
//   w_load  the weight of the sensor's tool side and the handle (mass m, centre c in the sensing
//           frame): f = m R_sᵀ g, m = c x f (quasi-static, as the ATI model)
//   b0      the inherent offset (per axis); d(t) random-walk drift (σ_d √t); n white noise (σ)
// Status: the overload bit of every axis whose |counts| reaches the nominal-capacity count
// (bits 4..9, devices.md §2.4); counts saturate at int16. Samples come at the configured rate
// (the config command's speed code, default 100 Hz); a zero command (255) tares the current
// reading, 0 removes the tare. Random numbers: std::mt19937_64 from a seed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "haptos/boards/ft/optoforce.hpp"
#include "haptos/model/types.hpp"

namespace haptos::devices::optoforce {

using model::PoseD;
using model::Vector6;

// Noise σ per sample, ASSUMPTION: one count of the force axes (0.1 N at 10 counts/N) and of the
// torque axes (1 mN·m) — devices.md §2.8: the HEX-E's noise is not published.
inline constexpr double kDefaultNoiseForce_N = 0.1;
inline constexpr double kDefaultNoiseTorque_Nm = 0.001;
// Drift, ASSUMPTION: seed 002 §5.4 found a calibration good for about 4 h; 0.02 N/√s and
// 2e-4 N·m/√s random walk (0.15 N after a minute).
inline constexpr double kDefaultDriftForce_N_per_sqrt_s = 0.02;
inline constexpr double kDefaultDriftTorque_Nm_per_sqrt_s = 2e-4;

struct OptoSensorOptions {
  boards::ft::OptoSensitivity sensitivity{};
  double load_mass_kg = 0.325;                          // as boards/ft OptoLoad
  Eigen::Vector3d load_com_sensor_m{0.0, 0.0, 0.035};   // in the sensing frame
  Eigen::Vector3d g_base_m_per_s2{0.0, 0.0, -9.81};
  Vector6 offset = Vector6::Zero();                     // b0, [N; N·m]
  Vector6 noise_sigma = (Vector6() << kDefaultNoiseForce_N, kDefaultNoiseForce_N,
                         kDefaultNoiseForce_N, kDefaultNoiseTorque_Nm, kDefaultNoiseTorque_Nm,
                         kDefaultNoiseTorque_Nm).finished();
  Vector6 drift_sigma_per_sqrt_s =
      (Vector6() << kDefaultDriftForce_N_per_sqrt_s, kDefaultDriftForce_N_per_sqrt_s,
       kDefaultDriftForce_N_per_sqrt_s, kDefaultDriftTorque_Nm_per_sqrt_s,
       kDefaultDriftTorque_Nm_per_sqrt_s, kDefaultDriftTorque_Nm_per_sqrt_s)
          .finished();
  std::uint64_t seed = 1;
};

struct OptoSensor {
  OptoSensorOptions options;
  std::mt19937_64 rng;
  Vector6 drift = Vector6::Zero();
  Vector6 tare = Vector6::Zero();
  bool tare_pending = false;  // a zero command came: the next sample is the tare
  std::uint16_t counter = 0;
  boards::ft::OptoConfigCommand config{};
  double next_sample_s = 0.0;
};

// Throws std::invalid_argument (one line) for a negative σ or mass, or a zero count at capacity.
[[nodiscard]] OptoSensor make_opto_sensor(const OptoSensorOptions& options);

// The 9-byte config command: applies speed/filter/zero and returns the 7-byte reply (err 0, or 1
// for a malformed command or an unknown code).
[[nodiscard]] std::array<std::uint8_t, boards::ft::kOptoReply_B> opto_configure(
    OptoSensor& s, const std::uint8_t* cmd, std::size_t n);

// The measured wrench (before quantisation) for the hand's wrench on the handle (base axes, about
// the handle origin), at the sensor and handle poses; advances the drift by dt_s.
[[nodiscard]] Vector6 opto_measured(OptoSensor& s, double dt_s, const Vector6& F_hand_base,
                                    const PoseD& T_base_handle, const PoseD& T_base_sensor);

// One frame at t_s when a sample is due at the configured rate (none when stopped or not due).
[[nodiscard]] std::optional<std::array<std::uint8_t, boards::ft::kOptoFrame_B>> opto_sample(
    OptoSensor& s, double t_s, double dt_s, const Vector6& F_hand_base, const PoseD& T_base_handle,
    const PoseD& T_base_sensor);

}  // namespace haptos::devices::optoforce
