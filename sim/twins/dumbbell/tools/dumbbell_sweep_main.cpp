// haptos-dumbbell-sweep: the smallest dumbbell mass and inertia the admittance loop renders stably
// (seed 000 §7.1: "simulation of small masses and inertias cause stability problems"; issue 6).
//
// One run is the closed loop the HIL scenarios exercise, in one process: the PUMA 560 in double
// precision (sim/model: M(q) q̈ + C q̇ + g + friction = τ + Jᵀ F_hand, semi-implicit Euler with
// ⌈10 kHz / rate⌉ substeps like sim/plant), the estimator's signals (encoder angles quantised to
// each drive's count, velocity by backward difference through the 20 Hz first-order low-pass, the
// F/T wrench through the 5 ms low-pass: servo_config.cpp's constants) and the firmware's dumbbell
// tool itself (fixed point, dumbbell_tool_step) at the servo rate. The hand is the sim operator's
// spring-damper (300 N/m, 10 N·s/m; rotational 5 N·m/rad, 0.3 N·m·s/rad, ASSUMPTION: a relaxed
// wrist, damping ratio 0.18 on the 10 kg dumbbell, so its own oscillation decays within the run)
// holding the handle; its reference steps by 20 mm along Y (translation test) or 0.1 rad
// about the vertical (rotation test, transverse to the axle) at 0.2 s.
//
// Stable means: the model accepts the mass (dumbbell_wire_ok), no fixed-point overflow, the handle within 5 mm of the dumbbell all run, and the
// motion dying out — the peak handle speed over the last 0.5 s of the 3 s run below half of the
// peak over the first 0.5 s after the step. The dumbbell's masses (shaft and both wheels, its
// geometry fixed, so It and I1 scale with them) are bisected on a log scale between 10 kg and 30 g
// (the parameters' floor; with this geometry the model refuses masses below 20 g, whose locked
// rolling M_r⁻¹ leaves its 4096 1/(kg·m²), so the floor is the parameters'); the table gives the
// smallest stable total mass with its transverse
// inertia It, per rate, tracking bandwidth (the coupling: tracking_mHz) and integrator substeps.
//
//   haptos-dumbbell-sweep [--rate 1000,4000] [--tracking-mHz 6000,12000] [--substeps 1,4]
#include <CLI/CLI.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "haptos/fx/status.hpp"
#include "haptos/model/crba.hpp"
#include "haptos/model/inverse_dynamics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/load_robot.hpp"
#include "haptos/model/rotation_error.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/runtime/estimator.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace {

namespace tdb = haptos::tools::dumbbell;
using haptos::model::JointVector;

constexpr double kRun_s = 3.0;
constexpr double kStep_s = 0.2;
constexpr double kStepY_m = 0.02;
constexpr double kStepYaw_rad = 0.1;
constexpr double kHandK_N_per_m = 300.0;
constexpr double kHandB_N_s_per_m = 10.0;
constexpr double kHandKr_Nm_per_rad = 5.0;
constexpr double kHandBr_Nm_s_per_rad = 0.3;
constexpr double kTrackingLimit_m = 5e-3;
constexpr double kWindow_s = 0.5;
constexpr double kDecayRatio = 0.5;
constexpr double kPlantRate_Hz = 10'000.0;
constexpr std::uint32_t kVelocityCutoff_mHz = 20'000;  // servo_config.cpp
constexpr std::uint32_t kFtTau_ns = 5'000'000;          // servo_config.cpp
constexpr double kNsPerS = 1e9;
constexpr double kMassMax_kg = 10.0;
constexpr double kMassMin_kg = 0.03;
constexpr int kBisections = 7;  // (10 kg / 30 g) ^ (1/2^7): the threshold to 4.6 %
// Mass split of the defaults (6 + 2 + 2 kg).
constexpr double kShaftShare = 0.6;
constexpr double kWheelShare = 0.2;
constexpr double kGramsPerKg = 1000.0;
constexpr double kMicro = 1e-6;
// The start pose of the scenarios (dumbbell-free.toml): the axle along the base's x axis.
constexpr double kQ0_rad[6] = {0.266, 0.906, -3.447, 0.320, 0.994, 0.0};

enum class Test { kTranslation, kRotation };

