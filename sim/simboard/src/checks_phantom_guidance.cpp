// The PHANToM guidance tool's HIL checks (issue 9; seed 003 §6.1, eq. 15; seed 001 §IV, §VI): the
// trainee's tracking error — the plant tip's distance from the teacher's point the firmware
// reports for the same cycle (words 9..11, guidance_tool.hpp) — in two windows of one run, the
// first with the help off (handicap 0: every guidance gain × 0), the second after a set_param
// turned it on:
//   unguided_t0_s, unguided_t1_s   (inputs) the window without help
//   guided_t0_s, guided_t1_s       (inputs) the window with help
//   error_ratio_min                RMS error unguided / RMS error guided                    >=
//   guided_rms_max_mm              RMS error guided                                          <=
#include <cmath>
#include <string>
#include <vector>

#include "checks_phantom.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

namespace tp = tools::phantom;
using namespace phantom_checks;

constexpr double kMicro = 1e-6;
constexpr double kMmPerM = 1000.0;

struct Rms {
  double sum_sq_m2 = 0.0;
  std::size_t n = 0;
  [[nodiscard]] double mm() const {
    return n == 0 ? 0.0 : std::sqrt(sum_sq_m2 / static_cast<double>(n)) * kMmPerM;
  }
};

void check_guidance(const scenario::Scenario& s, const RunTrace& trace,
                    std::vector<CheckResult>& out) {
  const double u0 = expect_or(s, "unguided_t0_s", 0.0);
  const double u1 = expect_or(s, "unguided_t1_s", 0.0);
  const double g0 = expect_or(s, "guided_t0_s", 0.0);
  const double g1 = expect_or(s, "guided_t1_s", 0.0);
  Rms unguided, guided;
  for (const TelemetrySample& tm : trace.telemetry) {
    if (tm.step < 0 || static_cast<std::size_t>(tm.step) >= trace.steps.size()) continue;
    const StepSample& st = trace.steps[static_cast<std::size_t>(tm.step)];
    const Eigen::Vector3d teacher(tm.tool_state[tp::kGuidanceTeacher_um],
                                  tm.tool_state[tp::kGuidanceTeacher_um + 1],
                                  tm.tool_state[tp::kGuidanceTeacher_um + 2]);
    const double e2 = (eig(st.p_handle_m) - teacher * kMicro).squaredNorm();
    if (st.t_s >= u0 && st.t_s <= u1) {
      unguided.sum_sq_m2 += e2;
      ++unguided.n;
    }
    if (st.t_s >= g0 && st.t_s <= g1) {
      guided.sum_sq_m2 += e2;
      ++guided.n;
    }
  }
  if (const auto min = scenario::tool_expect(s, "error_ratio_min")) {
    const double ratio = guided.mm() > 0.0 ? unguided.mm() / guided.mm() : 0.0;
    CheckResult r{"phantom_guidance_error_ratio", ratio >= *min, ratio, *min, "x", ""};
    r.detail = "RMS tracking error " + std::to_string(unguided.mm()) + " mm unguided, " +
               std::to_string(guided.mm()) + " mm guided: " + std::to_string(ratio) +
               (r.pass ? " x >= " : " x < ") + std::to_string(*min) + " x";
    out.push_back(r);
  }
  if (const auto limit = scenario::tool_expect(s, "guided_rms_max_mm")) {
    out.push_back(bound("phantom_guidance_rms", guided.mm(), *limit, "mm"));
  }
}

}  // namespace

ToolChecker phantom_guidance_checker() {
  return {"phantom-guidance",
          {"unguided_t0_s", "unguided_t1_s", "guided_t0_s", "guided_t1_s", "error_ratio_min",
           "guided_rms_max_mm"},
          &check_guidance};
}

}  // namespace haptos::simboard
