// haptos-ursim: the emulated UR5e controller as a program (sim/devices/rtde/README.md).
//   haptos-ursim --port P [--lockstep] [--duration s] [--primary-port P2] [--out plant.csv] ...
// CSV columns: t_s, q_rad0..5, qd_rad_per_s0..5, tau_applied_Nm0..5, tau_command_Nm0..5 (the
// program's torque), g_Nm0..5 (g(q) at the start of the cycle), torque_mode, safety_mode,
// runtime_state.
// Prints "haptos-ursim: listening on 127.0.0.1:PORT" once it accepts clients, a summary line at
// the end; bad flags are one line on stderr and exit status 2.
//   haptos-ursim --scenario FILE.toml --fw PATH [--out DIR] [--quiet]
// runs a lockstep HIL scenario (sim/scenarios/ur5e/README.md): exit 0 when every check passed,
// 1 when one failed, 2 for a bad scenario or bad flags.
#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "haptos/devices/rtde/rtde_server.hpp"
#include "haptos/devices/rtde/ur_scenario_run.hpp"

namespace {

namespace rt = haptos::sim::devices::rtde;

std::atomic<bool> g_stop{false};

void on_signal(int /*signal*/) { g_stop.store(true); }

std::vector<double> parse_list(const std::string& flag, const std::string& text, std::size_t n) {
  std::vector<double> values;
  std::string token;
  std::stringstream in(text);
  while (std::getline(in, token, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != token.size()) {
      throw CLI::ValidationError(flag + ": '" + token + "' is not a number");
    }
    values.push_back(v);
  }
  if (values.size() != n) {
    throw CLI::ValidationError(flag + ": expected " + std::to_string(n) + " values, got " +
                               std::to_string(values.size()));
  }
  return values;
}

void write_csv_header(std::ofstream& out) {
  out << "t_s";
  for (const char* field : {"q_rad", "qd_rad_per_s", "tau_applied_Nm", "tau_command_Nm", "g_Nm"}) {
    for (std::size_t j = 0; j < rt::kJoints; ++j) {
      out << ',' << field << j;
    }
  }
  out << ",torque_mode,safety_mode,runtime_state\n";
}

void write_csv_row(std::ofstream& out, const rt::Ur5eController& c) {
  out << rt::controller_time_s(c) - rt::kBootTime_s;
  for (std::size_t j = 0; j < rt::kJoints; ++j) {
    out << ',' << c.state.q_rad[static_cast<Eigen::Index>(j)];
  }
  for (std::size_t j = 0; j < rt::kJoints; ++j) {
    out << ',' << c.state.qd_rad_per_s[static_cast<Eigen::Index>(j)];
  }
  for (double v : c.tau_applied_Nm) {
    out << ',' << v;
  }
  for (double v : c.tau_command_Nm) {
    out << ',' << v;
  }
  for (double v : c.tau_gravity_Nm) {
    out << ',' << v;
  }
  out << ',' << (c.torque_mode ? 1 : 0) << ',' << static_cast<int>(c.safety_mode) << ','
      << static_cast<int>(c.runtime_state) << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"haptos-ursim: an emulated UR5e controller with an RTDE server"};
  rt::ServerOptions server;
  rt::ControllerOptions controller;
  std::string models_dir = HAPTOS_MODELS_DIR;
  std::string q0_text;
  std::string version_text = "5.23.0.0";
  std::string gravity = "on";
  std::string out_path;
  bool deadman_released = false;
  std::string scenario_path;
  std::string fw_path;
  bool quiet = false;
  app.add_option("--port", server.port, "RTDE port (default 30004; 0: any free port)");
  app.add_option("--primary-port", server.primary_port,
                 "also accept a URScript program here (30001/30002); the program then waits for it");
  app.add_flag("--lockstep", server.lockstep, "step only when the client's inputs have arrived");
  app.add_option("--duration", server.duration_s, "simulated seconds to serve (default: until SIGINT)")
      ->check(CLI::PositiveNumber);
  app.add_option("--models-dir", models_dir, "folder with ur5e.drive.toml and ur5e.urdf");
  app.add_option("--q0", q0_text, "initial joint angles, 6 values in rad");
  app.add_option("--controller-version", version_text, "major.minor.bugfix.build (default 5.23.0.0)");
  app.add_option("--controller-gravity", gravity,
                 "on: direct_torque adds g(q) as the real controller does; off: it does not")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_flag("--deadman-released", deadman_released, "standard digital input 0 low");
  app.add_option("--out", out_path,
                 "CSV of the plant, one row per 2 ms cycle (with --scenario: the output folder)");
  app.add_option("--scenario", scenario_path, "run this lockstep HIL scenario (TOML) and check it");
  app.add_option("--fw", fw_path, "the haptos-fw executable a scenario runs");
  app.add_flag("--quiet", quiet, "with --scenario: print failed checks and the verdict only");
  try {
    app.parse(argc, argv);
    if (!scenario_path.empty() && fw_path.empty()) {
      throw CLI::ValidationError("--scenario needs --fw PATH (the haptos-fw to run)");
    }
    if (!q0_text.empty()) {
      const std::vector<double> q0 = parse_list("--q0", q0_text, rt::kJoints);
      std::copy(q0.begin(), q0.end(), controller.q0_rad.begin());
    }
    unsigned v[4] = {0, 0, 0, 0};
    char tail = 0;
    if (std::sscanf(version_text.c_str(), "%u.%u.%u.%u%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4) {
      throw CLI::ValidationError("--controller-version: expected major.minor.bugfix.build, got '" +
                                 version_text + "'");
    }
    controller.version = {v[0], v[1], v[2], v[3]};
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::Error& e) {
    std::cerr << "haptos-ursim: " << e.what() << '\n';
    return 2;
  }
  if (!scenario_path.empty()) {
    rt::UrScenario scenario;
    try {
      scenario = rt::load_ur_scenario(scenario_path);
    } catch (const rt::UrScenarioError& e) {
      std::cerr << "haptos-ursim: " << e.what() << '\n';
      return 2;
    }
    try {
      const std::string dir = out_path.empty() ? "out/" + scenario.name : out_path;
      return rt::run_ur_scenario(scenario, {fw_path, models_dir, dir, quiet});
    } catch (const std::exception& e) {
      std::cerr << "haptos-ursim: " << scenario_path << ": " << e.what() << '\n';
      return 1;
    }
  }
  controller.gravity_by_controller = gravity == "on";
  controller.deadman_held = !deadman_released;
  controller.program_playing = server.primary_port == 0U;

  try {
    rt::RtdeServer rtde(server, rt::make_controller(models_dir, controller));
    std::ofstream csv;
    if (!out_path.empty()) {
      csv.open(out_path);
      if (!csv) {
        std::cerr << "haptos-ursim: --out: cannot write " << out_path << '\n';
        return 2;
      }
      write_csv_header(csv);
      rtde.set_step_hook([&csv](const rt::Ur5eController& c) { write_csv_row(csv, c); });
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::printf("haptos-ursim: listening on 127.0.0.1:%u", static_cast<unsigned>(rtde.port()));
    if (rtde.primary_port() != 0U) {
      std::printf(", URScript on 127.0.0.1:%u", static_cast<unsigned>(rtde.primary_port()));
    }
    std::printf("\n");
    std::fflush(stdout);
    rtde.run(g_stop);
    const rt::ServerStats& s = rtde.stats();
    const rt::Ur5eController& c = rtde.controller();
    std::printf(
        "haptos-ursim: steps %llu, data packages %llu, inputs %llu, connections %llu, dropped "
        "%llu, bad packages %llu, protective stops %llu%s%s\n",
        static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.data_sent),
        static_cast<unsigned long long>(s.inputs_received),
        static_cast<unsigned long long>(s.connections),
        static_cast<unsigned long long>(s.dropped_not_reading),
        static_cast<unsigned long long>(s.bad_packages),
        static_cast<unsigned long long>(c.protective_stops), c.stop_reason.empty() ? "" : ": ",
        c.stop_reason.c_str());
  } catch (const std::exception& e) {
    std::cerr << "haptos-ursim: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
