// Every scenario shipped in sim/scenarios/<robot>/ (the sim board's: puma560, phantom10a) parses,
// is for that folder's robot, runs in lockstep, and names its default output dir after itself (the
// file name without .toml is the scenario's name, so `out/run/<name>` is predictable).
#include <gtest/gtest.h>

#include <cstddef>
#include <filesystem>
#include <string>

#include "haptos/scenario/parse.hpp"

namespace haptos::scenario {
namespace {

// The number of .toml files in dir, each checked as above.
std::size_t check_shipped(const std::string& dir, const std::string& robot) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") {
      continue;
    }
    ++n;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    EXPECT_NO_THROW(s = load_scenario(entry.path().string()));
    EXPECT_EQ(s.run.name, entry.path().stem().string());
    EXPECT_EQ(s.run.robot, robot);
    EXPECT_EQ(s.run.mode, ClockMode::kLockstep);
  }
  return n;
}

TEST(ShippedScenarios, EveryPumaFileParsesAndIsNamedAfterItself) {
  // gravity-hold, gravity-move, wall-push, wall-bounce and one per fault kind (issue 4).
  EXPECT_GE(check_shipped(HAPTOS_SCENARIOS_DIR, kRobotPuma560), 4U + kFaultKinds);
}

TEST(ShippedScenarios, EveryPhantomFileParsesAndIsNamedAfterItself) {
  // Static contact, dynamic object, guidance and the three card faults (issue 9).
  EXPECT_GE(check_shipped(HAPTOS_PHANTOM_SCENARIOS_DIR, kRobotPhantom10a), 6U);
}

}  // namespace
}  // namespace haptos::scenario
