// [expect.tool] checks of the dumbbell tool (firmware/tools/dumbbell, seed 000 §7.1, issue 6),
// judged from the trace: the plant's true handle against the firmware's dumbbell (its telemetry
// words, dumbbell_tool.hpp) and the firmware's dumbbell against the double twin
// (sim/twins/dumbbell) integrated from the same measured wrench (words 14..19). Every metric is
// taken over [expect] window_t0_s .. window_t1_s.
//
// The firmware's target of cycle k is where the dumbbell is one period later, so it is compared
// with the plant's handle of step k + 1.
//
// Keys (each one enables its check):
//   max_tracking_error_mm     max |p_handle(k+1) - p_target(k)|                      (<=)
//   max_rotation_error_mrad   max angle of R_target(k)ᵀ R_handle(k+1)                 (<=)
//   max_twin_deviation_mm     max |p_target - p_twin|: the twin started where the firmware's
//                             dumbbell was at the window's start, stepped with the same wrench (<=)
//   max_penetration_mm        max depth of the plant's lowest wheel point below z_s    (<=)
//   wall_force_error_percent  |mean(N1 + N2) - mean(hand push along -z)| / mean(push), over the
//                             samples with both wheels down                             (<=)
//   max_axle_drift_mm         max displacement of the plant's handle along the axle
//                             (its direction at the window's start)                    (<=)
//   spin_error_percent        for each wheel |mean(|u_i|) R / mean(|v_roll|) - 1| (v_roll the
//                             plant handle's horizontal speed across the axle), samples
//                             rolling and |v_roll| > 1 cm/s                            (<=)
//   min_yaw_change_mrad       |change of the axle's heading| over the window           (>=)
//   recontact_jump_error_percent  at the first touch-down into rolling inside the window: the
//                             plant handle's velocity jump along the rolling direction (mean over
//                             50 .. 150 ms after minus 100 .. 0 ms before) against the twin's, the
//                             twin restarted 0.2 s before from the firmware's state; the sign must
//                             agree, the size within this percentage                  (<=)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/twins/dumbbell/dumbbell_model.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {

namespace db = twins::dumbbell;
namespace tdb = tools::dumbbell;

