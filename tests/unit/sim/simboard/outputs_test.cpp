// The output directory appears only on commit (a failed run leaves nothing half-written), and the
// files carry one row per step and every check.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <iterator>
#include <string>

#include "haptos/scenario/parse.hpp"
#include "outputs.hpp"

namespace haptos::simboard {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("haptos-outputs-test-" + name);
  fs::remove_all(p);
  return p;
}

TEST(OutputDir, NothingAppearsWithoutCommit) {
  const fs::path final_dir = scratch("nocommit");
  {
    OutputDir dir(final_dir);
    std::ofstream(dir.temp_path("plant.csv")) << "x\n";
    EXPECT_FALSE(fs::exists(final_dir));
  }
  EXPECT_FALSE(fs::exists(final_dir));
}

TEST(OutputDir, CommitReplacesTheOldRun) {
  const fs::path final_dir = scratch("commit");
  fs::create_directories(final_dir);
  std::ofstream(final_dir / "stale.txt") << "old\n";
  OutputDir dir(final_dir);
  std::ofstream(dir.temp_path("plant.csv")) << "x\n";
  dir.commit();
  EXPECT_TRUE(fs::exists(final_dir / "plant.csv"));
  EXPECT_FALSE(fs::exists(final_dir / "stale.txt"));
  fs::remove_all(final_dir);
}

TEST(Outputs, CsvHasOneRowPerStepAndSummaryListsEveryCheck) {
  const fs::path d = scratch("files");
  fs::create_directories(d);
  RunTrace t;
  for (std::uint64_t k = 0; k < 3; ++k) {
    StepSample s;
    s.step = k;
    t.steps.push_back(s);
  }
  write_plant_csv(d / "plant.csv", t);
  std::ifstream csv(d / "plant.csv");
  const auto lines = std::count(std::istreambuf_iterator<char>(csv), {}, '\n');
  EXPECT_EQ(lines, 4);  // header + 3 steps

  const scenario::Scenario s = scenario::parse_scenario(
      "[scenario]\nname = \"o\"\nduration_s = 1.0\n[tool]\nname = \"idle\"\n", "o.toml");
  const std::vector<CheckResult> checks = {{"a", true, 1, 2, "mm", "ok"},
                                           {"b \"quoted\"", false, 3, 2, "N", "bad"}};
  write_summary_json(d / "summary.json", s, t, RunInfo{"fw", "lockstep", 0, 0}, checks);
  std::ifstream in(d / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(json.find("\"name\": \"a\", \"pass\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"b \\\"quoted\\\"\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"pass\": false\n}"), std::string::npos) << json;
  fs::remove_all(d);
}

}  // namespace
}  // namespace haptos::simboard
