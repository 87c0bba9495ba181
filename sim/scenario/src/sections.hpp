// The scenario's sections, each read from its table by one function (parse.cpp, timeline.cpp).
#pragma once

#include <toml++/toml.h>

#include "haptos/scenario/scenario.hpp"
#include "table_reader.hpp"

namespace haptos::scenario::detail {

// Longest run a scenario may ask for: bounds the recording's size (1 h at 4 kHz ≈ 3.5 GB).
inline constexpr double kMaxDuration_s = 3600.0;
inline constexpr std::uint32_t kMinRate_Hz = 1000;  // servo_config kRateMin_Hz
inline constexpr std::uint32_t kMaxRate_Hz = 4000;  // haptos-fw's --rate limit (brief item 5)
inline constexpr std::uint32_t kMinPlantRate_Hz = 10000;  // issue 4: >= 10 kHz substeps
inline constexpr std::uint32_t kMaxSubsteps = 100;

void read_run(const TableReader& root, Scenario& s);
void read_tool(const TableReader& root, Scenario& s);
void read_plant(const TableReader& root, Scenario& s);
void read_sensor(const TableReader& root, Scenario& s);
void read_operator(const TableReader& root, Scenario& s);
void read_deadman(const TableReader& root, Scenario& s);
void read_controls(const TableReader& root, Scenario& s);
void read_faults(const TableReader& root, Scenario& s);
void read_expect(const TableReader& root, Scenario& s);
void read_output(const TableReader& root, Scenario& s);

// A time inside the run, [0, duration].
[[nodiscard]] double read_time(const TableReader& t, std::string_view key, const Scenario& s);
// [t0_s, t1_s] with t0 < t1 inside the run.
void read_interval(const TableReader& t, const Scenario& s, double& t0_s, double& t1_s);

}  // namespace haptos::scenario::detail
