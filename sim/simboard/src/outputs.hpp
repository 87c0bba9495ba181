// The run's output directory, written atomically: everything goes to "<dir>.tmp-<pid>" first and
// is renamed to <dir> (replacing an older run) only when complete, so a failed or interrupted run
// leaves the previous outputs, never half of a new one.
//   recording.htrec  the firmware's telemetry and event frames (host/telemetry format)
//   plant.csv        ground truth, one row per servo step
//   summary.json     the run's numbers and every [expect] check
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "expectations.hpp"
#include "haptos/scenario/scenario.hpp"
#include "trace.hpp"

namespace haptos::simboard {

class OutputDir {
 public:
  // Creates the temp directory; throws std::runtime_error (one line) when it cannot.
  explicit OutputDir(std::filesystem::path final_dir);
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  ~OutputDir();  // removes the temp directory unless commit() ran

  [[nodiscard]] std::filesystem::path temp_path(const std::string& file) const;
  void commit();
  [[nodiscard]] const std::filesystem::path& final_dir() const noexcept { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

void write_plant_csv(const std::filesystem::path& path, const RunTrace& trace);

struct RunInfo {
  std::string firmware;
  std::string mode;  // "lockstep" / "realtime"
  int firmware_exit = 0;
  std::uint64_t recorded_frames = 0;
};

void write_summary_json(const std::filesystem::path& path, const scenario::Scenario& s,
                        const RunTrace& trace, const RunInfo& info,
                        const std::vector<CheckResult>& checks);

}  // namespace haptos::simboard
