// The torus tool's HIL checks (issue 5): from the plant's true handle position and the double
// twin's closest point (sim/twins/torus) over the [expect] window:
//   distance_rms_mm, distance_max_mm   |distance of the handle from the torus|, RMS and max
//   tangential_force_max_N             the hand's force on the handle in the tangent plane at the
//                                      closest point (what the operator feels while sliding), max
//   tool_tangential_force_max_N        the tool's own force along the surface (telemetry words 10,
//                                      11: t1 · f, t2 · f), max: what the constraint adds to the
//                                      arm's friction and inertia while the hand slides (the
//                                      tangential force loop's own push, words 19 and 20, is
//                                      not in it: it helps the hand, torus.hpp)
//   tangential_force_rms_N             the hand's tangential force above, RMS over the window
//   speed_max_mm_s                     handle speed, max (hands off: no oscillation)
//   twin_theta_max_mrad                |θ telemetry words - twin θ of the plant's handle|, max
//                                      (firmware vs twin over the run: encoder quantisation and
//                                      the fixed-point kernels)
// The geometry is the scenario's [tool.params] L1_mm, L2_mm, centre_*_mm or the tool's defaults.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "haptos/tools/torus/torus.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/twins/torus/torus_twin.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

namespace tt = tools::torus;
constexpr double kMmPerM = 1000.0;
constexpr double kMilliPerUnit = 1e3;
constexpr double kRadPerMicrorad = 1e-6;

twins::torus::TorusGeometryD scenario_geometry(const scenario::Scenario& s) {
  double L1_mm = tt::kTorusL1Default_mm;
  double L2_mm = tt::kTorusL2Default_mm;
  double c_mm[3] = {tt::kTorusCentreDefaultX_mm, tt::kTorusCentreDefaultY_mm,
                    tt::kTorusCentreDefaultZ_mm};
  for (const scenario::ToolParam& p : s.tool.params) {
    const auto v = static_cast<double>(p.value);
    if (p.name == "L1_mm") L1_mm = v;
    if (p.name == "L2_mm") L2_mm = v;
    if (p.name == "centre_x_mm") c_mm[0] = v;
    if (p.name == "centre_y_mm") c_mm[1] = v;
    if (p.name == "centre_z_mm") c_mm[2] = v;
  }
  twins::torus::TorusGeometryD g;
  g.L1_m = L1_mm / kMmPerM;
  g.L2_m = L2_mm / kMmPerM;
  g.C_m = Eigen::Vector3d(c_mm[0], c_mm[1], c_mm[2]) / kMmPerM;
  return g;
}

bool in_window(const scenario::Scenario& s, double t_s) {
  return t_s >= s.expect.window_t0_s && (!s.expect.window_t1_s || t_s <= *s.expect.window_t1_s);
}

Eigen::Vector3d eig(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The signed angle difference a - b wrapped to (-π, π].
double angle_diff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

void check_torus(const scenario::Scenario& s, const RunTrace& trace, std::vector<CheckResult>& out) {
  const twins::torus::TorusGeometryD g = scenario_geometry(s);
  double sum_sq = 0.0;
  double d_max = 0.0;
  double ft_max = 0.0;
  double ft_sum_sq = 0.0;
  double speed_max = 0.0;
  std::size_t n = 0;
  Eigen::Vector2d theta_prev = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> theta_at(trace.steps.size(), Eigen::Vector2d::Zero());
  std::vector<bool> measured(trace.steps.size(), false);
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    const StepSample& st = trace.steps[i];
    const Eigen::Vector3d p = eig(st.p_handle_m);
    const twins::torus::TorusClosestD c = twins::torus::torus_closest(g, p, theta_prev);
    theta_prev = c.theta_rad;
    theta_at[i] = c.theta_rad;
    if (!in_window(s, st.t_s)) {
      continue;
    }
    measured[i] = true;
    const double d = std::fabs(c.distance_m);
    sum_sq += d * d;
    d_max = std::max(d_max, d);
    const twins::torus::TorusPointD pt = twins::torus::torus_point(g, c.theta_rad);
    const Eigen::Vector3d f = eig(st.f_hand_N);
    const double f_t = (f - f.dot(pt.n) * pt.n).norm();
    ft_max = std::max(ft_max, f_t);
    ft_sum_sq += f_t * f_t;
    speed_max = std::max(speed_max, eig(st.v_handle_m_per_s).norm());
    ++n;
  }
  double theta_err_max = 0.0;
  double tool_ft_max = 0.0;
  for (const TelemetrySample& tm : trace.telemetry) {
    if (tm.step < 0 || static_cast<std::size_t>(tm.step) >= trace.steps.size() ||
        !measured[static_cast<std::size_t>(tm.step)] || tm.tool_id != tt::kTorusToolId) {
      continue;
    }
    const Eigen::Vector2d& th = theta_at[static_cast<std::size_t>(tm.step)];
    const double e1 = angle_diff(tm.tool_state[tt::kTorusStateTheta1_urad] * kRadPerMicrorad, th[0]);
    const double e2 = angle_diff(tm.tool_state[tt::kTorusStateTheta2_urad] * kRadPerMicrorad, th[1]);
    theta_err_max = std::max({theta_err_max, std::fabs(e1), std::fabs(e2)});
    tool_ft_max = std::max(tool_ft_max, std::hypot(tm.tool_state[tt::kTorusStateForceT1_mN],
                                                   tm.tool_state[tt::kTorusStateForceT2_mN]) /
                                            kMilliPerUnit);
  }
  const double rms = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  const std::string window = " over " + std::to_string(n) + " steps";
  if (const auto lim = scenario::tool_expect(s, "distance_rms_mm")) {
    CheckResult r = bound("torus_distance_rms", rms * kMmPerM, *lim, "mm");
    r.detail = "RMS distance of the handle from the torus" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "distance_max_mm")) {
    CheckResult r = bound("torus_distance_max", d_max * kMmPerM, *lim, "mm");
    r.detail = "largest distance of the handle from the torus" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "tangential_force_max_N")) {
    CheckResult r = bound("torus_tangential_force_max", ft_max, *lim, "N");
    r.detail = "largest hand force in the tangent plane" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "tangential_force_rms_N")) {
    const double ft_rms = n > 0 ? std::sqrt(ft_sum_sq / static_cast<double>(n)) : 0.0;
    CheckResult r = bound("torus_tangential_force_rms", ft_rms, *lim, "N");
    r.detail = "RMS hand force in the tangent plane" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "tool_tangential_force_max_N")) {
    CheckResult r = bound("torus_tool_tangential_force_max", tool_ft_max, *lim, "N");
    r.detail = "largest tangential force of the tool itself (telemetry)" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "speed_max_mm_s")) {
    CheckResult r = bound("torus_speed_max", speed_max * kMmPerM, *lim, "mm/s");
    r.detail = "largest handle speed" + window;
    out.push_back(r);
  }
  if (const auto lim = scenario::tool_expect(s, "twin_theta_max_mrad")) {
    CheckResult r = bound("torus_twin_theta", theta_err_max * kMilliPerUnit, *lim, "mrad");
    r.detail = "firmware θ (telemetry) vs the twin's θ of the plant's handle";
    out.push_back(r);
  }
}

}  // namespace

ToolChecker torus_checker() {
  return ToolChecker{"torus",
                     {"distance_rms_mm", "distance_max_mm", "tangential_force_max_N",
                      "tangential_force_rms_N", "tool_tangential_force_max_N", "speed_max_mm_s", "twin_theta_max_mrad"},
                     &check_torus};
}

}  // namespace haptos::simboard
