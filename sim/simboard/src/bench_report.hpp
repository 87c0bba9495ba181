// The real-time HIL benchmark report (`./haptos bench hil`, issue 4): achieved rate, deadline
// misses, cycle time and jitter percentiles, and the firmware's compute time per cycle from its
// telemetry (compute_ns). Reported, never judged.
#pragma once

#include <filesystem>

#include "run.hpp"

namespace haptos::simboard {

// Writes the JSON to `path` and prints a table on stdout.
void write_bench_report(const std::filesystem::path& path, const scenario::Scenario& s,
                        const RunResult& result);

}  // namespace haptos::simboard
