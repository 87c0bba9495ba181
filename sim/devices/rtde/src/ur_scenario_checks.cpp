// The checks of a UR5e scenario (ur_scenario_checks.hpp).
#include "ur_scenario_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "haptos/safety/fault_codes.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"

namespace haptos::sim::devices::rtde {
namespace {

constexpr double kMicro = 1e-6;
constexpr double kMilliPerUnit = 1e3;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr std::uint8_t kStateIdle = 1;
constexpr std::uint8_t kStateActive = 3;
constexpr std::uint8_t kStateFault = 4;
// The hand must still pull this hard for the reach check to mean "held back" (N).
constexpr double kReachMinPull_N = 5.0;
// The window before a fault in which the program must have been applying torque (s).
constexpr double kActiveBefore_s = 0.1;

std::string latched_names(std::uint32_t bits) {
  std::string out;
  for (std::uint16_t code = 1; code <= safety::kFaultCodeLast; ++code) {
    if (((bits >> (code - 1U)) & 1U) != 0U) {
      if (!out.empty()) {
        out += ',';
      }
      out += ur_fault_name(code);
    }
  }
  return out.empty() ? "none" : out;
}

bool in(double t, double t0, double t1) { return t >= t0 && t < t1; }

double norm3(const std::array<std::int32_t, wire::kToolStateWords>& w, std::size_t at) {
  const double x = w[at];
  const double y = w[at + 1];
  const double z = w[at + 2];
  return std::sqrt(x * x + y * y + z * z);
}

void add(Verdict& v, const std::string& name, double value, double limit, const std::string& unit,
         bool passed) {
  v.checks.push_back({name, value, limit, unit, passed});
}

double first_fault_time(const UrScenario& s) {
  if (s.expect.fault_t_s) {
    return *s.expect.fault_t_s;
  }
  double t = s.duration_s;
  for (const UrFault& f : s.faults) {
    t = std::min(t, f.t_s);
  }
  return t;
}

void check_tracks(const UrScenario& s, const RunRecord& r, Verdict& v) {
  using namespace haptos::tools;
  for (const UrTrack& k : s.expect.track) {
    double sp = 0.0;
    double so = 0.0;
    int n = 0;
    double settled = 0.0;
    for (const TelemetryRow& t : r.telemetry) {
      const double ep = norm3(t.words, kCouplingStateEp_um) * kMicro;
      const double eo = norm3(t.words, kCouplingStateEo_urad) * kMicro;
      if (in(t.t_s, k.t0_s, k.t1_s)) {
        sp += ep * ep;
        so += eo * eo;
        ++n;
      }
      if (k.settle_max_mm && in(t.t_s, *k.settle_t_s, *k.settle_until_s)) {
        settled = std::max(settled, ep);
      }
    }
    const double rp_mm = n > 0 ? std::sqrt(sp / n) * kMilliPerUnit : INFINITY;
    const double ro_deg = n > 0 ? std::sqrt(so / n) / kDeg : INFINITY;
    if (k.ep_rms_max_mm) {
      add(v, k.name + ": e_p RMS", rp_mm, *k.ep_rms_max_mm, "mm", rp_mm <= *k.ep_rms_max_mm);
    }
    if (k.eo_rms_max_deg) {
      add(v, k.name + ": e_o RMS", ro_deg, *k.eo_rms_max_deg, "deg", ro_deg <= *k.eo_rms_max_deg);
    }
    if (k.settle_max_mm) {
      const double mm = settled * kMilliPerUnit;
      add(v, k.name + ": settled |e_p|", mm, *k.settle_max_mm, "mm", mm <= *k.settle_max_mm);
    }
  }
}

void check_wall(const UrScenario& s, const RunRecord& r, Verdict& v) {
  const UrExpect& e = s.expect;
  if (!e.wall_rel_tol || !e.wall_t0_s || !e.wall_t1_s) {
    return;
  }
  const auto k_it = s.params.find("wall_stiffness_N_per_m");
  const double k = k_it != s.params.end() ? static_cast<double>(k_it->second)
                                          : tools::kCouplingWallDefault_N_per_m;
  double pen = 0.0;
  int n_pen = 0;
  for (const TelemetryRow& t : r.telemetry) {
    if (in(t.t_s, *e.wall_t0_s, *e.wall_t1_s)) {
      pen += t.words[tools::kCouplingStatePenetration_um] * kMicro;
      ++n_pen;
    }
  }
  double f = 0.0;
  int n_f = 0;
  for (const PlantRow& p : r.plant) {
    if (in(p.t_s, *e.wall_t0_s, *e.wall_t1_s)) {
      f += p.f_hand_N.x();  // the hand pushes along +x, into the wall (normal -x)
      ++n_f;
    }
  }
  const double mean_pen = n_pen > 0 ? pen / n_pen : 0.0;
  const double expected = n_f > 0 ? (f / n_f) / k : 0.0;
  const double rel = expected > 0.0 ? std::abs(mean_pen - expected) / expected : INFINITY;
  add(v, "wall: penetration " + std::to_string(mean_pen * kMilliPerUnit) + " mm vs F/k " +
             std::to_string(expected * kMilliPerUnit) + " mm",
      rel, *e.wall_rel_tol, "relative", rel <= *e.wall_rel_tol);
}

void check_reach(const UrScenario& s, const RunRecord& r, Verdict& v) {
  const UrExpect& e = s.expect;
  if (!e.reach_margin_mm || !e.reach_t0_s || !e.reach_t1_s) {
    return;
  }
  const PlantRow* first = nullptr;
  double moved = 0.0;
  double pull = 0.0;
  int n = 0;
  for (const PlantRow& p : r.plant) {
    if (!in(p.t_s, *e.reach_t0_s, *e.reach_t1_s)) {
      continue;
    }
    first = first == nullptr ? &p : first;
    moved = std::max(moved, (p.p_handle_m - first->p_handle_m).norm());
    pull += p.f_hand_N.norm();
    ++n;
  }
  const double mm = moved * kMilliPerUnit;
  const double mean_pull = n > 0 ? pull / n : 0.0;
  add(v, "reach: the hand pulls (mean |F|)", mean_pull, kReachMinPull_N, "N (min)",
      mean_pull >= kReachMinPull_N);
  add(v, "reach: the real handle held back", mm, *e.reach_margin_mm, "mm", mm <= *e.reach_margin_mm);
}

void check_faults(const UrScenario& s, const RunRecord& r, Verdict& v) {
  const UrExpect& e = s.expect;
  std::uint32_t latched = 0;
  std::uint32_t flagged = 0;
  for (const TelemetryRow& t : r.telemetry) {
    latched |= t.fault_latched;
    flagged += t.fx_sticky != 0U ? 1U : 0U;
  }
  if (e.fault) {
    bool ok = false;
    if (*e.fault == "none") {
      ok = latched == 0U;
    } else {
      const auto code = ur_fault_code(*e.fault);
      ok = code && ((latched >> (*code - 1U)) & 1U) != 0U;
    }
    add(v, "fault " + *e.fault + " (latched: " + latched_names(latched) + ")", ok ? 1 : 0, 1, "",
        ok);
  }
  if (e.final_state && !r.telemetry.empty()) {
    const std::uint8_t st = r.telemetry.back().safety_state;
    const std::uint8_t want = *e.final_state == "idle"     ? kStateIdle
                              : *e.final_state == "active" ? kStateActive
                                                           : kStateFault;
    add(v, "final supervisor state " + *e.final_state, st, want, "state", st == want);
  }
  if (e.torque_off_within_ms) {
    const double t_f = first_fault_time(s);
    // The fault must strike a running coupling: direct_torque on just before it.
    bool on_before = false;
    for (const PlantRow& p : r.plant) {
      on_before = on_before || (in(p.t_s, t_f - kActiveBefore_s, t_f) && p.torque_mode);
    }
    add(v, "direct_torque on before the fault", on_before ? 1 : 0, 1, "", on_before);
    double off_ms = INFINITY;
    for (const PlantRow& p : r.plant) {
      if (p.t_s >= t_f && !p.torque_mode) {
        off_ms = (p.t_s - t_f) * kMilliPerUnit;
        break;
      }
    }
    add(v, "direct_torque off after the fault", off_ms, *e.torque_off_within_ms, "ms",
        off_ms <= *e.torque_off_within_ms);
  }
  if (e.protective_stops) {
    add(v, "protective stops" + (r.stop_reason.empty() ? "" : " (" + r.stop_reason + ")"),
        static_cast<double>(r.protective_stops), *e.protective_stops, "",
        r.protective_stops == *e.protective_stops);
  }
  if (e.no_fixed_point_flags) {
    add(v, "telemetry frames with fixed-point flags", flagged, 0, "", flagged == 0U);
  }
}

}  // namespace

TelemetryRow telemetry_row(const wire::TelemetryFrame& f, double t_s) {
  TelemetryRow r;
  r.t_s = t_s;
  r.safety_state = f.safety_state;
  r.fault_latched = f.fault_latched;
  r.fx_sticky = f.fx_sticky;
  r.compute_ns = f.compute_ns;
  r.ft_status = static_cast<std::uint8_t>(f.ft_status);
  r.force_sensor_mN = f.force_sensor_mN;
  r.words = f.tool_state;
  return r;
}

PlantRow plant_row(const Ur5eController& c, double t_s, const model::PoseD& T_handle) {
  PlantRow r;
  r.t_s = t_s;
  r.p_handle_m = T_handle.p;
  r.f_hand_N = c.F_hand_base.head<3>();
  for (std::size_t j = 0; j < kJoints; ++j) {
    r.q_rad[j] = c.state.q_rad[static_cast<Eigen::Index>(j)];
    r.tau_command_Nm[j] = c.tau_command_Nm[j];
  }
  r.torque_mode = c.torque_mode;
  r.safety_mode = static_cast<int>(c.safety_mode);
  return r;
}

Verdict check_run(const UrScenario& s, const RunRecord& r) {
  Verdict v;
  add(v, "haptos-fw exit status", r.fw_status, 0, "", r.fw_status == 0);
  add(v, "telemetry frames", static_cast<double>(r.telemetry.size()), 1, "(min)",
      !r.telemetry.empty());
  check_tracks(s, r, v);
  check_wall(s, r, v);
  check_reach(s, r, v);
  check_faults(s, r, v);
  if (s.expect.max_torque_Nm) {
    double worst = 0.0;
    for (const PlantRow& p : r.plant) {
      for (double t : p.tau_command_Nm) {
        worst = std::max(worst, std::abs(t));
      }
    }
    add(v, "max |tau| commanded", worst, *s.expect.max_torque_Nm, "N·m",
        worst <= *s.expect.max_torque_Nm);
  }
  v.passed = std::all_of(v.checks.begin(), v.checks.end(),
                         [](const CheckResult& c) { return c.passed; });
  return v;
}

void write_plant_csv(const RunRecord& r, const std::string& path) {
  std::ofstream out(path);
  out << "t_s,px_m,py_m,pz_m,fx_N,fy_N,fz_N";
  for (std::size_t j = 0; j < kJoints; ++j) {
    out << ",q_rad" << j;
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    out << ",tau_command_Nm" << j;
  }
  out << ",torque_mode,safety_mode\n";
  for (const PlantRow& p : r.plant) {
    out << p.t_s << ',' << p.p_handle_m.x() << ',' << p.p_handle_m.y() << ',' << p.p_handle_m.z()
        << ',' << p.f_hand_N.x() << ',' << p.f_hand_N.y() << ',' << p.f_hand_N.z();
    for (double q : p.q_rad) {
      out << ',' << q;
    }
    for (double t : p.tau_command_Nm) {
      out << ',' << t;
    }
    out << ',' << (p.torque_mode ? 1 : 0) << ',' << p.safety_mode << '\n';
  }
}

void write_telemetry_csv(const RunRecord& r, const std::string& path) {
  std::ofstream out(path);
  out << "t_s,safety_state,fault_latched,fx_sticky,compute_ns,ft_status,fx_mN,fy_mN,fz_mN";
  for (std::size_t w = 0; w < wire::kToolStateWords; ++w) {
    out << ",word" << w;
  }
  out << '\n';
  for (const TelemetryRow& t : r.telemetry) {
    out << t.t_s << ',' << int{t.safety_state} << ',' << t.fault_latched << ',' << t.fx_sticky << ','
        << t.compute_ns << ',' << int{t.ft_status};
    for (std::int32_t f : t.force_sensor_mN) {
      out << ',' << f;
    }
    for (std::int32_t w : t.words) {
      out << ',' << w;
    }
    out << '\n';
  }
}

namespace {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
    }
    out += ch;
  }
  return out + "\"";
}

}  // namespace

