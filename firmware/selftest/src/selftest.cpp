#include "haptos/selftest/selftest.hpp"

#include "haptos/robot/model_check.hpp"
#include "haptos/selftest/platform.hpp"
#include "haptos/selftest/servo_check.hpp"

namespace haptos::selftest {
namespace {

// Report columns (characters).
constexpr std::size_t kNameColumn_chars = 26;
constexpr std::size_t kVectorsWidth_chars = 7;
constexpr std::size_t kErrorWidth_chars = 13;
constexpr std::size_t kBoundWidth_chars = 11;
constexpr std::size_t kFlagsWidth_chars = 7;
constexpr std::size_t kCyclesWidth_chars = 13;

void emit(const TextLine& line) {
  platform_write(line.chars.data(), line.length);
  platform_write("\n", 1);
}

void emit_header(const PlatformInfo& info) {
  TextLine line;
  text_append(line, "haptos fx self-test on ");
  text_append(line, info.target);
  emit(line);

  text_clear(line);
  text_append(line, "# cycles: ");
  text_append(line, info.cycle_source);
  text_append(line, ", ");
  text_append_u64(line, info.cycle_rate_hz);
  text_append(line, " Hz, per call averaged over the function's vectors");
  emit(line);

  text_clear(line);
  text_append(line, "# flags: vectors whose sticky status differs from the expected one");
  emit(line);

  text_clear(line);
  text_append(line, "# note: ");
  text_append(line, info.cycle_caveat);
  emit(line);

  text_clear(line);
  text_append(line, "function");
  text_pad_to(line, kNameColumn_chars);
  text_append(line, "vectors  max_err_lsb  bound_lsb  flags  cycles/call  result");
  emit(line);
}

void emit_summary(const SelftestSummary& summary) {
  TextLine line;
  text_append(line, "selftest: ");
  text_append_u64(line, summary.passed);
  text_append(line, " passed, ");
  text_append_u64(line, summary.failed);
  text_append(line, " failed");
  emit(line);
}

// The model check of firmware/robot (kinematics and dynamics of each generated robot against the
// double twin's results) reported as one line per robot, named "robot.<name>": its worst kernel
// relative to that kernel's bound.
constexpr std::size_t kMaxRobotChecks = 4;
constexpr std::size_t kRobotNameChars = 32;
char g_robot_check_names[kMaxRobotChecks][kRobotNameChars] = {};

const char* robot_check_name(std::size_t index, const char* robot) {
  char* out = g_robot_check_names[index];
  constexpr char kPrefix[] = "robot.";
  std::size_t n = 0;
  for (; n + 1 < sizeof(kPrefix); ++n) out[n] = kPrefix[n];
  for (std::size_t i = 0; robot[i] != '\0' && n + 1 < kRobotNameChars; ++i) out[n++] = robot[i];
  out[n] = '\0';
  return out;
}

CheckResult run_robot_check(std::size_t index) {
  const std::uint32_t start = platform_cycles();
  const robot::ModelCheckResult r = robot::model_check_run(index);
  const std::uint32_t elapsed = platform_cycles() - start;
  CheckResult result;
  result.name = robot_check_name(index, r.robot);
  result.vectors = r.states;
  std::size_t worst = 0;
  for (std::size_t k = 1; k < robot::kCheckedKernels; ++k) {
    // err_k / bound_k > err_w / bound_w, without division
    if (std::uint64_t{r.max_error_lsb[k]} * r.bound_lsb[worst] >
        std::uint64_t{r.max_error_lsb[worst]} * r.bound_lsb[k]) {
      worst = k;
    }
  }
  result.max_error_lsb = r.max_error_lsb[worst];
  result.bound_lsb = r.bound_lsb[worst];
  result.status_mismatches = r.flags == fx::Status::kNone ? 0U : r.states;
  result.cycles_per_call = r.states > 0 ? elapsed / r.states : 0U;
  result.passed = r.passed;
  return result;
}

}  // namespace

void selftest_format_result(const CheckResult& result, TextLine& line) {
  text_clear(line);
  text_append(line, result.name);
  text_pad_to(line, kNameColumn_chars);
  text_append_u64_right(line, result.vectors, kVectorsWidth_chars);
  text_append_u64_right(line, result.max_error_lsb, kErrorWidth_chars);
  text_append_u64_right(line, result.bound_lsb, kBoundWidth_chars);
  text_append_u64_right(line, result.status_mismatches, kFlagsWidth_chars);
  text_append_u64_right(line, result.cycles_per_call, kCyclesWidth_chars);
  text_append(line, result.passed ? "  PASS" : "  FAIL");
  if (!result.passed && result.vectors > 0) {
    text_append(line, " (worst vector ");
    text_append_u64(line, result.worst_vector);
    text_append(line, ")");
  }
}

SelftestSummary selftest_run() {
  emit_header(platform_info());
  SelftestSummary summary;
  TextLine line;
  const std::size_t count = selftest_check_count();
  for (std::size_t i = 0; i < count; ++i) {
    const CheckResult result = selftest_run_check(i);
    selftest_format_result(result, line);
    emit(line);
    if (result.passed) {
      ++summary.passed;
    } else {
      ++summary.failed;
    }
  }
  const std::size_t robots = robot::model_check_count();
  for (std::size_t i = 0; i < robots && i < kMaxRobotChecks; ++i) {
    const CheckResult result = run_robot_check(i);
    selftest_format_result(result, line);
    emit(line);
    if (result.passed) {
      ++summary.passed;
    } else {
      ++summary.failed;
    }
  }
  if (robots > kMaxRobotChecks) {
    ++summary.failed;  // a model the report cannot name is a failure, not a silent skip
  }
  for (std::size_t i = 0; i < kServoCheckCount; ++i) {
    const CheckResult result = run_servo_check(i);
    selftest_format_result(result, line);
    emit(line);
    if (result.passed) {
      ++summary.passed;
    } else {
      ++summary.failed;
    }
  }
  emit_summary(summary);
  return summary;
}

}  // namespace haptos::selftest
