#include "haptos/runtime/tool.hpp"

namespace haptos::runtime {

std::size_t find_tool(const ToolTable& table, std::uint16_t id) noexcept {
  for (std::size_t i = 0; i < table.count; ++i) {
    if (table.entries[i].id == id) {
      return i;
    }
  }
  return table.count;
}

void reset_tool_state(const ToolEntry& entry, ToolState& state) noexcept {
  // In place: a ToolState temporary would put the whole memory block on the stack.
  state.params.fill(0);
  state.words.fill(0);
  state.memory.fill(0);
  for (std::size_t i = 0; i < kMaxToolParams; ++i) {
    if (i >= entry.n_params) {
      break;
    }
    state.params[i] = entry.params[i].default_value;
  }
}

bool set_tool_param(const ToolEntry& entry, ToolState& state, std::uint16_t param_id,
                    std::int32_t value, std::uint32_t rate_Hz) noexcept {
  for (std::size_t i = 0; i < kMaxToolParams; ++i) {
    if (i >= entry.n_params) {
      break;
    }
    const ToolParam& p = entry.params[i];
    if (p.id == param_id) {
      if (value < p.min_value || value > p.max_value) {
        return false;
      }
      std::array<std::int32_t, kMaxToolParams> proposed = state.params;
      proposed[i] = value;
      if (entry.params_ok != nullptr && !entry.params_ok(proposed, rate_Hz)) {
        return false;
      }
      state.params = proposed;
      return true;
    }
  }
  return false;
}

}  // namespace haptos::runtime