void write_summary(const UrScenario& s, const RunRecord& r, const Verdict& v,
                   const std::filesystem::path& dir) {
  std::ostringstream j;
  j << "{\n  \"scenario\": " << json_string(s.name) << ",\n  \"file\": " << json_string(s.file)
    << ",\n  \"passed\": " << (v.passed ? "true" : "false") << ",\n  \"duration_s\": "
    << s.duration_s << ",\n  \"rate_Hz\": " << s.rate_Hz << ",\n  \"wall_time_s\": " << r.wall_s
    << ",\n  \"telemetry_frames\": " << r.telemetry.size() << ",\n  \"plant_steps\": "
    << r.plant.size() << ",\n  \"protective_stops\": " << r.protective_stops
    << ",\n  \"fw_exit_status\": " << r.fw_status << ",\n  \"checks\": [\n";
  for (std::size_t i = 0; i < v.checks.size(); ++i) {
    const CheckResult& c = v.checks[i];
    j << "    {\"name\": " << json_string(c.name) << ", \"value\": "
      << (std::isfinite(c.value) ? std::to_string(c.value) : std::string("null"))
      << ", \"limit\": " << c.limit << ", \"unit\": " << json_string(c.unit)
      << ", \"passed\": " << (c.passed ? "true" : "false") << "}"
      << (i + 1 < v.checks.size() ? ",\n" : "\n");
  }
  j << "  ]\n}\n";
  const std::filesystem::path tmp = dir / "summary.json.tmp";
  {
    std::ofstream out(tmp);
    out << j.str();
  }
  std::filesystem::rename(tmp, dir / "summary.json");
}

void print_verdict(const UrScenario& s, const RunRecord& r, const Verdict& v, bool quiet) {
  for (const CheckResult& c : v.checks) {
    if (!quiet || !c.passed) {
      std::printf("haptos-ursim: %s %s: %.4g (limit %.4g %s)\n", c.passed ? "ok  " : "FAIL",
                  c.name.c_str(), c.value, c.limit, c.unit.c_str());
    }
  }
  std::printf("haptos-ursim: scenario %s %s (%zu checks, %.1f s simulated in %.1f s)\n",
              s.name.c_str(), v.passed ? "passed" : "FAILED", v.checks.size(), s.duration_s,
              r.wall_s);
}

}  // namespace haptos::sim::devices::rtde
