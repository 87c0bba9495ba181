// The parameters of the virtual tools, as the viewer needs them to draw a tool's geometry (the
// torus's L1, L2, C; the shift pattern's preset; the dumbbell's sizes; the PHANToM's object). They
// are not in the telemetry: a recording carries them as runtime "parameter set" events
// (kParamSet: param id, value); without those the tool's defaults, read from the tool's own
// parameter table (firmware/tools/<tool>/include/...), never copied.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "haptos/wire/event_frame.hpp"

namespace haptos::viz {

// Wire values of each tool's parameters: tool id → (param id → value).
struct ToolParams {
  std::map<std::uint16_t, std::map<std::uint16_t, std::int32_t>> by_tool;

  // The value of a parameter; `fallback` when the tool or the parameter is not known here.
  std::int32_t value(std::uint16_t tool_id, std::uint16_t param_id, std::int32_t fallback = 0) const;
};

// The defaults of every tool this build knows the table of (the tools whose libraries exist).
ToolParams tool_param_defaults();

// Applies, in order, every "parameter set" event whose id is one of `tool_id`'s parameters
// (the events do not name the tool: they are for the tool active when they were sent, which a
// scenario recording selects once). Returns how many applied.
int apply_tool_param_events(ToolParams& params, std::uint16_t tool_id,
                            const std::vector<wire::EventFrame>& events);

// The tool a recording is mostly about: the id most of its frames carry beyond idle and gravity,
// else the most frequent one; 0 for no frames.
std::uint16_t main_tool_id(const std::vector<std::uint16_t>& tool_ids_of_frames);

}  // namespace haptos::viz
