// haptos-dumbbell-sweep's closed-loop run (dumbbell_sweep.hpp; the model of one run and what
// counts as stable: dumbbell_sweep_main.cpp's header).
#include "dumbbell_sweep.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "haptos/app/servo_config.hpp"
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
#include "haptos/safety/command_shaping.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/twins/dumbbell/dumbbell_model.hpp"

namespace haptos::twins::dumbbell::sweep {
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
constexpr std::uint32_t kFtTau_ns = 5'000'000;         // servo_config.cpp
constexpr double kNsPerS = 1e9;
// Mass split of the defaults (6 + 2 + 2 kg).
constexpr double kShaftShare = 0.6;
constexpr double kWheelShare = 0.2;
constexpr double kGramsPerKg = 1000.0;
constexpr double kMicro = 1e-6;
// The angular jerk bound of --jerk-m-per-s3 is j over the default wheel radius: the wheel rim's
// linear jerk about the axle's centre, the handle's reach for the wrist joints.
constexpr double kJerkLever_m = 0.1;
// The start pose of dumbbell-free.toml (the handle at (0.695, 0.039, 0.966) m, every joint
// >= 0.28 rad inside its soft limits). The sweep's pose before session 6, (0.266, 0.906, -3.447,
// 0.320, 0.994, 0), had q2 beyond its hard limit: the supervisor faults there at once (HIL).
constexpr double kQ0_rad[6] = {0.341, -0.400, 0.143, -0.351, -1.0, 0.0};

// A part's mass in the parameter's grams, at least its floor (kMassMin_g): the runs and the
// inertia reported for them use the same masses.
std::int32_t grams(double kg) {
  return std::max(tdb::kMassMin_g, static_cast<std::int32_t>(std::lround(kg * kGramsPerKg)));
}

std::int32_t millimetres(std::int32_t default_mm, double scale) {
  return std::max(tdb::kLengthMin_mm, static_cast<std::int32_t>(std::lround(default_mm * scale)));
}

// v moved towards target by at most step (Euclidean norm): the shaped input of --jerk-m-per-s3.
Eigen::Vector3d step_towards(const Eigen::Vector3d& v, const Eigen::Vector3d& target, double step) {
  const Eigen::Vector3d d = target - v;
  const double n = d.norm();
  return n <= step ? target : Eigen::Vector3d(v + d * (step / n));
}

}  // namespace

const char* failure_name(Failure f) {
  switch (f) {
    case Failure::kNone:
      return "-";
    case Failure::kRefused:
      return "refused by the format";
    case Failure::kOverflow:
      return "fixed-point overflow";
    case Failure::kOverSpeed:
      return "joint over-speed";
    case Failure::kJointLimit:
      return "joint hard limit";
    case Failure::kTracking:
      return "tracking > 5 mm";
    case Failure::kNoDecay:
      return "oscillation not decaying";
  }
  return "?";
}