namespace {

constexpr double kMm = 1000.0;
constexpr double kMrad = 1000.0;
constexpr double kPercent = 100.0;
constexpr double kMicro = 1e-6;
constexpr double kMilli = 1e-3;
constexpr double kRollingSpeedMin_m_per_s = 0.01;
constexpr double kJumpBefore_s = 0.1;
constexpr double kJumpAfterFrom_s = 0.05;
constexpr double kJumpAfterTo_s = 0.15;
constexpr double kTwinLead_s = 0.2;  // the twin's restart before a touch-down

using V3 = Eigen::Vector3d;

V3 v3(const Vec3& v) { return V3(v[0], v[1], v[2]); }

Eigen::Matrix3d m3(const Mat3& m) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      R(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
  }
  return R;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The model's wire values from the scenario's [tool.params] (the tool's defaults otherwise).
db::Params scenario_params(const scenario::Scenario& s) {
  runtime::ToolState st;
  runtime::reset_tool_state(tdb::kDumbbellTool, st);
  for (const scenario::ToolParam& p : s.tool.params) {
    for (std::size_t i = 0; i < tdb::kDumbbellParams; ++i) {
      if (p.name == tdb::kDumbbellToolParams[i].name) {
        st.params[i] = static_cast<std::int32_t>(p.value);
      }
    }
  }
  return db::params_from_wire(tdb::dumbbell_wire(st.params));
}

// One cycle of the firmware's dumbbell as its words say, with the plant step it answered.
struct Sample {
  double t_s = 0.0;
  std::size_t step = 0;
  V3 p_target;
  Eigen::Matrix3d R_target;
  bool rolling = false;
  double n_sum_N = 0.0;
  double spin[2] = {0.0, 0.0};
  db::Wrench wrench;
};

Eigen::Matrix3d rotation_zyx(const V3& euler) {
  return (Eigen::AngleAxisd(euler[0], V3::UnitZ()) * Eigen::AngleAxisd(euler[1], V3::UnitY()) *
          Eigen::AngleAxisd(euler[2], V3::UnitX()))
      .toRotationMatrix();
}

std::vector<Sample> samples(const scenario::Scenario& s, const RunTrace& trace,
                            const db::Params& params) {
  std::vector<Sample> out;
  const double t1 = s.expect.window_t1_s.value_or(s.run.duration_s);
  for (const TelemetrySample& t : trace.telemetry) {
    if (t.tool_id != tdb::kDumbbellToolId || t.step < 0 ||
        static_cast<std::size_t>(t.step) + 1 >= trace.steps.size()) {
      continue;
    }
    const StepSample& st = trace.steps[static_cast<std::size_t>(t.step)];
    if (st.t_s < s.expect.window_t0_s || st.t_s > t1) {
      continue;
    }
    const auto& w = t.tool_state;
    Sample x;
    x.t_s = st.t_s;
    x.step = static_cast<std::size_t>(t.step);
    V3 euler;
    for (int a = 0; a < 3; ++a) {
      const auto i = static_cast<std::size_t>(a);
      x.p_target[a] = w[tdb::kWordHandle_um + i] * kMicro;
      euler[a] = w[tdb::kWordEuler_urad + i] * kMicro;
      x.wrench.f_N[a] = w[tdb::kWordForce_mN + i] * kMilli;
      x.wrench.m_Nm[a] = w[tdb::kWordMoment_uNm + i] * kMicro;
    }
    x.R_target = rotation_zyx(euler) * params.R_handle_D.transpose();
    x.rolling = w[tdb::kWordContact] == 1 && w[tdb::kWordContact + 1] == 1;
    x.n_sum_N = (w[tdb::kWordNormalForce_mN] + w[tdb::kWordNormalForce_mN + 1]) * kMilli;
    for (std::size_t i = 0; i < 2; ++i) {
      x.spin[i] = w[tdb::kWordWheelSpin_urad_per_s + i] * kMicro;
    }
    out.push_back(x);
  }
  return out;
}

CheckResult at_least(const std::string& name, double measured, double limit,
                     const std::string& unit) {
  CheckResult r{name, measured >= limit, measured, limit, unit, ""};
  r.detail = num(measured) + " " + unit + (r.pass ? " >= " : " < ") + num(limit) + " " + unit;
  return r;
}

CheckResult no_samples(const std::string& name, const std::string& unit, double limit) {
  return CheckResult{name, false, 0.0, limit, unit, "no dumbbell telemetry in the window"};
}

// The axle's direction (the handle's z axis, x_D) of the plant at a step.
V3 axle(const StepSample& st) { return m3(st.R_handle).col(2); }

// The twin from the firmware's dumbbell at sample i (pose from its words, at rest: the twin is
// started where the tool starts a motion, or re-aligned before a touch-down with the velocity of
// the firmware's last two samples).
db::State twin_start(const db::Params& params, const std::vector<Sample>& xs, std::size_t i,
                     double rate_Hz) {
  db::State state;
  db::Pose pose;
  pose.R = xs[i].R_target;
  pose.p_m = xs[i].p_target;
  db::init(params, pose, state);
  if (i > 0) {
    state.v_cm_m_per_s = (xs[i].p_target - xs[i - 1].p_target) * rate_Hz;
  }
  return state;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) {
    s += x;
  }
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

void check_dumbbell(const scenario::Scenario& s, const RunTrace& trace,
                    std::vector<CheckResult>& out) {
  const db::Params params = scenario_params(s);
  const std::vector<Sample> xs = samples(s, trace, params);
  const double rate = trace.rate_Hz;
  const double dt = 1.0 / rate;

  if (const auto lim = scenario::tool_expect(s, "max_tracking_error_mm")) {
    double worst = 0.0;
    for (const Sample& x : xs) {
      worst = std::max(worst, (v3(trace.steps[x.step + 1].p_handle_m) - x.p_target).norm());
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.tracking_error", "mm", *lim)
                             : bound("dumbbell.tracking_error", worst * kMm, *lim, "mm"));
  }
  if (const auto lim = scenario::tool_expect(s, "max_rotation_error_mrad")) {
    double worst = 0.0;
    for (const Sample& x : xs) {
      const Eigen::AngleAxisd e(x.R_target.transpose() * m3(trace.steps[x.step + 1].R_handle));
      worst = std::max(worst, std::abs(e.angle()));
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.rotation_error", "mrad", *lim)
                             : bound("dumbbell.rotation_error", worst * kMrad, *lim, "mrad"));
  }
  if (const auto lim = scenario::tool_expect(s, "max_twin_deviation_mm")) {
    double worst = 0.0;
    double t_worst = 0.0;
    if (!xs.empty()) {
      db::State twin = twin_start(params, xs, 0, rate);
      for (std::size_t i = 1; i < xs.size(); ++i) {
        db::step(params, xs[i].wrench, dt, twin);
        const double dev = (db::handle_pose(params, twin).p_m - xs[i].p_target).norm();
        if (dev > worst) {
          worst = dev;
          t_worst = xs[i].t_s;
        }
      }
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.twin_deviation", "mm", *lim)
                             : bound("dumbbell.twin_deviation", worst * kMm, *lim, "mm"));
    out.back().detail += " (worst at t " + num(t_worst) + " s)";
  }
  if (const auto lim = scenario::tool_expect(s, "max_penetration_mm")) {
    double worst = 0.0;
    for (const Sample& x : xs) {
      const StepSample& st = trace.steps[x.step];
      const V3 a = axle(st);
      const double drop = params.wheel_radius_m * std::sqrt(std::max(0.0, 1.0 - a.z() * a.z()));
      for (const double side : {1.0, -1.0}) {
        const V3 c = v3(st.p_handle_m) + side * params.half_length_m * a;
        worst = std::max(worst, params.surface_z_m - (c.z() - drop));
      }
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.penetration", "mm", *lim)
                             : bound("dumbbell.penetration", worst * kMm, *lim, "mm"));
  }
  if (const auto lim = scenario::tool_expect(s, "wall_force_error_percent")) {
    std::vector<double> n;
    std::vector<double> push;
    for (const Sample& x : xs) {
      if (x.rolling) {
        n.push_back(x.n_sum_N);
        push.push_back(-trace.steps[x.step].f_hand_N[2]);
      }
    }
    const double p = mean_of(push);
    CheckResult r = n.empty() || p <= 0.0
                        ? no_samples("dumbbell.wall_force", "%", *lim)
                        : bound("dumbbell.wall_force", std::abs(mean_of(n) - p) / p * kPercent,
                                *lim, "%");
    if (!n.empty()) {
      r.detail += " (normal " + num(mean_of(n)) + " N, push " + num(p) + " N)";
    }
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "max_axle_drift_mm")) {
    double worst = 0.0;
    if (!xs.empty()) {
      const StepSample& s0 = trace.steps[xs.front().step];
      const V3 a = axle(s0);
      for (const Sample& x : xs) {
        worst = std::max(worst, std::abs(a.dot(v3(trace.steps[x.step].p_handle_m) -
                                               v3(s0.p_handle_m))));
      }
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.axle_drift", "mm", *lim)
                             : bound("dumbbell.axle_drift", worst * kMm, *lim, "mm"));
  }
  if (const auto lim = scenario::tool_expect(s, "spin_error_percent")) {
    std::vector<double> v;
    std::vector<double> u[2];
    for (const Sample& x : xs) {
      const StepSample& st = trace.steps[x.step];
      const V3 a = axle(st);
      const V3 f = V3::UnitZ().cross(a).normalized();  // the rolling direction
      const double v_roll = std::abs(f.dot(v3(st.v_handle_m_per_s)));
      if (x.rolling && v_roll > kRollingSpeedMin_m_per_s) {
        v.push_back(v_roll);
        u[0].push_back(std::abs(x.spin[0]) * params.wheel_radius_m);
        u[1].push_back(std::abs(x.spin[1]) * params.wheel_radius_m);
      }
    }
    double worst = 0.0;
    for (const auto& ui : u) {
      worst = std::max(worst, std::abs(mean_of(ui) / std::max(mean_of(v), 1e-12) - 1.0));
    }
    CheckResult r = v.empty() ? no_samples("dumbbell.spin", "%", *lim)
                              : bound("dumbbell.spin", worst * kPercent, *lim, "%");
    if (!v.empty()) {
      r.detail += " (mean roll speed " + num(mean_of(v)) + " m/s over " +
                  std::to_string(v.size()) + " samples)";
    }
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "min_yaw_change_mrad")) {
    double yaw_change = 0.0;
    if (!xs.empty()) {
      const V3 a0 = axle(trace.steps[xs.front().step]);
      const V3 a1 = axle(trace.steps[xs.back().step]);
      yaw_change = std::abs(std::remainder(std::atan2(a1.y(), a1.x()) - std::atan2(a0.y(), a0.x()),
                                           2.0 * M_PI));
    }
    out.push_back(xs.empty() ? no_samples("dumbbell.yaw_change", "mrad", *lim)
                             : at_least("dumbbell.yaw_change", yaw_change * kMrad, *lim, "mrad"));
  }
  if (const auto lim = scenario::tool_expect(s, "recontact_jump_error_percent")) {
    std::optional<std::size_t> touch;
    for (std::size_t i = 1; i < xs.size() && !touch; ++i) {
      if (xs[i].rolling && !xs[i - 1].rolling) {
        touch = i;
      }
    }
    if (!touch) {
      out.push_back(no_samples("dumbbell.recontact_jump", "%", *lim));
      out.back().detail = "no touch-down into rolling in the window";
      return;
    }
    const double t_c = xs[*touch].t_s;
    const V3 f = V3::UnitZ().cross(axle(trace.steps[xs[*touch].step])).normalized();
    // The plant's jump: what the hand feels.
    std::vector<double> before;
    std::vector<double> after;
    for (const Sample& x : xs) {
      const double v = f.dot(v3(trace.steps[x.step].v_handle_m_per_s));
      if (x.t_s >= t_c - kJumpBefore_s && x.t_s < t_c) {
        before.push_back(v);
      } else if (x.t_s >= t_c + kJumpAfterFrom_s && x.t_s <= t_c + kJumpAfterTo_s) {
        after.push_back(v);
      }
    }
    const double jump_plant = mean_of(after) - mean_of(before);
    // The twin's: restarted from the firmware's dumbbell kTwinLead_s before touch-down, with the
    // wheels' stored spin from the words, stepped with the same wrench.
    std::size_t i0 = *touch;
    while (i0 > 1 && xs[i0].t_s > t_c - kTwinLead_s) {
      --i0;
    }
    db::State twin = twin_start(params, xs, i0, rate);
    twin.wheel_spin_rad_per_s = {xs[i0].spin[0], xs[i0].spin[1]};
    std::vector<double> tb;
    std::vector<double> ta;
    for (std::size_t i = i0 + 1; i < xs.size() && xs[i].t_s <= t_c + kJumpAfterTo_s; ++i) {
      db::step(params, xs[i].wrench, dt, twin);
      const double v = f.dot(db::handle_twist(params, twin).v_m_per_s);
      if (xs[i].t_s >= t_c - kJumpBefore_s && xs[i].t_s < t_c) {
        tb.push_back(v);
      } else if (xs[i].t_s >= t_c + kJumpAfterFrom_s) {
        ta.push_back(v);
      }
    }
    const double jump_twin = mean_of(ta) - mean_of(tb);
    const bool same_sign = jump_plant * jump_twin > 0.0;
    const double err =
        std::abs(jump_plant - jump_twin) / std::max(std::abs(jump_twin), 1e-9) * kPercent;
    CheckResult r = bound("dumbbell.recontact_jump", err, *lim, "%");
    r.pass = r.pass && same_sign;
    r.detail += " (plant jump " + num(jump_plant) + " m/s, twin " + num(jump_twin) + " m/s at t " +
                num(t_c) + " s" + (same_sign ? ")" : ", signs differ)");
    out.push_back(r);
  }
}

}  // namespace

ToolChecker dumbbell_checker() {
  return ToolChecker{"dumbbell",
                     {"max_tracking_error_mm", "max_rotation_error_mrad", "max_twin_deviation_mm",
                      "max_penetration_mm", "wall_force_error_percent", "max_axle_drift_mm",
                      "spin_error_percent", "min_yaw_change_mrad", "recontact_jump_error_percent"},
                     &check_dumbbell};
}

}  // namespace haptos::simboard
