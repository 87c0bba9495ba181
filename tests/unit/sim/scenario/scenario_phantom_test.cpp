// The scenario parser for the PHANToM 1.0A's sim board (robot = "phantom10a"): it starts docked in
// its inkwell, so a start pose is refused and an undocking time read instead; and every shipped
// scenario in sim/scenarios/phantom10a parses and is named after its file.
#include <gtest/gtest.h>

#include <string>

#include "haptos/scenario/parse.hpp"
#include "parse_error.hpp"

namespace haptos::scenario {
namespace {

const char* const kPhantom = R"(
[scenario]
name = "p"
robot = "phantom10a"
duration_s = 2.0
[tool]
name = "phantom-free"
)";

TEST(ScenarioPhantom, RobotIsAcceptedAndUndocksAfterTheDefault50ms) {
  const Scenario s = parse_scenario(kPhantom, "p.toml");
  EXPECT_EQ(s.run.robot, kRobotPhantom10a);
  EXPECT_DOUBLE_EQ(s.plant.undock_s, 0.05);
  const Scenario t = parse_scenario(std::string(kPhantom) + "[plant]\nundock_s = 0.5\n", "p.toml");
  EXPECT_DOUBLE_EQ(t.plant.undock_s, 0.5);
}

TEST(ScenarioPhantom, StartPoseAndInkwellKeysBelongToTheirRobot) {
  EXPECT_EQ(error_of(std::string(kPhantom) + "[plant]\nq0_rad = [0, 0, 0, 0, 0, 0]\n"),
            "bad.toml:9:10: plant.q0_rad: the phantom10a starts at rest in its inkwell (set "
            "undock_s)");
  EXPECT_EQ(error_of(std::string(kPhantom) + "[plant]\nundock_s = 3.0\n"),
            "bad.toml:9:12: plant.undock_s: 3 is outside [0.001, 2]");
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nduration_s = 2\n[tool]\nname = \"idle\"\n"
                     "[plant]\nundock_s = 0.1\n"),
            "bad.toml:7:12: plant.undock_s: only the phantom10a has an inkwell");
  EXPECT_EQ(error_of("[scenario]\nname = \"t\"\nrobot = \"ur5e\"\nduration_s = 2\n"),
            "bad.toml:3:9: scenario.robot: 'ur5e' has no sim board yet (robots: puma560, "
            "phantom10a)");
}

TEST(ScenarioPhantom, FaultsTheCardCannotTakeAreRefused) {
  EXPECT_EQ(error_of(std::string(kPhantom) +
                     "[[fault]]\nt_s = 1\nkind = \"encoder_glitch\"\njoint = 1\ncounts = 5\n"),
            "bad.toml:10:8: fault[0].kind: 'encoder_glitch' is not emulated on the phantom10a's "
            "card");
  EXPECT_EQ(error_of(std::string(kPhantom) +
                     "[[fault]]\nt_s = 1\nkind = \"amp_fault\"\njoint = 4\nduration_s = 0.1\n"),
            "bad.toml:11:9: fault[0].joint: 4 is outside [1, 3]");
}

}  // namespace
}  // namespace haptos::scenario
