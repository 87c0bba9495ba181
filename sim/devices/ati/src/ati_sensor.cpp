// The ATI sensor model of ati_sensor.hpp.
#include "haptos/devices/ati/ati_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "haptos/boards/ft/rdt_record.hpp"

namespace haptos::devices::ati {
namespace {

constexpr int kAxes = 6;
constexpr int kForceAxes = 3;

void require(bool ok, const std::string& what) {
  if (!ok) {
    throw std::invalid_argument("ati sensor: " + what);
  }
}

bool all_nonnegative(const Vector6& v) {
  return v.allFinite() && (v.array() >= 0.0).all();
}

// Value (N or N·m) → int32 counts, rounded to nearest; the clip to the range happens first, so a
// count never overflows for a sane counts-per-unit (checked in make_ati_sensor).
std::int32_t to_counts(double value, double counts_per_unit) {
  return static_cast<std::int32_t>(std::lround(value * counts_per_unit));
}

}  // namespace

AtiSensorModel make_ati_sensor(const model::RobotModelD& robot, const AtiSensorOptions& options) {
  require(robot.has_ft_sensor, "robot '" + robot.name + "' has no [ft_sensor] in its drive file");
  require(std::isfinite(options.counts_per_N) && options.counts_per_N > 0.0,
          "counts_per_N must be > 0");
  require(std::isfinite(options.counts_per_Nm) && options.counts_per_Nm > 0.0,
          "counts_per_Nm must be > 0");
  require(all_nonnegative(options.noise_sigma), "noise_sigma must be finite and >= 0");
  require(all_nonnegative(options.drift_sigma_per_sqrt_s),
          "drift_sigma_per_sqrt_s must be finite and >= 0");
  require(options.bias.allFinite(), "bias must be finite");
  require(std::isfinite(options.handle_mass_kg) && options.handle_mass_kg >= 0.0,
          "handle_mass_kg must be finite and >= 0");
  require(options.handle_com_sensor_m.allFinite(), "handle_com_sensor_m must be finite");
  for (std::size_t i = 0; i < options.injections.size(); ++i) {
    const AtiInjection& inj = options.injections[i];
    require(std::isfinite(inj.t_begin_s) && std::isfinite(inj.t_end_s) &&
                inj.t_end_s > inj.t_begin_s && inj.wrench_sensor.allFinite(),
            "injection " + std::to_string(i + 1) +
                ": needs finite times with end > begin and a "
                "finite wrench");
  }
  AtiSensorModel m;
  m.options = options;
  m.force_range_N = robot.ft_sensor.force_range_N;
  m.torque_range_Nm = robot.ft_sensor.torque_range_Nm;
  m.g_base_m_per_s2 = robot.g_base_m_per_s2;
  require((m.force_range_N.array() > 0.0).all() && (m.torque_range_Nm.array() > 0.0).all(),
          "the drive file's ft_sensor ranges must be > 0");
  constexpr double kMaxCount = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  require(m.force_range_N.maxCoeff() * options.counts_per_N < kMaxCount &&
              m.torque_range_Nm.maxCoeff() * options.counts_per_Nm < kMaxCount,
          "range × counts per unit exceeds an int32 count");
  return m;
}

AtiSensorState make_ati_state(const AtiSensorModel& model) {
  AtiSensorState s;
  s.rng.seed(model.options.seed);
  return s;
}

Vector6 wrench_at_sensor(const AtiSensorModel& model, const Vector6& F_hand_base,
                         const PoseD& T_base_handle, const PoseD& T_base_sensor) {
  // Moment about the sensor origin: m_s = m_h + (p_handle − p_sensor) × f (base axes), then
  // both into sensor axes.
  const Eigen::Matrix3d R_sensor_base = T_base_sensor.R.transpose();
  const Eigen::Vector3d f_base_N = F_hand_base.head<3>();
  const Eigen::Vector3d m_base_Nm =
      F_hand_base.tail<3>() + (T_base_handle.p - T_base_sensor.p).cross(f_base_N);
  Vector6 F_sensor;
  F_sensor.head<3>() = R_sensor_base * f_base_N;
  F_sensor.tail<3>() = R_sensor_base * m_base_Nm;
  if (model.options.handle_mass_kg > 0.0) {
    // The handle's weight, hanging from the sensor's tool side at its COM.
    const Eigen::Vector3d w_sensor_N =
        R_sensor_base * (model.options.handle_mass_kg * model.g_base_m_per_s2);
    F_sensor.head<3>() += w_sensor_N;
    F_sensor.tail<3>() += model.options.handle_com_sensor_m.cross(w_sensor_N);
  }
  return F_sensor;
}

AtiReading ati_sample(const AtiSensorModel& model, AtiSensorState& state, double t_s, double dt_s,
                      const Vector6& F_hand_base, const PoseD& T_base_handle,
                      const PoseD& T_base_sensor) {
  require(std::isfinite(t_s) && std::isfinite(dt_s) && dt_s >= 0.0,
          "sample time must be finite and dt >= 0");
  require(F_hand_base.allFinite(), "hand wrench is not finite");
  const AtiSensorOptions& o = model.options;
  AtiReading r;
  r.wrench_true_sensor = wrench_at_sensor(model, F_hand_base, T_base_handle, T_base_sensor);

  // Drift first, then noise: a fixed order of RNG draws keeps a seed's sequence reproducible.
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  const double sqrt_dt = std::sqrt(dt_s);
  for (int a = 0; a < kAxes; ++a) {
    state.drift(a) += o.drift_sigma_per_sqrt_s(a) * sqrt_dt * unit_normal(state.rng);
  }
  Vector6 w = r.wrench_true_sensor + o.bias + state.drift;
  for (int a = 0; a < kAxes; ++a) {
    w(a) += o.noise_sigma(a) * unit_normal(state.rng);
  }
  for (const AtiInjection& inj : o.injections) {
    if (t_s >= inj.t_begin_s && t_s < inj.t_end_s) {
      w += inj.wrench_sensor;
      r.status |= inj.status_set;
    }
  }

  bool saturated = false;
  for (int a = 0; a < kAxes; ++a) {
    const double range =
        a < kForceAxes ? model.force_range_N(a) : model.torque_range_Nm(a - kForceAxes);
    if (std::abs(w(a)) > range) {
      saturated = true;
      w(a) = std::clamp(w(a), -range, range);
    }
    r.counts[static_cast<std::size_t>(a)] =
        to_counts(w(a), a < kForceAxes ? o.counts_per_N : o.counts_per_Nm);
  }
  if (saturated) {
    r.status |= kStatusSaturation | kStatusErrorSummary;
  }
  for (int a = 0; a < kAxes; ++a) {
    r.wrench_measured(a) =
        r.counts[static_cast<std::size_t>(a)] / (a < kForceAxes ? o.counts_per_N : o.counts_per_Nm);
  }

  ++state.rdt_sequence;
  ++state.ft_sequence;
  boards::ft::RdtRecord rec;
  rec.rdt_sequence = state.rdt_sequence;
  rec.ft_sequence = state.ft_sequence;
  rec.status = r.status;
  for (std::size_t a = 0; a < boards::ft::kFtAxes; ++a) {
    rec.force_counts[a] = r.counts[a];
    rec.torque_counts[a] = r.counts[a + boards::ft::kFtAxes];
  }
  boards::ft::encode_rdt(rec, r.rdt);
  return r;
}

}  // namespace haptos::devices::ati
