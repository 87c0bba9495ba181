// Checks that belong to one virtual tool: what `[expect.tool]` may say for it and how a run's
// trace is judged against that. Each tool's checker lives in its own checks_<tool>.cpp and has one
// line in the table of tool_checks.cpp. The sim board validates the scenario's [expect.tool] keys
// against its tool's checker before anything runs (file:line:col errors, like every other key).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "expectations.hpp"
#include "haptos/scenario/scenario.hpp"
#include "trace.hpp"

namespace haptos::simboard {

// Appends one CheckResult per check it evaluates (use bound() for "measured <= limit" checks).
using CheckFn = std::function<void(const scenario::Scenario&, const RunTrace&,
                                   std::vector<CheckResult>&)>;

struct ToolChecker {
  std::string tool;               // the firmware tool's name, as in [tool] name
  std::vector<std::string> keys;  // the [expect.tool] keys it understands
  CheckFn check;
};

// Every tool checker (tool_checks.cpp).
[[nodiscard]] const std::vector<ToolChecker>& tool_checkers();

// The checker of tool `name`, or null.
[[nodiscard]] const ToolChecker* find_tool_checker(const std::string& name);

// Throws scenario::ScenarioError `file:line:col: expect.tool.KEY: reason` when the scenario's
// [expect.tool] names a key its tool's checker does not know, or the tool has no checker.
void validate_tool_expect(const scenario::Scenario& s);

// "measured <= limit" as a CheckResult with a one-line detail (also used by expectations.cpp).
[[nodiscard]] CheckResult bound(const std::string& name, double measured, double limit,
                                const std::string& unit);

}  // namespace haptos::simboard
