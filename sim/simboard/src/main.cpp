// haptos-simboard: runs one scenario against haptos-fw and leaves its outputs (sim/scenarios/
// README.md). Exit status: 0 every [expect] check holds; 1 a check failed or the run broke
// down; 2 bad flags or a bad scenario (nothing written).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "bench_report.hpp"
#include "expectations.hpp"
#include "haptos/scenario/parse.hpp"
#include "haptos/telemetry/recording.hpp"
#include "outputs.hpp"
#include "run.hpp"
#include "tool_checks.hpp"

namespace {

constexpr int kExitPass = 0;
constexpr int kExitFail = 1;
constexpr int kExitUsage = 2;

// The firmware beside this program in the build tree (HAPTOS_FIRMWARE_RELATIVE, set by CMake).
std::string default_firmware() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    return HAPTOS_FIRMWARE_RELATIVE;
  }
  return (self.parent_path() / HAPTOS_FIRMWARE_RELATIVE).lexically_normal().string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace haptos;
  CLI::App app{"haptos-simboard: the PUMA 560 sim board; runs a scenario against haptos-fw"};
  std::string scenario_path;
  std::string out_dir;
  simboard::RunOptions options;
  options.firmware_path = default_firmware();
  options.models_dir = HAPTOS_MODELS_DIR;
  bool check_only = false;
  std::string bench_json;
  app.add_option("scenario", scenario_path, "scenario TOML (sim/scenarios/README.md)")->required();
  app.add_option("--out", out_dir, "output directory (default: [output] dir or out/run/<name>)");
  app.add_flag("--realtime", options.realtime, "pace the loop in real time (default: lockstep)");
  app.add_option("--firmware", options.firmware_path, "haptos-fw to run");
  app.add_option("--models-dir", options.models_dir, "directory of <robot>.drive.toml");
  app.add_flag("--quiet", options.quiet, "no progress lines on stderr");
  app.add_flag("--check", check_only, "validate the scenario only; run nothing, write nothing");
  app.add_option("--bench-json", bench_json,
                 "also write the real-time benchmark report (cycle times, jitter, compute) here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-simboard: %s (--help)\n", e.what());
    return kExitUsage;
  }

  scenario::Scenario s;
  try {
    s = scenario::load_scenario(scenario_path);
    static_cast<void>(simboard::resolve_tool_params(s));
    simboard::validate_tool_expect(s);
  } catch (const scenario::ScenarioError& e) {
    std::fprintf(stderr, "haptos-simboard: %s\n", e.what());
    return kExitUsage;
  }
  options.realtime = options.realtime || s.run.mode == scenario::ClockMode::kRealtime;
  if (check_only) {
    std::printf("%s: ok\n", scenario_path.c_str());
    return kExitPass;
  }
  if (out_dir.empty()) {
    out_dir = s.output.dir.empty() ? "out/run/" + s.run.name : s.output.dir;
  }

  try {
    simboard::OutputDir dir{std::filesystem::path(out_dir)};
    telemetry::RecordingWriter recording(dir.temp_path("recording.htrec"));
    simboard::RunResult result = simboard::run_scenario(s, options, recording);
    recording.commit();
    std::vector<simboard::CheckResult> checks = simboard::evaluate_expectations(s, result.trace);
    checks.push_back({"firmware_stopped", !result.firmware_killed && result.firmware_exit == 0,
                      static_cast<double>(result.firmware_exit), 0, "exit status",
                      result.firmware_killed ? "haptos-fw ignored SIGINT and was killed"
                                             : "haptos-fw exited with " +
                                                   std::to_string(result.firmware_exit)});
    simboard::write_plant_csv(dir.temp_path("plant.csv"), result.trace);
    simboard::RunInfo info{options.firmware_path, options.realtime ? "realtime" : "lockstep",
                           result.firmware_exit, recording.frames()};
    simboard::write_summary_json(dir.temp_path("summary.json"), s, result.trace, info, checks);
    dir.commit();
    if (!bench_json.empty()) {
      simboard::write_bench_report(bench_json, s, result);
    }
    bool pass = true;
    for (const simboard::CheckResult& c : checks) {
      pass = pass && c.pass;
      std::printf("%-34s %s  %s\n", c.name.c_str(), c.pass ? "PASS" : "FAIL", c.detail.c_str());
    }
    std::printf("%s: %s (outputs in %s)\n", s.run.name.c_str(), pass ? "PASS" : "FAIL",
                out_dir.c_str());
    return pass ? kExitPass : kExitFail;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-simboard: %s: %s\n", s.run.name.c_str(), e.what());
    return kExitFail;
  }
}
