#include "bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace haptos::simboard {
namespace {

constexpr double kNsPerUs = 1000.0;
constexpr double kP50 = 0.50;
constexpr double kP99 = 0.99;

struct Stats {
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

Stats stats_of(std::vector<double> ns) {
  Stats s;
  if (ns.empty()) {
    return s;
  }
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(ns.size()))) - 1;
    return ns[std::min(i, ns.size() - 1)] / kNsPerUs;
  };
  s.p50_us = at(kP50);
  s.p99_us = at(kP99);
  s.max_us = ns.back() / kNsPerUs;
  return s;
}

}  // namespace

void write_bench_report(const std::filesystem::path& path, const scenario::Scenario& s,
                        const RunResult& result) {
  const double period_ns = 1e9 / s.run.rate_Hz;
  std::vector<double> cycle_ns;
  std::vector<double> jitter_ns;
  for (const std::uint32_t c : result.cycle_ns) {
    cycle_ns.push_back(static_cast<double>(c));
    jitter_ns.push_back(std::abs(static_cast<double>(c) - period_ns));
  }
  std::vector<double> compute_ns;
  for (const TelemetrySample& t : result.trace.telemetry) {
    compute_ns.push_back(static_cast<double>(t.compute_ns));
  }
  const Stats cycle = stats_of(cycle_ns);
  const Stats jitter = stats_of(jitter_ns);
  const Stats compute = stats_of(compute_ns);
  const double rate_Hz = result.trace.wall_time_s > 0.0
                             ? static_cast<double>(result.trace.served_steps.size()) /
                                   result.trace.wall_time_s
                             : 0.0;
  const std::size_t unserved = result.trace.steps.size() - result.trace.served_steps.size();

  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(path.string() + ": cannot create the benchmark report");
  }
  const auto block = [&](const char* name, const Stats& st, bool last) {
    out << "  \"" << name << "\": {\"p50_us\": " << st.p50_us << ", \"p99_us\": " << st.p99_us
        << ", \"max_us\": " << st.max_us << "}" << (last ? "\n" : ",\n");
  };
  out << "{\n  \"scenario\": \"" << s.run.name << "\",\n  \"rate_target_Hz\": " << s.run.rate_Hz
      << ",\n  \"duration_s\": " << s.run.duration_s << ",\n  \"rate_achieved_Hz\": " << rate_Hz
      << ",\n  \"cycles\": " << result.trace.steps.size()
      << ",\n  \"cycles_unanswered\": " << unserved
      << ",\n  \"deadline_misses\": " << result.deadline_misses
      << ",\n  \"telemetry_frames\": " << result.trace.telemetry.size() << ",\n";
  block("cycle_time", cycle, false);
  block("jitter", jitter, false);
  block("firmware_compute", compute, true);
  out << "}\n";

  std::printf("HIL benchmark: %s, %.0f s at %u Hz over loopback\n", s.run.name.c_str(),
              s.run.duration_s, s.run.rate_Hz);
  std::printf("  achieved rate        %10.1f Hz\n", rate_Hz);
  std::printf("  deadline misses      %10llu\n",
              static_cast<unsigned long long>(result.deadline_misses));
  std::printf("  unanswered cycles    %10zu\n", unserved);
  std::printf("  %-20s %10s %10s %10s\n", "", "p50 us", "p99 us", "max us");
  std::printf("  %-20s %10.1f %10.1f %10.1f\n", "cycle time", cycle.p50_us, cycle.p99_us,
              cycle.max_us);
  std::printf("  %-20s %10.1f %10.1f %10.1f\n", "jitter", jitter.p50_us, jitter.p99_us,
              jitter.max_us);
  std::printf("  %-20s %10.1f %10.1f %10.1f\n", "firmware compute", compute.p50_us,
              compute.p99_us, compute.max_us);
  std::printf("  report: %s\n", path.string().c_str());
}

}  // namespace haptos::simboard
