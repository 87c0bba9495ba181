#include "plot.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "haptos/telemetry/csv_export.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/telemetry_names.hpp"
#include "subprocess.hpp"

namespace haptos::viz::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kNsPerS = 1e9;
constexpr double kDegPerUrad = 1e-6 * 180.0 / std::numbers::pi;
constexpr double kNmPerUnm = 1e-6;
constexpr double kNPerMn = 1e-3;
constexpr int kSafetyStates = 6;  // BOOT .. SAFE STOP (supervisor.hpp)
constexpr const char* kPlotNames[] = {"joints", "torques", "force", "safety"};

fs::path tmp_of(const fs::path& p) { return p.parent_path() / (p.stem().string() + ".tmp" + p.extension().string()); }

// Columns: t_s, q_deg[n], tau_Nm[n], Fx Fy Fz |F| (N), safety_state.
void write_data(const Replay& replay, const fs::path& path) {
  std::ofstream out(path);
  for (const wire::TelemetryFrame& f : replay.telemetry) {
    out << static_cast<double>(f.t_ns - replay.t0_ns()) / kNsPerS;
    for (std::size_t k = 0; k < f.n_joints; ++k) out << ' ' << f.q_urad[k] * kDegPerUrad;
    for (std::size_t k = 0; k < f.n_joints; ++k) out << ' ' << f.tau_cmd_uNm[k] * kNmPerUnm;
    const double fx = f.force_sensor_mN[0] * kNPerMn;
    const double fy = f.force_sensor_mN[1] * kNPerMn;
    const double fz = f.force_sensor_mN[2] * kNPerMn;
    out << ' ' << fx << ' ' << fy << ' ' << fz << ' ' << std::sqrt(fx * fx + fy * fy + fz * fz)
        << ' ' << static_cast<int>(f.safety_state) << '\n';
  }
  if (!out) throw VizError(path.string() + ": cannot write the plot data");
}

std::string quoted(const fs::path& p) {
  std::string s = "'";
  for (const char c : p.string()) s += c == '\'' ? std::string("''") : std::string(1, c);
  return s + "'";
}

std::string script(const Replay& replay, const fs::path& data, const fs::path& dir) {
  const int n = replay.telemetry.front().n_joints;
  std::ostringstream g;
  g << "set terminal pngcairo size " << kPlotWidth_px << "," << kPlotHeight_px
    << " font 'DejaVu Sans,11'\nset grid\nset key outside right\nset xlabel 't (s)'\n";
  g << "set output " << quoted(tmp_of(dir / "joints.png")) << "\nset ylabel 'joint angle (°)'\n"
    << "set title 'Joint angles'\nplot ";
  for (int k = 0; k < n; ++k)
    g << (k ? ", " : "") << quoted(data) << " using 1:" << 2 + k << " with lines lw 1.5 title 'q" << k + 1 << "'";
  g << "\nset output " << quoted(tmp_of(dir / "torques.png"))
    << "\nset ylabel 'torque (N·m)'\nset title 'Commanded joint torques (after safety)'\nplot ";
  for (int k = 0; k < n; ++k)
    g << (k ? ", " : "") << quoted(data) << " using 1:" << 2 + n + k << " with lines lw 1.5 title 'τ" << k + 1 << "'";
  const int f0 = 2 + 2 * n;
  g << "\nset output " << quoted(tmp_of(dir / "force.png"))
    << "\nset ylabel 'force (N)'\nset title 'F/T force, sensor frame'\nplot "
    << quoted(data) << " using 1:" << f0 << " with lines title 'Fx', "
    << quoted(data) << " using 1:" << f0 + 1 << " with lines title 'Fy', "
    << quoted(data) << " using 1:" << f0 + 2 << " with lines title 'Fz', "
    << quoted(data) << " using 1:" << f0 + 3 << " with lines lw 2 lc 'black' title '|F|'\n";
  g << "set output " << quoted(tmp_of(dir / "safety.png"))
    << "\nset ylabel ''\nset title 'Safety state and fault events'\nset yrange [-0.5:"
    << kSafetyStates - 0.5 << "]\nset ytics (";
  for (int s = 0; s < kSafetyStates; ++s)
    g << (s ? ", " : "") << "'" << safety_state_name(static_cast<std::uint8_t>(s)) << "' " << s;
  g << ")\n";
  int arrow = 1;
  for (const wire::EventFrame& e : replay.events) {
    if (e.severity != wire::Severity::kFault) continue;
    const double t_s = static_cast<double>(static_cast<std::int64_t>(e.t_ns - replay.t0_ns())) / kNsPerS;
    g << "set arrow " << arrow << " from " << t_s << ", graph 0 to " << t_s
      << ", graph 1 nohead lc 'red' dt 2\n";
    g << "set label " << arrow << " " << quoted(e.text.data()) << " at " << t_s
      << ", graph 0.03 rotate by 90 left offset -0.8,0 tc 'red' font ',9'\n";
    ++arrow;
  }
  g << "plot " << quoted(data) << " using 1:" << f0 + 4
    << " with steps lw 2 lc 'blue' title 'state'\nunset output\n";
  return g.str();
}

void write_csv(const fs::path& recording, wire::FrameKind kind, const fs::path& path,
               std::ostream& err) {
  const fs::path tmp = tmp_of(path);
  try {
    telemetry::RecordingReader reader(recording);
    std::ofstream out(tmp);
    telemetry::export_csv(reader, kind, out);
    out.close();
    if (!out) throw VizError(tmp.string() + ": cannot write");
    fs::rename(tmp, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    err << "haptos-viz: warning: no " << path.filename().string() << ": " << e.what() << "\n";
  }
}

}  // namespace

void write_plots(const fs::path& recording, const Replay& replay, const fs::path& dir,
                 std::ostream& err) {
  if (replay.telemetry.empty()) throw VizError(recording.string() + ": no telemetry frames to plot");
  if (find_on_path("gnuplot").empty()) {
    throw VizError("--plot: gnuplot is not on PATH (Debian package gnuplot-nox)");
  }
  fs::create_directories(dir);
  const fs::path data = dir / ".telemetry.plotdata.tmp";
  write_data(replay, data);
  bool ok = false;
  try {
    PipeToProgram gnuplot({"gnuplot"});
    gnuplot.write(script(replay, data, dir));
    ok = gnuplot.finish();
  } catch (const VizError&) {
    ok = false;
  }
  std::error_code ec;
  fs::remove(data, ec);
  for (const char* name : kPlotNames) {
    const fs::path png = dir / (std::string(name) + ".png");
    if (ok && fs::exists(tmp_of(png))) {
      fs::rename(tmp_of(png), png);
    } else {
      fs::remove(tmp_of(png), ec);
      ok = false;
    }
  }
  if (!ok) throw VizError("--plot: gnuplot failed (its message is above)");
  write_csv(recording, wire::FrameKind::kTelemetry, dir / "telemetry.csv", err);
  write_csv(recording, wire::FrameKind::kEvent, dir / "event.csv", err);
  err << "haptos-viz: plots and CSV in " << dir.string() << "\n";
}

}  // namespace haptos::viz::cli