// A part's mass in the parameter's grams, at least its floor (kMassMin_g): the runs and the
// inertia reported for them use the same masses.
std::int32_t grams(double kg) {
  return std::max(tdb::kMassMin_g, static_cast<std::int32_t>(std::lround(kg * kGramsPerKg)));
}

struct Config {
  std::uint32_t rate_Hz = 1000;
  std::int32_t tracking_mHz = tdb::kTrackingDefault_mHz;
  std::int32_t substeps = 1;
};

struct Outcome {
  bool stable = false;
  double worst_tracking_m = 0.0;
};

// One closed-loop run with total dumbbell mass m_kg.
Outcome run(const haptos::model::RobotModelD& twin, const Config& cfg, Test test, double m_kg) {
  namespace rt = haptos::runtime;
  const haptos::robot::RobotModel& fm = haptos::robot::models::kPuma560;
  const double T = 1.0 / cfg.rate_Hz;
  const int substeps = static_cast<int>(std::ceil(kPlantRate_Hz / cfg.rate_Hz));
  const auto period_ns = static_cast<std::uint32_t>(std::lround(T * kNsPerS));
  const rt::QFraction alpha_v = rt::lowpass_alpha_cutoff(period_ns, kVelocityCutoff_mHz);
  const rt::QFraction alpha_f = rt::lowpass_alpha_tau(period_ns, kFtTau_ns);

  rt::ToolState state;
  rt::reset_tool_state(tdb::kDumbbellTool, state);
  // Locked wheels first: every setting is checked as a whole set (dumbbell_wire_ok), and with
  // free wheels a light wheel's rolling M_r⁻¹ leaves its format (below 0.2 kg of total mass),
  // which refused the masses of the locked-wheel runs before they were tried.
  const std::pair<std::uint16_t, std::int32_t> settings[] = {
      {tdb::kParamWheelsFree, 0},
      {tdb::kParamShaftMass_g, grams(kShaftShare * m_kg)},
      {tdb::kParamWheelMass_g, grams(kWheelShare * m_kg)},
      {tdb::kParamSurfaceZ_mm, -tdb::kSurfaceZMax_mm},  // the plane out of reach: free flight
      {tdb::kParamTracking_mHz, cfg.tracking_mHz},
      {tdb::kParamSubsteps, cfg.substeps},
  };
  Outcome out;
  for (const auto& [id, value] : settings) {
    if (!rt::set_tool_param(tdb::kDumbbellTool, state, id, value, cfg.rate_Hz)) {
      return out;  // a mass the model's formats refuse (dumbbell_wire_ok) counts as unrenderable
    }
  }

  JointVector q(6);
  for (int j = 0; j < 6; ++j) {
    q[j] = kQ0_rad[j];
  }
  JointVector qd = JointVector::Zero(6);
  JointVector q_prev_meas = q;
  haptos::model::RobotDataD d = haptos::model::make_data(twin);
  haptos::model::jacobians(twin, d, q);
  const haptos::model::PoseD T0 = d.T_base_tool;
  rt::EstimatorData est;
  haptos::robot::RobotData rd;
  rt::JointArray<rt::QTorque> tau_fx{};
  double peak_early = 0.0;
  double peak_late = 0.0;
  haptos::fx::clear_sticky();
  const int cycles = static_cast<int>(kRun_s * cfg.rate_Hz);
  for (int k = 0; k < cycles; ++k) {
    const double t = k * T;
    // Sensing: encoder quantisation, differentiated and low-passed velocity, filtered wrench.
    haptos::model::jacobians(twin, d, q);
    JointVector q_meas(6);
    for (int j = 0; j < 6; ++j) {
      const double res = std::abs(twin.drives[static_cast<std::size_t>(j)].encoder_rad_per_count);
      q_meas[j] = res > 0.0 ? std::round(q[j] / res) * res : q[j];
      const auto i = static_cast<std::size_t>(j);
      est.q_rad[i] = haptos::robot::QJointPos::from_double(q_meas[j]);
      const auto v = haptos::robot::QJointVel::from_double(
          k == 0 ? 0.0 : (q_meas[j] - q_prev_meas[j]) / T);
      est.qd_rad_per_s[i] = rt::lowpass_step(est.qd_rad_per_s[i], v, alpha_v);
      rd.q[i] = est.q_rad[i];
      rd.qd[i] = est.qd_rad_per_s[i];
    }
    q_prev_meas = q_meas;
    // The hand on the handle (base axes, about the handle).
    const Eigen::Vector3d p = d.T_base_tool.p;
    const haptos::model::Vector6 V = d.J_base_tool * qd;
    Eigen::Vector3d p_ref = T0.p;
    Eigen::Matrix3d R_ref = T0.R;
    if (t >= kStep_s) {
      if (test == Test::kTranslation) {
        p_ref.y() += kStepY_m;
      } else {
        R_ref = Eigen::AngleAxisd(kStepYaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * T0.R;
      }
    }
    const Eigen::Vector3d f = kHandK_N_per_m * (p_ref - p) - kHandB_N_s_per_m * V.head<3>();
    const Eigen::Vector3d m =
        kHandKr_Nm_per_rad * 2.0 *
            haptos::model::rotation_error(haptos::model::quaternion_from_rotation(R_ref),
                                          haptos::model::quaternion_from_rotation(d.T_base_tool.R)) -
        kHandBr_Nm_s_per_rad * V.tail<3>();
    const Eigen::Matrix3d R_sb = d.T_base_sensor.R.transpose();
    const Eigen::Vector3d f_s = R_sb * f;
    const Eigen::Vector3d m_s = R_sb * (m + (p - d.T_base_sensor.p).cross(f));
    for (std::size_t a = 0; a < 3; ++a) {
      const int ia = static_cast<int>(a);
      est.force_N[a] = rt::lowpass_step(est.force_N[a],
                                        haptos::safety::QForceN::from_double(f_s[ia]), alpha_f);
      est.torque_Nm[a] = rt::lowpass_step(
          est.torque_Nm[a], haptos::safety::QMomentNm::from_double(m_s[ia]), alpha_f);
    }
    // The firmware's cycle: FK, Jacobians, g(q) as servo_step, then the tool.
    haptos::robot::forward_kinematics(fm, rd);
    haptos::robot::jacobians(fm, rd);
    haptos::robot::gravity_torque(fm, rd);
    rt::ToolInput in;
    in.cycle = static_cast<std::uint64_t>(k);
    in.state = &est;
    in.ft_status = haptos::wire::FtStatus::kOk;
    in.robot = &fm;
    in.robot_data = &rd;
    in.rate_Hz = cfg.rate_Hz;
    in.torque_on = true;
    tau_fx = {};
    tdb::dumbbell_tool_step(in, state, tau_fx);
    Eigen::Vector3d p_target;
    for (std::size_t a = 0; a < 3; ++a) {
      p_target[static_cast<int>(a)] = state.words[tdb::kWordHandle_um + a] * kMicro;
    }
    JointVector tau(6);
    for (int j = 0; j < 6; ++j) {
      tau[j] = tau_fx[static_cast<std::size_t>(j)].to_double();
    }
    // The plant over one period.
    haptos::model::Vector6 F;
    F << f, m;
    for (int s = 0; s < substeps; ++s) {
      haptos::model::jacobians(twin, d, q);
      const JointVector ext = d.J_base_tool.transpose() * F;
      const JointVector bias =
          haptos::model::inverse_dynamics(twin, d, q, qd, JointVector::Zero(6));
      const haptos::model::JointMatrix M = haptos::model::crba(twin, d, q);
      qd += M.ldlt().solve(tau + ext - bias) * (T / substeps);
      q += qd * (T / substeps);
    }
    haptos::model::jacobians(twin, d, q);
    if (!q.allFinite() || haptos::fx::any(haptos::fx::sticky())) {
      return out;
    }
    out.worst_tracking_m = std::max(out.worst_tracking_m, (d.T_base_tool.p - p_target).norm());
    const haptos::model::Vector6 V1 = d.J_base_tool * qd;
    const double speed = test == Test::kTranslation ? V1.head<3>().norm() : V1.tail<3>().norm();
    if (t >= kStep_s && t < kStep_s + kWindow_s) {
      peak_early = std::max(peak_early, speed);
    }
    if (t >= kRun_s - kWindow_s) {
      peak_late = std::max(peak_late, speed);
    }
  }
  out.stable = out.worst_tracking_m < kTrackingLimit_m && peak_late < kDecayRatio * peak_early;
  return out;
}

// Bisects log(m) between a stable 10 kg and 30 g; returns the smallest stable mass found.
double smallest_stable_mass(const haptos::model::RobotModelD& twin, const Config& cfg, Test test) {
  if (!run(twin, cfg, test, kMassMax_kg).stable) {
    return std::nan("");
  }
  if (run(twin, cfg, test, kMassMin_kg).stable) {
    return kMassMin_kg;
  }
  double lo = std::log(kMassMin_kg);  // unstable
  double hi = std::log(kMassMax_kg);  // stable
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (run(twin, cfg, test, std::exp(mid)).stable ? hi : lo) = mid;
  }
  return std::exp(hi);
}

