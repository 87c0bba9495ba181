#include "haptos/devices/optoforce/optoforce_sensor.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace haptos::devices::optoforce {
namespace {

constexpr double kMilli = 1e-3;
constexpr double kInt16Max = std::numeric_limits<std::int16_t>::max();
constexpr double kInt16Min = std::numeric_limits<std::int16_t>::min();
constexpr std::uint8_t kReplyOk = 0;
constexpr std::uint8_t kReplyRejected = 1;

}  // namespace

OptoSensor make_opto_sensor(const OptoSensorOptions& o) {
  if ((o.noise_sigma.array() < 0.0).any() || (o.drift_sigma_per_sqrt_s.array() < 0.0).any()) {
    throw std::invalid_argument("optoforce: noise and drift sigma must be >= 0");
  }
  if (o.load_mass_kg < 0.0) {
    throw std::invalid_argument("optoforce: load_mass_kg must be >= 0");
  }
  for (std::size_t a = 0; a < boards::ft::kOptoAxes; ++a) {
    if (o.sensitivity.counts_nc[a] <= 0 || o.sensitivity.capacity_milli[a] <= 0) {
      throw std::invalid_argument("optoforce: counts and capacity at nominal capacity must be > 0");
    }
  }
  OptoSensor s{o, std::mt19937_64(o.seed)};
  return s;
}

std::array<std::uint8_t, boards::ft::kOptoReply_B> opto_configure(OptoSensor& s,
                                                                  const std::uint8_t* cmd,
                                                                  std::size_t n) {
  std::array<std::uint8_t, boards::ft::kOptoReply_B> reply{};
  boards::ft::OptoConfigCommand c;
  const bool ok = boards::ft::decode_opto_config(cmd, n, c) && c.filter <= boards::ft::kOptoFilterMax &&
                  (c.zero == boards::ft::kOptoZeroTare || c.zero == boards::ft::kOptoZeroRemove);
  if (ok) {
    s.config = c;
    s.tare_pending = c.zero == boards::ft::kOptoZeroTare;
    if (c.zero == boards::ft::kOptoZeroRemove) {
      s.tare.setZero();
    }
  }
  boards::ft::encode_opto_reply(ok ? kReplyOk : kReplyRejected, reply);
  return reply;
}

Vector6 opto_measured(OptoSensor& s, double dt_s, const Vector6& F_hand_base,
                      const PoseD& T_base_handle, const PoseD& T_base_sensor) {
  const OptoSensorOptions& o = s.options;
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix3d Rt = T_base_sensor.R.transpose();
  Vector6 w;
  w.head<3>() = Rt * F_hand_base.head<3>();
  w.tail<3>() = Rt * (F_hand_base.tail<3>() +
                      (T_base_handle.p - T_base_sensor.p).cross(F_hand_base.head<3>()));
  const Eigen::Vector3d f_load = o.load_mass_kg * (Rt * o.g_base_m_per_s2);
  w.head<3>() += f_load;
  w.tail<3>() += o.load_com_sensor_m.cross(f_load);
  for (int a = 0; a < 6; ++a) {
    s.drift[a] += o.drift_sigma_per_sqrt_s[a] * std::sqrt(dt_s) * normal(s.rng);
    w[a] += o.offset[a] + s.drift[a] + o.noise_sigma[a] * normal(s.rng);
  }
  return w;
}

std::optional<std::array<std::uint8_t, boards::ft::kOptoFrame_B>> opto_sample(
    OptoSensor& s, double t_s, double dt_s, const Vector6& F_hand_base, const PoseD& T_base_handle,
    const PoseD& T_base_sensor) {
  Vector6 w = opto_measured(s, dt_s, F_hand_base, T_base_handle, T_base_sensor);
  if (s.tare_pending) {
    s.tare = w;
    s.tare_pending = false;
  }
  w -= s.tare;
  if (s.config.speed == 0 || t_s + 1e-12 < s.next_sample_s) {
    return std::nullopt;
  }
  s.next_sample_s = t_s + static_cast<double>(s.config.speed) / boards::ft::kOptoBaseRate_Hz;
  boards::ft::OptoFrame f;
  f.counter = s.counter++;
  const boards::ft::OptoSensitivity& sens = s.options.sensitivity;
  for (std::size_t a = 0; a < boards::ft::kOptoAxes; ++a) {
    const double per_unit = sens.counts_nc[a] / (sens.capacity_milli[a] * kMilli);
    const double c = std::round(w[static_cast<Eigen::Index>(a)] * per_unit);
    f.counts[a] = static_cast<std::int16_t>(std::fmin(kInt16Max, std::fmax(kInt16Min, c)));
    if (std::fabs(c) >= sens.counts_nc[a]) {
      // Bits 4..9 are Tz Ty Tx Fz Fy Fx: axis a (Fx = 0) is bit 9 - a.
      f.status = static_cast<std::uint16_t>(f.status | (boards::ft::kOptoOverloadTzBit << (5U - a)));
    }
  }
  std::array<std::uint8_t, boards::ft::kOptoFrame_B> bytes{};
  boards::ft::encode_opto_frame(f, bytes);
  return bytes;
}

}  // namespace haptos::devices::optoforce
