#include "haptos/viz/tool_params.hpp"

#include <span>

#include "haptos/runtime/servo.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"

namespace haptos::viz {
namespace {

void add_table(ToolParams& params, std::uint16_t tool_id, std::span<const runtime::ToolParam> table) {
  auto& values = params.by_tool[tool_id];
  for (const runtime::ToolParam& p : table) values[p.id] = p.default_value;
}

}  // namespace

std::int32_t ToolParams::value(std::uint16_t tool_id, std::uint16_t param_id,
                               std::int32_t fallback) const {
  const auto tool = by_tool.find(tool_id);
  if (tool == by_tool.end()) return fallback;
  const auto param = tool->second.find(param_id);
  return param == tool->second.end() ? fallback : param->second;
}

ToolParams tool_param_defaults() {
  ToolParams params;
  add_table(params, tools::torus::kTorusToolId, tools::torus::kTorusOwnParams);
  add_table(params, tools::shift::kShiftToolId, tools::shift::kShiftToolParams);
  add_table(params, tools::dumbbell::kDumbbellToolId, tools::dumbbell::kDumbbellToolParams);
  add_table(params, tools::kCouplingToolId, tools::kCouplingToolParams);
  add_table(params, tools::phantom::kPhantomContactToolId, tools::phantom::kContactToolParams);
  add_table(params, tools::phantom::kPhantomGuidanceToolId, tools::phantom::kGuidanceToolParams);
  return params;
}

int apply_tool_param_events(ToolParams& params, std::uint16_t tool_id,
                            const std::vector<wire::EventFrame>& events) {
  const auto tool = params.by_tool.find(tool_id);
  if (tool == params.by_tool.end()) return 0;
  int applied = 0;
  for (const wire::EventFrame& e : events) {
    if (e.code != static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamSet) || e.n_values < 2) {
      continue;
    }
    const auto param = tool->second.find(static_cast<std::uint16_t>(e.values[0]));
    if (param == tool->second.end()) continue;
    param->second = static_cast<std::int32_t>(e.values[1]);
    ++applied;
  }
  return applied;
}

std::uint16_t main_tool_id(const std::vector<std::uint16_t>& tool_ids_of_frames) {
  std::map<std::uint16_t, std::size_t> count;
  for (const std::uint16_t id : tool_ids_of_frames) ++count[id];
  std::uint16_t best = 0;
  std::size_t best_count = 0;
  bool best_is_plain = true;
  for (const auto& [id, n] : count) {
    // The idle and gravity tools are what a run does before and after the tool it is about.
    const bool plain = id == kIdleToolId || id == kGravityToolId;
    if (best_count == 0 || (best_is_plain && !plain) || (plain == best_is_plain && n > best_count)) {
      best = id;
      best_count = n;
      best_is_plain = plain;
    }
  }
  return best;
}

}  // namespace haptos::viz