// It of the default geometry at total mass m (dumbbell_model.hpp's formula via the twin).
double transverse_inertia(double m_kg) {
  if (std::isnan(m_kg)) {
    return m_kg;
  }
  haptos::runtime::ToolState state;
  haptos::runtime::reset_tool_state(tdb::kDumbbellTool, state);
  state.params[tdb::kParamShaftMass_g - 1U] = grams(kShaftShare * m_kg);
  state.params[tdb::kParamWheelMass_g - 1U] = grams(kWheelShare * m_kg);
  state.params[tdb::kParamWheelsFree - 1U] = 0;  // as the runs: wheels locked
  return haptos::twins::dumbbell::params_from_wire(tdb::dumbbell_wire(state.params)).It;
}

template <class T>
std::vector<T> parse_list(const std::string& text, const char* what) {
  std::vector<T> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t comma = text.find(',', pos);
    const std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    std::size_t used = 0;
    long long v = 0;
    try {
      v = std::stoll(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw std::runtime_error(std::string("--") + what + ": '" + item + "' is not an integer");
    }
    out.push_back(static_cast<T>(v));
    if (comma == std::string::npos) {
      break;
    }
    pos = comma + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Smallest stable dumbbell mass and inertia of the admittance loop (issue 6)"};
  std::string rates = "1000,4000";
  std::string tracking = "6000,12000";
  std::string substeps = "1";
  std::string models = HAPTOS_MODELS_DIR;
  app.add_option("--rate", rates, "servo rates, Hz (1000..4000), comma separated");
  app.add_option("--tracking-mHz", tracking, "tracking bandwidths, mHz, comma separated");
  app.add_option("--substeps", substeps, "dumbbell integrator substeps, comma separated");
  app.add_option("--models-dir", models, "directory of puma560.drive.toml");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-dumbbell-sweep: %s\n", e.what());
    return 2;
  }
  try {
    const auto rate_list = parse_list<std::uint32_t>(rates, "rate");
    const auto tracking_list = parse_list<std::int32_t>(tracking, "tracking-mHz");
    const auto substep_list = parse_list<std::int32_t>(substeps, "substeps");
    for (const std::uint32_t r : rate_list) {
      if (r < 1000 || r > 4000) {
        throw std::runtime_error("--rate: " + std::to_string(r) + " Hz is outside 1000..4000");
      }
    }
    const haptos::model::RobotModelD twin =
        haptos::model::load_robot(models + "/puma560.drive.toml");
    std::printf("| rate Hz | tracking Hz | substeps | smallest stable mass kg | its It kg·m² | "
                "smallest stable It kg·m² (rotation) | its mass kg |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    for (const std::uint32_t r : rate_list) {
      for (const std::int32_t f : tracking_list) {
        for (const std::int32_t n : substep_list) {
          const Config cfg{r, f, n};
          const double m_t = smallest_stable_mass(twin, cfg, Test::kTranslation);
          const double m_r = smallest_stable_mass(twin, cfg, Test::kRotation);
          std::printf("| %u | %.1f | %d | %.3g | %.3g | %.3g | %.3g |\n", r, f * 1e-3, n, m_t,
                      transverse_inertia(m_t), transverse_inertia(m_r), m_r);
          std::fflush(stdout);
        }
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-dumbbell-sweep: %s\n", e.what());
    return 2;
  }
  return 0;
}