Outcome run(const haptos::model::RobotModelD& twin, const Config& cfg, Test test,
            const Dumbbell& db) {
  namespace rt = haptos::runtime;
  const haptos::robot::RobotModel& fm = haptos::robot::models::kPuma560;
  const double T = 1.0 / cfg.rate_Hz;
  const int substeps = static_cast<int>(std::ceil(kPlantRate_Hz / cfg.rate_Hz));
  const auto period_ns = static_cast<std::uint32_t>(std::lround(T * kNsPerS));
  const rt::QFraction alpha_v = rt::lowpass_alpha_cutoff(period_ns, kVelocityCutoff_mHz);
  const rt::QFraction alpha_f = rt::lowpass_alpha_tau(period_ns, kFtTau_ns);

  haptos::app::AppOptions options;
  options.rate_Hz = cfg.rate_Hz;
  options.tool_id = tdb::kDumbbellTool.id;
  rt::ServoModel servo;
  if (!haptos::app::build_servo_model(options, servo)) {
    throw std::runtime_error("no servo model for " + std::to_string(cfg.rate_Hz) + " Hz");
  }
  haptos::safety::SafetyLimits limits = servo.limits;
  for (std::size_t j = 0; j < limits.n_joints; ++j) {
    auto& rate = limits.joints[j].tau_rate_max_Nm_per_s;
    rate = haptos::safety::QTorqueRate::from_double(rate.to_double() * kShippedRiseTime_ms /
                                                    cfg.rise_time_ms);
  }
  const double df_max_N = db.m_kg * cfg.jerk_m_per_s3 * T;
  const double dm_max_Nm = transverse_inertia(db) * cfg.jerk_m_per_s3 / kJerkLever_m * T;
  Eigen::Vector3d f_shaped = Eigen::Vector3d::Zero();
  Eigen::Vector3d m_shaped = Eigen::Vector3d::Zero();

  rt::ToolState state;
  rt::reset_tool_state(tdb::kDumbbellTool, state);
  // Locked wheels first: every setting is checked as a whole set (dumbbell_wire_ok), and with
  // free wheels a light wheel's rolling M_r⁻¹ leaves its format (below 0.2 kg of total mass),
  // which refused the masses of the locked-wheel runs before they were tried.
  const std::pair<std::uint16_t, std::int32_t> settings[] = {
      {tdb::kParamWheelsFree, 0},
      {tdb::kParamShaftMass_g, grams(kShaftShare * db.m_kg)},
      {tdb::kParamWheelMass_g, grams(kWheelShare * db.m_kg)},
      {tdb::kParamShaftRadius_mm, millimetres(tdb::kShaftRadiusDefault_mm, db.scale)},
      {tdb::kParamShaftLength_mm, millimetres(tdb::kShaftLengthDefault_mm, db.scale)},
      {tdb::kParamWheelRadius_mm, millimetres(tdb::kWheelRadiusDefault_mm, db.scale)},
      {tdb::kParamSurfaceZ_mm, -tdb::kSurfaceZMax_mm},  // the plane out of reach: free flight
      {tdb::kParamTracking_mHz, cfg.tracking_mHz},
      {tdb::kParamSubsteps, cfg.substeps},
  };
  Outcome out;
  out.failure = Failure::kRefused;
  // The shaft radius before the wheel's when shrinking, the wheel's first when growing: every
  // intermediate set must pass dumbbell_wire_ok too (r < R), so a refused set is retried once.
  for (int pass = 0; pass < 2; ++pass) {
    bool all = true;
    for (const auto& [id, value] : settings) {
      all = rt::set_tool_param(tdb::kDumbbellTool, state, id, value, cfg.rate_Hz) && all;
    }
    if (all) {
      out.failure = Failure::kNone;
      break;
    }
  }
  if (out.failure == Failure::kRefused) {
    return out;  // a dumbbell the model's formats refuse (dumbbell_wire_ok) counts as unrenderable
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
  rt::JointArray<rt::QTorque> tau_last{};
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
      const auto v =
          haptos::robot::QJointVel::from_double(k == 0 ? 0.0 : (q_meas[j] - q_prev_meas[j]) / T);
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
    const Eigen::Vector3d m = kHandKr_Nm_per_rad * 2.0 *
                                  haptos::model::rotation_error(
                                      haptos::model::quaternion_from_rotation(R_ref),
                                      haptos::model::quaternion_from_rotation(d.T_base_tool.R)) -
                              kHandBr_Nm_s_per_rad * V.tail<3>();
    const Eigen::Matrix3d R_sb = d.T_base_sensor.R.transpose();
    Eigen::Vector3d f_s = R_sb * f;
    Eigen::Vector3d m_s = R_sb * (m + (p - d.T_base_sensor.p).cross(f));
    if (cfg.jerk_m_per_s3 > 0.0) {
      f_shaped = step_towards(f_shaped, f_s, df_max_N);
      m_shaped = step_towards(m_shaped, m_s, dm_max_Nm);
      f_s = f_shaped;
      m_s = m_shaped;
    }
    for (std::size_t a = 0; a < 3; ++a) {
      const int ia = static_cast<int>(a);
      est.force_N[a] =
          rt::lowpass_step(est.force_N[a], haptos::safety::QForceN::from_double(f_s[ia]), alpha_f);
      est.torque_Nm[a] = rt::lowpass_step(est.torque_Nm[a],
                                          haptos::safety::QMomentNm::from_double(m_s[ia]), alpha_f);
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
    // The supervisor's saturation and torque-rate limit (supervisor.cpp shaped_command).
    tau_last = haptos::safety::saturate_and_rate_limit(limits, tau_fx, tau_last);
    JointVector tau(6);
    for (int j = 0; j < 6; ++j) {
      tau[j] = tau_last[static_cast<std::size_t>(j)].to_double();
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
      out.failure = Failure::kOverflow;
      return out;
    }
    // The supervisor's joint checks (checks.cpp): a fault ends the run there.
    for (int j = 0; j < 6; ++j) {
      const haptos::safety::JointLimits& lim = limits.joints[static_cast<std::size_t>(j)];
      if (std::abs(qd[j]) > lim.qd_max_rad_per_s.to_double()) {
        out.failure = Failure::kOverSpeed;
        return out;
      }
      if (q[j] < lim.q_hard_min_rad.to_double() || q[j] > lim.q_hard_max_rad.to_double()) {
        out.failure = Failure::kJointLimit;
        return out;
      }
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
  if (!out.stable) {
    out.failure = out.worst_tracking_m >= kTrackingLimit_m ? Failure::kTracking : Failure::kNoDecay;
  }
  return out;
}

double transverse_inertia(const Dumbbell& db) {
  if (std::isnan(db.m_kg) || std::isnan(db.scale)) {
    return std::nan("");
  }
  haptos::runtime::ToolState state;
  haptos::runtime::reset_tool_state(tdb::kDumbbellTool, state);
  state.params[tdb::kParamShaftMass_g - 1U] = grams(kShaftShare * db.m_kg);
  state.params[tdb::kParamWheelMass_g - 1U] = grams(kWheelShare * db.m_kg);
  state.params[tdb::kParamShaftRadius_mm - 1U] = millimetres(tdb::kShaftRadiusDefault_mm, db.scale);
  state.params[tdb::kParamShaftLength_mm - 1U] = millimetres(tdb::kShaftLengthDefault_mm, db.scale);
  state.params[tdb::kParamWheelRadius_mm - 1U] = millimetres(tdb::kWheelRadiusDefault_mm, db.scale);
  state.params[tdb::kParamWheelsFree - 1U] = 0;
  return haptos::twins::dumbbell::params_from_wire(tdb::dumbbell_wire(state.params)).It;
}

}  // namespace haptos::twins::dumbbell::sweep
