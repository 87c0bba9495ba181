#include "outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "haptos/scenario/parse.hpp"

namespace haptos::simboard {
namespace {

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::ofstream open_out(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(path.string() + ": cannot create the file");
  }
  return out;
}

}  // namespace

OutputDir::OutputDir(std::filesystem::path final_dir) : final_(std::move(final_dir)) {
  temp_ = final_;
  temp_ += ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  std::filesystem::remove_all(temp_, ec);
  std::filesystem::create_directories(temp_, ec);
  if (ec) {
    throw std::runtime_error(temp_.string() + ": cannot create the output directory: " +
                             ec.message());
  }
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove_all(temp_, ec);
  }
}

std::filesystem::path OutputDir::temp_path(const std::string& file) const { return temp_ / file; }

void OutputDir::commit() {
  std::error_code ec;
  std::filesystem::remove_all(final_, ec);
  std::filesystem::rename(temp_, final_, ec);
  if (ec) {
    throw std::runtime_error(final_.string() + ": cannot move the outputs in place: " +
                             ec.message());
  }
  committed_ = true;
}

void write_plant_csv(const std::filesystem::path& path, const RunTrace& trace) {
  std::ofstream out = open_out(path);
  out << "step,t_s";
  for (std::size_t j = 1; j <= scenario::kPumaJoints; ++j) out << ",q" << j << "_rad";
  for (std::size_t j = 1; j <= scenario::kPumaJoints; ++j) out << ",qd" << j << "_rad_per_s";
  for (std::size_t j = 1; j <= scenario::kPumaJoints; ++j) out << ",tau" << j << "_dac_Nm";
  out << ",px_m,py_m,pz_m,vx_m_per_s,vy_m_per_s,vz_m_per_s,fx_hand_N,fy_hand_N,fz_hand_N,"
         "kinetic_energy_J,power_on,watchdog_tripped,deadman_held,served,injected\n";
  char buf[32];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.9g", v);
    out << buf;
  };
  for (const StepSample& s : trace.steps) {
    out << s.step;
    put(s.t_s);
    for (const double v : s.q_rad) put(v);
    for (const double v : s.qd_rad_per_s) put(v);
    for (const double v : s.tau_dac_Nm) put(v);
    for (const double v : s.p_handle_m) put(v);
    for (const double v : s.v_handle_m_per_s) put(v);
    for (const double v : s.f_hand_N) put(v);
    put(s.kinetic_energy_J);
    out << ',' << int{s.power_on} << ',' << int{s.watchdog_tripped} << ',' << int{s.deadman_held}
        << ',' << int{s.served} << ',' << int{s.injected} << '\n';
  }
  if (!out) {
    throw std::runtime_error(path.string() + ": write failed");
  }
}

void write_summary_json(const std::filesystem::path& path, const scenario::Scenario& s,
                        const RunTrace& trace, const RunInfo& info,
                        const std::vector<CheckResult>& checks) {
  std::ofstream out = open_out(path);
  bool all = true;
  for (const CheckResult& c : checks) {
    all = all && c.pass;
  }
  std::uint32_t latched = 0;
  std::uint16_t last_code = 0;
  for (const TelemetrySample& t : trace.telemetry) {
    latched |= t.fault_latched;
    last_code = t.last_fault_code != 0 ? t.last_fault_code : last_code;
  }
  out << "{\n";
  out << "  \"scenario\": " << json_string(s.run.name) << ",\n";
  out << "  \"file\": " << json_string(s.file) << ",\n";
  out << "  \"robot\": " << json_string(s.run.robot) << ",\n";
  out << "  \"tool\": " << json_string(s.tool.name) << ",\n";
  out << "  \"mode\": " << json_string(info.mode) << ",\n";
  out << "  \"rate_Hz\": " << s.run.rate_Hz << ",\n";
  out << "  \"duration_s\": " << json_number(s.run.duration_s) << ",\n";
  out << "  \"seed\": " << s.run.seed << ",\n";
  out << "  \"firmware\": " << json_string(info.firmware) << ",\n";
  out << "  \"firmware_exit\": " << info.firmware_exit << ",\n";
  out << "  \"steps\": " << trace.steps.size() << ",\n";
  out << "  \"served_cycles\": " << trace.served_steps.size() << ",\n";
  out << "  \"telemetry_frames\": " << trace.telemetry.size() << ",\n";
  out << "  \"event_frames\": " << trace.events.size() << ",\n";
  out << "  \"recorded_frames\": " << info.recorded_frames << ",\n";
  out << "  \"rejected_datagrams\": " << trace.rejected_datagrams << ",\n";
  out << "  \"wall_time_s\": " << json_number(trace.wall_time_s) << ",\n";
  out << "  \"fault_latched_bits\": " << latched << ",\n";
  out << "  \"last_fault_code\": " << json_string(scenario::fault_code_name(last_code)) << ",\n";
  out << "  \"faults_injected\": [";
  for (std::size_t i = 0; i < s.faults.size(); ++i) {
    out << (i == 0 ? "" : ", ") << "{\"t_s\": " << json_number(s.faults[i].t_s)
        << ", \"kind\": " << json_string(scenario::fault_kind_name(s.faults[i].kind)) << "}";
  }
  out << "],\n";
  out << "  \"events\": [";
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    const EventSample& e = trace.events[i];
    out << (i == 0 ? "\n    " : ",\n    ") << "{\"cycle\": " << e.cycle << ", \"code\": " << e.code
        << ", \"severity\": " << int{e.severity} << ", \"text\": " << json_string(e.text) << "}";
  }
  out << (trace.events.empty() ? "],\n" : "\n  ],\n");
  out << "  \"checks\": [";
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const CheckResult& c = checks[i];
    out << (i == 0 ? "\n    " : ",\n    ") << "{\"name\": " << json_string(c.name)
        << ", \"pass\": " << (c.pass ? "true" : "false") << ", \"measured\": "
        << json_number(c.measured) << ", \"limit\": " << json_number(c.limit)
        << ", \"unit\": " << json_string(c.unit) << ", \"detail\": " << json_string(c.detail)
        << "}";
  }
  out << (checks.empty() ? "],\n" : "\n  ],\n");
  out << "  \"pass\": " << (all ? "true" : "false") << "\n}\n";
  if (!out) {
    throw std::runtime_error(path.string() + ": write failed");
  }
}

}  // namespace haptos::simboard
