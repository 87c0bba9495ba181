// The shift tool's own checks (issue 5): `[expect.tool]` keys of scenarios with tool "shift".
//
//   max_outside_mm        the handle's distance outside the allowed region, max over the run from
//                         the first operator segment on (plant truth: the closest torus point's
//                         pattern coordinates, the region's Lamé curves in double, Euclidean
//                         distance; sim/twins/shift) <= this
//   gear_sequence         the gears the firmware reports (state word 2), neutral and repeats
//                         dropped, read as decimal digits, equal this (e.g. 1234)
//   detent_min_fraction   every engagement shows the detent's resist-then-pull-in profile and every
//                         disengagement its hold-then-release (state word 5 >= f F_d within
//                         kDetentWindow_s before / after, <= -f F_d after / before the change)
//   corner_oscillation_mm at every hold of the hand's path (two equal points kMinHold_s or more
//                         apart), from settle_s after the handle first rests in it (or the
//                         last kMinWindow_s) to its end: half the largest
//                         peak-to-peak of the handle's pattern coordinates about their line in
//                         time (corner_rig.hpp: a creep along a wall is not an oscillation) <= this
//   settle_s              (default 0.2)
//   twin_penetration_um   the firmware's wall depth (word 3) against the twin's at the firmware's
//                         own (x, y) (words 7, 8), max difference <= this
//   twin_detent_mN        the same for the detent force (word 5)
//   twin_gear_mismatches  cycles whose gear (word 2) differs from the twin's at (x, y) <= this
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/twins/shift/corner_rig.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"
#include "haptos/twins/shift/surface_twin.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {

