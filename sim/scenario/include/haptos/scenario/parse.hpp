// Scenario TOML → Scenario, fully validated before anything is created: every key is known, has
// the right type and unit suffix, lies in its documented range (sim/scenarios/README.md), and the
// timeline is consistent (sorted, inside the run, not overlapping). The first problem found is
// thrown as a ScenarioError whose what() is one line: `file:line:col: key.path: reason`.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "haptos/scenario/scenario.hpp"

namespace haptos::scenario {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and validates a scenario file. Throws ScenarioError.
[[nodiscard]] Scenario load_scenario(const std::string& path);

// The same for TOML text; `file` names it in errors.
[[nodiscard]] Scenario parse_scenario(std::string_view text, const std::string& file);

// Names used in scenario files, and back.
[[nodiscard]] const char* fault_kind_name(FaultKind kind) noexcept;
[[nodiscard]] std::optional<FaultKind> fault_kind_from_name(std::string_view name) noexcept;
[[nodiscard]] const char* control_name(ControlKind kind) noexcept;
[[nodiscard]] std::optional<ControlKind> control_from_name(std::string_view name) noexcept;
// The supervisor's fault codes (firmware/safety fault_codes.hpp) by snake_case enumerator name.
[[nodiscard]] std::optional<std::uint16_t> fault_code_from_name(std::string_view name) noexcept;
[[nodiscard]] const char* fault_code_name(std::uint16_t code) noexcept;
// Tools haptos-fw knows by CLI name (servo_config: idle = 1, gravity = 2, wall = 3).
[[nodiscard]] std::optional<std::uint16_t> tool_id_from_name(std::string_view name) noexcept;
// The firmware's tool names in table order, comma-separated (for error messages).
[[nodiscard]] std::string tool_names();

}  // namespace haptos::scenario
