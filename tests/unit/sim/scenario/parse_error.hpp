// The one-line error parse_scenario gives for a scenario text, for the tests that check each
// message (bad input must name file:line:col, the key and the reason).
#pragma once

#include <string>

#include "haptos/scenario/parse.hpp"

namespace haptos::scenario {

// The ScenarioError's message for `text` parsed as "bad.toml", or "(no error)" when it parses.
inline std::string error_of(const std::string& text) {
  try {
    static_cast<void>(parse_scenario(text, "bad.toml"));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace haptos::scenario