namespace {

namespace fw = tools::shift;
namespace tw = twins::shift;

constexpr double kMmPerM = 1e3;
constexpr double kMetresPerMicro = 1e-6;
constexpr double kNewtonsPerMilli = 1e-3;
constexpr double kMilliPerUnit = 1e3;
constexpr double kMicroPerUnit = 1e6;
constexpr double kDefaultSettle_s = 0.2;
constexpr double kMinHold_s = 0.4;
// At rest: below 5 mm/s (a 0.5 mm oscillation at 2 Hz peaks at 6 mm/s, so an oscillating knob is
// never "at rest" by accident for long); the shortest window judged: 0.1 s.
constexpr double kRestSpeed_m_per_s = 0.005;
constexpr double kMinWindow_s = 0.1;
// Engagement and release happen within a shift's few hundred ms; the window is generous.
constexpr double kDetentWindow_s = 0.6;

// The pattern of the scenario's tool parameters (defaults: the firmware's table).
struct ShiftSetup {
  tw::PatternGeometry geometry;
  tw::PatternCurves curves{};
  tw::DetentParams detent;
  tw::TorusGeometry torus;
};

std::int64_t param_value(const scenario::Scenario& s, std::uint16_t id) {
  for (std::size_t i = 0; i < fw::kShiftParamCount; ++i) {
    if (fw::kShiftToolParams[i].id == id) {
      for (const scenario::ToolParam& p : s.tool.params) {
        if (p.name == fw::kShiftToolParams[i].name) {
          return p.value;
        }
      }
      return fw::kShiftToolParams[i].default_value;
    }
  }
  return 0;
}

ShiftSetup setup_of(const scenario::Scenario& s) {
  ShiftSetup u;
  u.geometry = tw::pattern_preset(static_cast<tw::PatternPreset>(param_value(s, fw::kParamPreset)),
                                  static_cast<int>(param_value(s, fw::kParamLameExponent)));
  u.curves = tw::pattern_curves(u.geometry);
  u.detent.depth_m = static_cast<double>(param_value(s, fw::kParamDetentDepth_um)) * kMetresPerMicro;
  u.detent.force_N = static_cast<double>(param_value(s, fw::kParamDetentForce_mN)) * kNewtonsPerMilli;
  u.torus = tw::default_torus();
  return u;
}

double first_segment_t0(const scenario::Scenario& s) {
  return s.op.segments.empty() ? s.run.duration_s : s.op.segments.front().t0_s;
}

// Telemetry of the shift tool (id 5) in time order.
std::vector<const TelemetrySample*> shift_samples(const RunTrace& trace) {
  std::vector<const TelemetrySample*> out;
  for (const TelemetrySample& t : trace.telemetry) {
    if (t.tool_id == fw::kShiftToolId) {
      out.push_back(&t);
    }
  }
  return out;
}

double sample_time_s(const RunTrace& trace, const TelemetrySample& t) {
  return t.step >= 0 ? static_cast<double>(t.step) / trace.rate_Hz
                     : static_cast<double>(t.t_ns) * 1e-9;
}

void check_outside(const scenario::Scenario& s, const RunTrace& trace, const ShiftSetup& u,
                   double limit_mm, std::vector<CheckResult>& out) {
  const double t0 = first_segment_t0(s);
  double worst = 0.0;
  double worst_t = 0.0;
  for (const StepSample& st : trace.steps) {
    if (st.t_s < t0) {
      continue;
    }
    const Eigen::Vector3d p(st.p_handle_m[0], st.p_handle_m[1], st.p_handle_m[2]);
    const double d = tw::distance_outside(u.curves, tw::pattern_coords(u.torus, p));
    if (d > worst) {
      worst = d;
      worst_t = st.t_s;
    }
  }
  CheckResult r = bound("shift.max_outside", worst * kMmPerM, limit_mm, "mm");
  r.detail += " (at t = " + std::to_string(worst_t) + " s)";
  out.push_back(r);
}

void check_gears(const RunTrace& trace, double expected, std::vector<CheckResult>& out) {
  std::string seen;
  std::int32_t last = 0;
  for (const TelemetrySample* t : shift_samples(trace)) {
    const std::int32_t g = t->tool_state[fw::kShiftStateGear];
    if (g != 0 && g != last) {
      seen += std::to_string(g);
    }
    if (g != 0) {
      last = g;
    }
  }
  const std::string want = std::to_string(static_cast<long long>(std::llround(expected)));
  CheckResult r{"shift.gear_sequence", seen == want, seen.empty() ? 0.0 : std::stod(seen), expected, "", ""};
  r.detail = "gears " + (seen.empty() ? std::string("none") : seen) + (r.pass ? " == " : " != ") + want;
  out.push_back(r);
}

// The detent word's extreme of sign `sign` over [t_a, t_b], N.
double detent_extreme(const RunTrace& trace, const std::vector<const TelemetrySample*>& ts,
                      double t_a, double t_b, int sign) {
  double best = 0.0;
  for (const TelemetrySample* t : ts) {
    const double time = sample_time_s(trace, *t);
    if (time >= t_a && time <= t_b) {
      best = std::max(best, sign * t->tool_state[fw::kShiftStateDetentForce_mN] * kNewtonsPerMilli);
    }
  }
  return best;
}

void check_detents(const RunTrace& trace, const ShiftSetup& u, double fraction,
                   std::vector<CheckResult>& out) {
  const std::vector<const TelemetrySample*> ts = shift_samples(trace);
  const double need_N = fraction * u.detent.force_N;
  int changes = 0;
  int good = 0;
  double worst_N = u.detent.force_N;
  for (std::size_t i = 1; i < ts.size(); ++i) {
    const std::int32_t before = ts[i - 1]->tool_state[fw::kShiftStateGear];
    const std::int32_t after = ts[i]->tool_state[fw::kShiftStateGear];
    if ((before == 0) == (after == 0)) {
      continue;
    }
    ++changes;
    const double t = sample_time_s(trace, *ts[i]);
    // Engaging: resisted (+) before, pulled in (-) after. Releasing: held (-) before, pushed out
    // (+) after.
    const int sign_before = before == 0 ? 1 : -1;
    const double a = detent_extreme(trace, ts, t - kDetentWindow_s, t, sign_before);
    const double b = detent_extreme(trace, ts, t, t + kDetentWindow_s, -sign_before);
    worst_N = std::min({worst_N, a, b});
    good += (a >= need_N && b >= need_N) ? 1 : 0;
  }
  CheckResult r{"shift.detent_profile", changes > 0 && good == changes, worst_N, need_N, "N", ""};
  r.detail = std::to_string(good) + " of " + std::to_string(changes) +
             " gear changes show resist-then-release; weakest phase " + std::to_string(worst_N) +
             " N (need >= " + std::to_string(need_N) + " N)";
  out.push_back(r);
}

void check_corners(const scenario::Scenario& s, const RunTrace& trace, const ShiftSetup& u,
                   double limit_mm, std::vector<CheckResult>& out) {
  const double settle = scenario::tool_expect(s, "settle_s").value_or(kDefaultSettle_s);
  double worst = 0.0;
  int holds = 0;
  for (const scenario::OperatorSegment& seg : s.op.segments) {
    for (std::size_t i = 1; i < seg.points.size(); ++i) {
      const scenario::PathPoint& a = seg.points[i - 1];
      const scenario::PathPoint& b = seg.points[i];
      if (a.p_base_m != b.p_base_m || b.t_s - a.t_s < kMinHold_s) {
        continue;
      }
      ++holds;
      // The knob lags the hand's reference (the arm's inertia and friction): the window starts
      // settle_s after the handle first comes to rest in the hold, at the latest kMinWindow_s
      // before its end (a knob that never rests is judged over that last part).
      double t_rest = b.t_s;
      for (const StepSample& st : trace.steps) {
        if (st.t_s >= a.t_s && st.t_s <= b.t_s &&
            std::hypot(st.v_handle_m_per_s[0], st.v_handle_m_per_s[1], st.v_handle_m_per_s[2]) <
                kRestSpeed_m_per_s) {
          t_rest = st.t_s;
          break;
        }
      }
      const double t_from = std::min(t_rest + settle, b.t_s - kMinWindow_s);
      std::vector<double> t;
      std::vector<Eigen::Vector2d> xy;
      for (const StepSample& st : trace.steps) {
        if (st.t_s < t_from || st.t_s > b.t_s) {
          continue;
        }
        const Eigen::Vector3d p(st.p_handle_m[0], st.p_handle_m[1], st.p_handle_m[2]);
        t.push_back(st.t_s);
        xy.push_back(tw::pattern_coords(u.torus, p));
      }
      worst = std::max(worst, tw::detrended_amplitude(t, xy));
    }
  }
  CheckResult r = bound("shift.corner_oscillation", worst * kMmPerM, limit_mm, "mm");
  r.pass = r.pass && holds > 0;
  r.detail += " over " + std::to_string(holds) + " holds";
  out.push_back(r);
}

void check_twin(const scenario::Scenario& s, const RunTrace& trace, const ShiftSetup& u,
                std::vector<CheckResult>& out) {
  double worst_pen_um = 0.0;
  double worst_det_mN = 0.0;
  int gear_mismatch = 0;
  const tw::WallParams wall{};  // the depth does not depend on the gains
  for (const TelemetrySample* t : shift_samples(trace)) {
    const tw::Vec2 xy(t->tool_state[fw::kShiftStateX_um] * kMetresPerMicro,
                      t->tool_state[fw::kShiftStateY_um] * kMetresPerMicro);
    const tw::WallForces w = tw::pattern_walls(u.curves, wall, xy, tw::Vec2::Zero());
    worst_pen_um = std::max(worst_pen_um, std::fabs(w.penetration_m * kMicroPerUnit -
                                                    t->tool_state[fw::kShiftStatePenetration_um]));
    const tw::DetentForce d = tw::detent_force(u.geometry, u.detent, xy);
    worst_det_mN = std::max(worst_det_mN, std::fabs(d.toward_neutral_N * kMilliPerUnit -
                                                    t->tool_state[fw::kShiftStateDetentForce_mN]));
    gear_mismatch += tw::pattern_gear(u.geometry, u.detent, xy) != t->tool_state[fw::kShiftStateGear];
  }
  if (const auto lim = scenario::tool_expect(s, "twin_penetration_um")) {
    out.push_back(bound("shift.twin_penetration", worst_pen_um, *lim, "um"));
  }
  if (const auto lim = scenario::tool_expect(s, "twin_detent_mN")) {
    out.push_back(bound("shift.twin_detent", worst_det_mN, *lim, "mN"));
  }
  if (const auto lim = scenario::tool_expect(s, "twin_gear_mismatches")) {
    out.push_back(bound("shift.twin_gear_mismatches", gear_mismatch, *lim, "cycles"));
  }
}

void check_shift(const scenario::Scenario& s, const RunTrace& trace, std::vector<CheckResult>& out) {
  const ShiftSetup u = setup_of(s);
  if (const auto lim = scenario::tool_expect(s, "max_outside_mm")) {
    check_outside(s, trace, u, *lim, out);
  }
  if (const auto seq = scenario::tool_expect(s, "gear_sequence")) {
    check_gears(trace, *seq, out);
  }
  if (const auto f = scenario::tool_expect(s, "detent_min_fraction")) {
    check_detents(trace, u, *f, out);
  }
  if (const auto lim = scenario::tool_expect(s, "corner_oscillation_mm")) {
    check_corners(s, trace, u, *lim, out);
  }
  check_twin(s, trace, u, out);
}

}  // namespace

ToolChecker shift_checker() {
  return ToolChecker{"shift",
                     {"max_outside_mm", "gear_sequence", "detent_min_fraction",
                      "corner_oscillation_mm", "settle_s", "twin_penetration_um", "twin_detent_mN",
                      "twin_gear_mismatches"},
                     check_shift};
}

}  // namespace haptos::simboard
