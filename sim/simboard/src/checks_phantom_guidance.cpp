// The PHANToM guidance tool's HIL checks (issue 9; seed 003 §6.1, eq. 15–17; seed 001 §IV, §VI),
// from the plant's true state and the firmware's telemetry words (guidance_tool.hpp).
// Tracking: the trainee's tracking error — the plant tip's distance from the teacher's point the
// firmware reports for the same cycle (words 9..11; in the plane's tangent directions for the
// modes on the plane, 3 and 4) — in two windows of one run, the first with the help off (handicap
// 0: every guidance gain × 0), the second after a set_param turned it on:
//   unguided_t0_s, unguided_t1_s   (inputs) the window without help
//   guided_t0_s, guided_t1_s       (inputs) the window with help
//   error_ratio_min                RMS error unguided / RMS error guided                    >=
//   guided_rms_max_mm              RMS error guided                                          <=
// Force (modes 3, 4: eq. 16–17's force loop), the normal force λ the double twin's constrained
// Lagrangian gives at the plant's (q, q̇) of the step the cycle answered (0 where the firmware
// saw the tip off the plane, phase a) against the teacher's λ_d (word 14):
//   force_rms_max_mN               RMS (λ − λ_d) in the guided window                         <=
//   force_ratio_min                RMS (λ − λ_d) unguided / guided                            >=
// Handicap (001 §IV, §VI; handicap.hpp), two windows of one run with two trainee skills:
//   score_a_t0_s .. score_a_t1_s, score_b_t0_s .. score_b_t1_s   (inputs) trainee a, trainee b
//   score_gap_min                  mean H (word 8) in b − in a                                >=
//   allowance_gap_min_mm           mean e_a (word 5) in b − in a                              >=
//   score_plant_max                |mean H − mean H of the plant|, each window: the plant's score
//                                  the double twin's low-pass of the true tip's distance from
//                                  the circle (guidance_twin.hpp), from a novice's start    <=
//   allowance_formula_max_um       max |e_a − H e_max| over both windows                      <=
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "checks_phantom.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/handicap.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"
#include "haptos/twins/phantom/guidance_twin.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
using namespace phantom_checks;

constexpr double kMicro = 1e-6;
constexpr double kMilli = 1e-3;
constexpr double kMmPerM = 1000.0;
constexpr double kPermille = 1000.0;
constexpr double kPercent = 100.0;

struct Rms {
  double sum_sq = 0.0;
  std::size_t n = 0;
  void add(double v) {
    sum_sq += v * v;
    ++n;
  }
  [[nodiscard]] double value() const {
    return n == 0 ? 0.0 : std::sqrt(sum_sq / static_cast<double>(n));
  }
};

struct Mean {
  double sum = 0.0;
  std::size_t n = 0;
  void add(double v) {
    sum += v;
    ++n;
  }
  [[nodiscard]] double value() const { return n == 0 ? 0.0 : sum / static_cast<double>(n); }
};

double guidance_param(const scenario::Scenario& s, std::uint16_t id) {
  return param(s, tp::kGuidanceToolParams, tp::kGuidanceParams, id);
}

bool between(double t, const scenario::Scenario& s, const std::string& k0, const std::string& k1) {
  return t >= expect_or(s, k0, 0.0) && t <= expect_or(s, k1, 0.0);
}

struct ScoreWindow {
  Mean H, H_plant, allowance_m;
  double worst_formula_m = 0.0;
};

