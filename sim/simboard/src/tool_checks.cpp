#include "tool_checks.hpp"

#include <cstdio>

#include "haptos/scenario/parse.hpp"

namespace haptos::simboard {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) {
    out += (out.empty() ? "" : ", ") + w;
  }
  return out;
}

}  // namespace

// One entry per tool with its own checks: `{ "<tool>", {keys...}, check_fn }`, defined in
// checks_<tool>.cpp and declared here.
ToolChecker torus_checker();  // checks_torus.cpp
ToolChecker dumbbell_checker();  // checks_dumbbell.cpp
ToolChecker shift_checker();  // checks_shift.cpp
ToolChecker phantom_contact_checker();  // checks_phantom_contact.cpp
ToolChecker phantom_guidance_checker();  // checks_phantom_guidance.cpp

const std::vector<ToolChecker>& tool_checkers() {
  static const std::vector<ToolChecker> checkers = {
      torus_checker(),
      dumbbell_checker(),
      shift_checker(),
      phantom_contact_checker(),
      phantom_guidance_checker(),
  };
  return checkers;
}

const ToolChecker* find_tool_checker(const std::string& name) {
  for (const ToolChecker& c : tool_checkers()) {
    if (c.tool == name) {
      return &c;
    }
  }
  return nullptr;
}

void validate_tool_expect(const scenario::Scenario& s) {
  if (s.expect.tool.empty()) {
    return;
  }
  const ToolChecker* checker = find_tool_checker(s.tool.name);
  for (const scenario::ToolExpectValue& v : s.expect.tool) {
    const std::string at = s.file + ":" + std::to_string(v.line) + ":" + std::to_string(v.column) +
                           ": expect.tool." + v.key + ": ";
    if (checker == nullptr) {
      throw scenario::ScenarioError(at + "tool '" + s.tool.name + "' has no checks of its own");
    }
    bool known = false;
    for (const std::string& k : checker->keys) {
      known = known || k == v.key;
    }
    if (!known) {
      throw scenario::ScenarioError(at + "not a check of tool '" + s.tool.name +
                                    "' (known: " + joined(checker->keys) + ")");
    }
  }
}

CheckResult bound(const std::string& name, double measured, double limit, const std::string& unit) {
  CheckResult r{name, measured <= limit, measured, limit, unit, ""};
  r.detail = num(measured) + " " + unit + (r.pass ? " <= " : " > ") + num(limit) + " " + unit;
  return r;
}

}  // namespace haptos::simboard
