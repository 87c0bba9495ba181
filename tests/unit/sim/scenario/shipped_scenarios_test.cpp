// Every scenario shipped in sim/scenarios/puma560 parses, and names its default output dir after
// itself (the file name without .toml is the scenario's name, so `out/run/<name>` is predictable).
#include <gtest/gtest.h>

#include <filesystem>

#include "haptos/scenario/parse.hpp"

namespace haptos::scenario {
namespace {

TEST(ShippedScenarios, EveryFileParsesAndIsNamedAfterItself) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HAPTOS_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".toml") {
      continue;
    }
    ++n;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    ASSERT_NO_THROW(s = load_scenario(entry.path().string()));
    EXPECT_EQ(s.run.name, entry.path().stem().string());
    EXPECT_EQ(s.run.mode, ClockMode::kLockstep);
  }
  // gravity-hold, gravity-move, wall-push, wall-bounce and one per fault kind (issue 4).
  EXPECT_GE(n, 4U + kFaultKinds);
}

}  // namespace
}  // namespace haptos::scenario
