// [expect] evaluated over a run's trace. Each check is a name, pass/fail, what was measured and
// the bound it was held to (with its unit), for summary.json and the one-line report.
#pragma once

#include <string>
#include <vector>

#include "haptos/scenario/scenario.hpp"
#include "trace.hpp"

namespace haptos::simboard {

struct CheckResult {
  std::string name;
  bool pass = false;
  double measured = 0.0;
  double limit = 0.0;
  std::string unit;
  std::string detail;  // one line: what was seen
};

// The wall tool's plane n·p = d from the scenario's tool params (wall_tool.hpp defaults).
struct WallPlane {
  Vec3 normal{0.0, 0.0, 1.0};
  double offset_m = 0.0;
};
[[nodiscard]] WallPlane wall_plane(const scenario::Scenario& s);

[[nodiscard]] std::vector<CheckResult> evaluate_expectations(const scenario::Scenario& s,
                                                             const RunTrace& trace);

}  // namespace haptos::simboard