void check_guidance(const scenario::Scenario& s, const RunTrace& trace,
                    std::vector<CheckResult>& out) {
  const auto mode = static_cast<std::int32_t>(guidance_param(s, tp::kParamMode));
  const bool on_plane = mode == tp::kGuidanceModePlaneCircle || mode == tp::kGuidanceModeStroke;
  const double radius_m = guidance_param(s, tp::kParamRadius_um) * kMicro;
  const double e_max_m = guidance_param(s, tp::kParamAllowanceMax_um) * kMicro;
  const model::RobotModelD& rm = robot();
  model::RobotDataD data = model::make_data(rm);
  tw::ConstraintD plane;
  plane.level_m = tp::kCircleY0_m;
  tw::ObjectD obj;
  obj.k_N_per_m = tp::kGuidancePlaneStiffness_N_per_m;
  obj.b_N_s_per_m = tp::kGuidancePlaneDamping_N_s_per_m;
  const double dt_s = 1.0 / s.run.rate_Hz;
  const double alpha = 1.0 - std::exp(-dt_s / tp::kHandicapWindow_s);
  double mean_plant_m = e_max_m;  // the firmware's score starts at a novice's

  Rms unguided, guided, force_unguided, force_guided, force_firmware;
  Mean off_plane;
  ScoreWindow a, b;
  for (const TelemetrySample& tm : trace.telemetry) {
    if (tm.step < 0 || static_cast<std::size_t>(tm.step) >= trace.steps.size()) continue;
    const StepSample& st = trace.steps[static_cast<std::size_t>(tm.step)];
    const Eigen::Vector3d teacher(tm.tool_state[tp::kGuidanceTeacher_um],
                                  tm.tool_state[tp::kGuidanceTeacher_um + 1],
                                  tm.tool_state[tp::kGuidanceTeacher_um + 2]);
    Eigen::Vector3d d = eig(st.p_handle_m) - teacher * kMicro;
    if (on_plane) d.z() = 0.0;  // the plane's tangent directions (z is its normal)
    const bool in_u = between(st.t_s, s, "unguided_t0_s", "unguided_t1_s");
    const bool in_g = between(st.t_s, s, "guided_t0_s", "guided_t1_s");
    if (in_u) unguided.add(d.norm());
    if (in_g) guided.add(d.norm());
    if (on_plane && (in_u || in_g)) {
      double lambda_N = 0.0;
      if (tm.tool_state[tp::kGuidancePhase] != 0) {
        const model::JointVector q = joints3(st.q_rad), qd = joints3(st.qd_rad_per_s);
        const tw::ConstraintEvalD e = tw::evaluate_constraint(rm, data, plane, q, qd);
        lambda_N = tw::constrained_lagrangian(rm, data, e, obj, q, qd).lambda_N;
      }
      const double err_N = lambda_N - tm.tool_state[tp::kGuidanceLambdaTarget_mN] * kMilli;
      (in_u ? force_unguided : force_guided).add(err_N);
      if (in_g) {
        off_plane.add(tm.tool_state[tp::kGuidancePhase] == 0 ? 1.0 : 0.0);
        force_firmware.add((tm.tool_state[tp::kGuidanceLambda_mN] -
                            tm.tool_state[tp::kGuidanceLambdaTarget_mN]) * kMilli);
      }
    }
    // The plant's own score: the true tip's distance from the circle (handicap.hpp).
    const Eigen::Vector3d c = eig(st.p_handle_m) - tw::circle_centre_m();
    const double e_m = std::hypot(std::hypot(c.x(), c.y()) - radius_m, c.z());
    const double H_plant = tw::handicap_update(mean_plant_m, e_m, e_max_m, alpha);
    for (auto [w, k0, k1] : {std::tuple{&a, "score_a_t0_s", "score_a_t1_s"},
                             std::tuple{&b, "score_b_t0_s", "score_b_t1_s"}}) {
      if (!between(st.t_s, s, k0, k1)) continue;
      const double H = tm.tool_state[tp::kGuidanceHandicap_permille] / kPermille;
      const double allowance_m = tm.tool_state[tp::kGuidanceAllowance_um] * kMicro;
      w->H.add(H);
      w->H_plant.add(H_plant);
      w->allowance_m.add(allowance_m);
      w->worst_formula_m = std::max(w->worst_formula_m, std::abs(allowance_m - H * e_max_m));
    }
  }
  if (const auto min = scenario::tool_expect(s, "error_ratio_min")) {
    const double ratio = guided.value() > 0.0 ? unguided.value() / guided.value() : 0.0;
    CheckResult r{"phantom_guidance_error_ratio", ratio >= *min, ratio, *min, "x", ""};
    r.detail = "RMS tracking error " + std::to_string(unguided.value() * kMmPerM) +
               " mm unguided, " + std::to_string(guided.value() * kMmPerM) + " mm guided: " +
               std::to_string(ratio) + (r.pass ? " x >= " : " x < ") + std::to_string(*min) + " x";
    out.push_back(r);
  }
  if (const auto limit = scenario::tool_expect(s, "guided_rms_max_mm")) {
    out.push_back(bound("phantom_guidance_rms", guided.value() * kMmPerM, *limit, "mm"));
  }
  if (const auto limit = scenario::tool_expect(s, "force_rms_max_mN")) {
    CheckResult r = bound("phantom_guidance_force_rms", force_guided.value() / kMilli, *limit, "mN");
    r.detail = "RMS (λ − λ_d) " + std::to_string(force_unguided.value() / kMilli) +
               " mN unguided, " + std::to_string(force_guided.value() / kMilli) +
               " mN guided (the firmware's own λ: " + std::to_string(force_firmware.value() / kMilli) +
               " mN; off the plane " + std::to_string(off_plane.value() * kPercent) + " % of it)";
    out.push_back(r);
  }
  if (const auto min = scenario::tool_expect(s, "force_ratio_min")) {
    const double ratio =
        force_guided.value() > 0.0 ? force_unguided.value() / force_guided.value() : 0.0;
    out.push_back({"phantom_guidance_force_ratio", ratio >= *min, ratio, *min, "x",
                   "RMS normal-force error unguided / guided"});
  }
  if (const auto min = scenario::tool_expect(s, "score_gap_min")) {
    const double gap = b.H.value() - a.H.value();
    CheckResult r{"phantom_guidance_score_gap", gap >= *min, gap, *min, "", ""};
    r.detail = "handicap " + std::to_string(a.H.value()) + " (trainee a), " +
               std::to_string(b.H.value()) + " (trainee b)";
    out.push_back(r);
  }
  if (const auto min = scenario::tool_expect(s, "allowance_gap_min_mm")) {
    const double gap_mm = (b.allowance_m.value() - a.allowance_m.value()) * kMmPerM;
    CheckResult r{"phantom_guidance_allowance_gap", gap_mm >= *min, gap_mm, *min, "mm", ""};
    r.detail = "allowance " + std::to_string(a.allowance_m.value() * kMmPerM) + " mm (a), " +
               std::to_string(b.allowance_m.value() * kMmPerM) + " mm (b)";
    out.push_back(r);
  }
  if (const auto limit = scenario::tool_expect(s, "score_plant_max")) {
    const double worst = std::max(std::abs(a.H.value() - a.H_plant.value()),
                                  std::abs(b.H.value() - b.H_plant.value()));
    CheckResult r = bound("phantom_guidance_score_plant", worst, *limit, "");
    r.detail = "plant's score " + std::to_string(a.H_plant.value()) + " (a), " +
               std::to_string(b.H_plant.value()) + " (b)";
    out.push_back(r);
  }
  if (const auto limit = scenario::tool_expect(s, "allowance_formula_max_um")) {
    out.push_back(bound("phantom_guidance_allowance_formula",
                        std::max(a.worst_formula_m, b.worst_formula_m) / kMicro, *limit, "um"));
  }
}

}  // namespace

ToolChecker phantom_guidance_checker() {
  return {"phantom-guidance",
          {"unguided_t0_s", "unguided_t1_s", "guided_t0_s", "guided_t1_s", "error_ratio_min",
           "guided_rms_max_mm", "force_rms_max_mN", "force_ratio_min", "score_a_t0_s",
           "score_a_t1_s", "score_b_t0_s", "score_b_t1_s", "score_gap_min",
           "allowance_gap_min_mm", "score_plant_max", "allowance_formula_max_um"},
          &check_guidance};
}

}  // namespace haptos::simboard
