// [expect.tool] against the tool checkers: a key the tool's checker does not know, or a tool
// without checks of its own, is one file:line:col error before anything runs.
#include <gtest/gtest.h>

#include <string>

#include "haptos/scenario/parse.hpp"
#include "tool_checks.hpp"

namespace haptos::simboard {
namespace {

scenario::Scenario with_tool(const std::string& tool, const std::string& key) {
  return scenario::parse_scenario("[scenario]\nname = \"c\"\nduration_s = 1.0\n[tool]\nname = \"" +
                                      tool + "\"\n[expect.tool]\n" + key + " = 1.5\n",
                                  "c.toml");
}

std::string error_of(const scenario::Scenario& s) {
  try {
    validate_tool_expect(s);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ToolChecks, AToolWithoutCheckersRejectsExpectTool) {
  ASSERT_EQ(find_tool_checker("wall"), nullptr);  // the wall's checks are [expect.wall]
  EXPECT_EQ(error_of(with_tool("wall", "depth_mm")),
            "c.toml:7:12: expect.tool.depth_mm: tool 'wall' has no checks of its own");
}

TEST(ToolChecks, EveryCheckerRejectsAnUnknownKeyAndAcceptsItsOwn) {
  for (const ToolChecker& c : tool_checkers()) {
    ASSERT_FALSE(c.keys.empty()) << c.tool;
    EXPECT_NE(error_of(with_tool(c.tool, "no_such_check"))
                  .find("expect.tool.no_such_check: not a check of tool '" + c.tool + "' (known: "),
              std::string::npos)
        << c.tool;
    EXPECT_EQ(error_of(with_tool(c.tool, c.keys.front())), "(no error)") << c.tool;
    EXPECT_TRUE(static_cast<bool>(c.check)) << c.tool;
  }
}

TEST(ToolChecks, BoundComparesAndSaysSo) {
  const CheckResult ok = bound("distance_rms_mm", 0.8, 1.0, "mm");
  EXPECT_TRUE(ok.pass);
  EXPECT_EQ(ok.detail, "0.8 mm <= 1 mm");
  const CheckResult bad = bound("distance_rms_mm", 1.25, 1.0, "mm");
  EXPECT_FALSE(bad.pass);
  EXPECT_EQ(bad.detail, "1.25 mm > 1 mm");
}

}  // namespace
}  // namespace haptos::simboard
