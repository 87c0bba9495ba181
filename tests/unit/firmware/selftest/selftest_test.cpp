// The on-target self-test, run as a Linux program: every fx function meets its documented bound
// here too, and the report is what the MCU test (tests/cross) parses.
#include "haptos/robot/model_check.hpp"
#include "haptos/selftest/selftest.hpp"
#include "haptos/selftest/servo_check.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "linux_platform.hpp"

namespace haptos::selftest {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string report_line(const CheckResult& result) {
  TextLine line;
  selftest_format_result(result, line);
  return std::string(line.chars.data(), line.length);
}

TEST(Selftest, EveryFunctionMeetsItsBoundAndRaisesTheExpectedFlags) {
  ASSERT_GT(selftest_check_count(), 0U);
  for (std::size_t i = 0; i < selftest_check_count(); ++i) {
    const CheckResult r = selftest_run_check(i);
    EXPECT_TRUE(r.passed) << report_line(r);
    EXPECT_GT(r.vectors, 0U) << r.name;
    EXPECT_LE(r.max_error_lsb, r.bound_lsb) << r.name;
    EXPECT_EQ(r.status_mismatches, 0U) << r.name;
  }
}

TEST(Selftest, ReportHasOnePassingLinePerFunctionAndRobotAndTheTally) {
  testing::clear_captured_output();
  const SelftestSummary summary = selftest_run();
  const std::vector<std::string> lines = lines_of(testing::captured_output());
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front().rfind("haptos fx self-test on ", 0), 0U) << lines.front();

  std::size_t function_lines = 0;
  std::size_t robot_lines = 0;
  std::size_t servo_lines = 0;
  for (const std::string& line : lines) {
    const bool function = line.rfind("fx.", 0) == 0;
    const bool robot = line.rfind("robot.", 0) == 0;
    const bool servo = line.rfind("servo.", 0) == 0;
    if (!function && !robot && !servo) continue;
    function_lines += function ? 1U : 0U;
    robot_lines += robot ? 1U : 0U;
    servo_lines += servo ? 1U : 0U;
    EXPECT_TRUE(ends_with(line, "  PASS")) << line;
  }
  EXPECT_EQ(function_lines, selftest_check_count());
  // One line per generated robot model (firmware/robot's on-target model check).
  EXPECT_EQ(robot_lines, robot::model_check_count());
  ASSERT_GT(robot_lines, 0U);
  // One line per servo check (firmware/selftest servo_check.hpp).
  EXPECT_EQ(servo_lines, kServoCheckCount);
  const std::size_t total =
      selftest_check_count() + robot::model_check_count() + kServoCheckCount;
  EXPECT_EQ(lines.back(), "selftest: " + std::to_string(total) + " passed, 0 failed");
  EXPECT_EQ(summary.passed, total);
  EXPECT_EQ(summary.failed, 0U);
  EXPECT_TRUE(selftest_passed(summary));
}

TEST(Selftest, ChecksAreExactlyTheGeneratedFunctionsInOrder) {
  std::ifstream manifest(HAPTOS_FX_VECTORS_MANIFEST);
  ASSERT_TRUE(manifest) << "cannot read " << HAPTOS_FX_VECTORS_MANIFEST;
  std::vector<std::string> generated;
  for (std::string name; std::getline(manifest, name);) generated.push_back(name);
  std::vector<std::string> checked;
  for (std::size_t i = 0; i < selftest_check_count(); ++i) {
    checked.emplace_back(selftest_run_check(i).name);
  }
  EXPECT_EQ(checked, generated);
}

TEST(Selftest, NothingRunIsNotAPass) {
  EXPECT_FALSE(selftest_passed(SelftestSummary{.passed = 0, .failed = 0}));
  EXPECT_FALSE(selftest_passed(SelftestSummary{.passed = 3, .failed = 1}));
  EXPECT_TRUE(selftest_passed(SelftestSummary{.passed = 3, .failed = 0}));
}

}  // namespace
}  // namespace haptos::selftest
