// What a UR5e scenario run recorded, the checks of its [expect] (ur_scenario.hpp) and the
// outputs: plant.csv, summary.json, the verdict line.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "haptos/devices/rtde/ur5e_controller.hpp"
#include "haptos/devices/rtde/ur_scenario.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::sim::devices::rtde {

struct TelemetryRow {
  double t_s = 0.0;
  std::uint8_t safety_state = 0;
  std::uint32_t fault_latched = 0;
  std::uint32_t fx_sticky = 0;
  std::uint32_t compute_ns = 0;
  std::uint8_t ft_status = 0;
  std::array<std::int32_t, 3> force_sensor_mN{};
  std::array<std::int32_t, wire::kToolStateWords> words{};
};

struct PlantRow {
  double t_s = 0.0;
  Eigen::Vector3d p_handle_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_hand_N = Eigen::Vector3d::Zero();
  std::array<double, kJoints> q_rad{};
  std::array<double, kJoints> tau_command_Nm{};
  bool torque_mode = false;
  int safety_mode = 0;
};

struct RunRecord {
  std::vector<TelemetryRow> telemetry;
  std::vector<PlantRow> plant;
  int fw_status = -1;
  std::uint64_t protective_stops = 0;
  std::string stop_reason;
  double wall_s = 0.0;
};

struct CheckResult {
  std::string name;
  double value = 0.0;
  double limit = 0.0;
  std::string unit;
  bool passed = false;
};

struct Verdict {
  std::vector<CheckResult> checks;
  bool passed = false;
};

[[nodiscard]] TelemetryRow telemetry_row(const wire::TelemetryFrame& f, double t_s);
[[nodiscard]] PlantRow plant_row(const Ur5eController& c, double t_s, const model::PoseD& T_handle);

[[nodiscard]] Verdict check_run(const UrScenario& s, const RunRecord& r);

void write_plant_csv(const RunRecord& r, const std::string& path);
// t_s, safety_state, fault_latched, fx_sticky, compute_ns, ft_status, force_sensor_mN0..2, the 24
// tool words (the coupling's: coupling_tool.hpp).
void write_telemetry_csv(const RunRecord& r, const std::string& path);
void write_summary(const UrScenario& s, const RunRecord& r, const Verdict& v,
                   const std::filesystem::path& dir);
void print_verdict(const UrScenario& s, const RunRecord& r, const Verdict& v, bool quiet);

}  // namespace haptos::sim::devices::rtde
