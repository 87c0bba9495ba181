// haptos-shift-sweep: the shift pattern's corner stability over the Lamé exponent n and the wall
// stiffness at each servo rate (issue 5; seed 000 §4.3: "the largest n value for stable operation
// may be identified experimentally"). Each cell is one corner_rig run (the firmware's servo_step
// with the shift tool against the double PUMA plant and a 300 N/m hand pushing 15 mm into the
// corner): "ok" when stable (hold and release oscillation <= 0.5 mm after 0.2 s, no energy gain,
// no fault), else "X". A cell the firmware refuses (the passivity bound D > K T / 2) is run past
// the guard (corner_rig.hpp) and marked "*": the table shows where the loop really goes unstable
// and how much margin the guard keeps; with --guard such cells are "-" and not run.
// Then, per rate, the largest stable n at each stiffness (0: none; the largest n such that every
// n up to it is stable), the largest stiffness stable at n = 12, and the largest stiffness stable
// at every n.
//
//   haptos-shift-sweep [--rates 1000,4000] [--stiffness 4000,8000,16000,32000,64000,100000]
//                      [--n-min 2] [--n-max 40] [--corner block|outer|both] [--damping 20]
//                      [--preset wide|narrow] [--guard] [--models-dir DIR]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/twins/shift/corner_rig.hpp"

namespace {

using haptos::twins::shift::Corner;
using haptos::twins::shift::CornerRunResult;
using haptos::twins::shift::CornerRunSpec;

constexpr double kMmPerM = 1e3;
constexpr int kDefaultN = 12;
constexpr double kAmplitudePrintMax_mm = 99.999;  // a diverged run prints as 99.999

// A cell is stable when every corner asked for is.
struct Cell {
  bool refused = false;
  bool stable = true;
  double worst_amplitude_m = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Corner stability of the shift pattern over Lame exponent n and wall stiffness"};
  std::vector<std::uint32_t> rates{1000, 4000};
  std::vector<std::int32_t> stiffness{4000, 8000, 16000, 32000, 64000, 100000};
  bool guard = false;
  std::int32_t n_min = 2;
  std::int32_t n_max = 40;
  std::int32_t damping = 20;
  std::string corner = "both";
  std::string preset = "wide";
  std::string models_dir = HAPTOS_MODELS_DIR;
  app.add_option("--rates", rates, "servo rates, Hz")->delimiter(',')->check(CLI::Range(1000, 4000));
  app.add_option("--stiffness", stiffness, "wall stiffness values, N/m")
      ->delimiter(',')
      ->check(CLI::Range(0, haptos::tools::shift::kWallStiffnessMax_N_per_m));
  app.add_flag("--guard", guard, "skip the walls the firmware refuses instead of forcing them");
  app.add_option("--n-min", n_min, "smallest n (even)")->check(CLI::Range(2, 40));
  app.add_option("--n-max", n_max, "largest n (even)")->check(CLI::Range(2, 40));
  app.add_option("--damping", damping, "wall damping, N*s/m")->check(CLI::Range(0, 500));
  app.add_option("--corner", corner, "block, outer or both")
      ->check(CLI::IsMember({"block", "outer", "both"}));
  app.add_option("--preset", preset, "wide or narrow")->check(CLI::IsMember({"wide", "narrow"}));
  app.add_option("--models-dir", models_dir, "folder of puma560.drive.toml");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haptos-shift-sweep: %s\n", e.what());
    return 2;
  }
  if (n_min % 2 != 0 || n_max % 2 != 0 || n_min > n_max) {
    std::fprintf(stderr, "haptos-shift-sweep: --n-min and --n-max must be even, min <= max\n");
    return 2;
  }
  std::vector<Corner> corners;
  if (corner != "outer") {
    corners.push_back(Corner::kBlock);
  }
  if (corner != "block") {
    corners.push_back(Corner::kOuter);
  }
  try {
    for (const std::uint32_t rate : rates) {
      std::printf("\nrate %u Hz, %s pattern, wall damping %d N*s/m, corners %s\n", rate,
                  preset.c_str(), damping, corner.c_str());
      std::printf("  n \\ K [N/m]");
      for (const std::int32_t k : stiffness) {
        std::printf(" %10d", k);
      }
      std::printf("   (cell: ok/X, the worst oscillation amplitude in mm; * = past the guard)\n");
      std::vector<std::int32_t> largest_n(stiffness.size(), 0);
      std::vector<bool> unbroken(stiffness.size(), true);
      std::int32_t largest_k_at_default = 0;
      std::int32_t largest_k_every_n = 0;
      std::vector<bool> stable_every_n(stiffness.size(), true);
      for (std::int32_t n = n_min; n <= n_max; n += 2) {
        std::printf("  %3d        ", n);
        for (std::size_t i = 0; i < stiffness.size(); ++i) {
          Cell cell;
          for (const Corner c : corners) {
            CornerRunSpec spec;
            spec.rate_Hz = rate;
            spec.lame_n = n;
            spec.wall_stiffness_N_per_m = stiffness[i];
            spec.wall_damping_N_s_per_m = damping;
            spec.preset = preset == "narrow" ? 1 : 0;
            spec.corner = c;
            spec.past_guard = !guard;
            const CornerRunResult r = haptos::twins::shift::run_corner(spec, models_dir);
            cell.refused = cell.refused || !r.params_accepted;
            if (!r.params_accepted && !r.forced) {
              break;
            }
            cell.stable = cell.stable && r.stable();
            cell.worst_amplitude_m =
                std::max({cell.worst_amplitude_m, r.hold_amplitude_m, r.release_amplitude_m});
          }
          if (cell.refused && guard) {
            std::printf(" %10s", "-");
            stable_every_n[i] = false;
            continue;
          }
          std::printf(" %1s%2s %6.3f", cell.refused ? "*" : "", cell.stable ? "ok" : "X",
                      std::min(cell.worst_amplitude_m * kMmPerM, kAmplitudePrintMax_mm));
          unbroken[i] = unbroken[i] && cell.stable;
          stable_every_n[i] = stable_every_n[i] && cell.stable;
          if (unbroken[i]) {
            largest_n[i] = n;
          }
          if (cell.stable && n == kDefaultN) {
            largest_k_at_default = std::max(largest_k_at_default, stiffness[i]);
          }
        }
        std::printf("\n");
        std::fflush(stdout);
      }
      std::printf("  largest stable n:");
      for (std::size_t i = 0; i < stiffness.size(); ++i) {
        std::printf(" K=%d: %d;", stiffness[i], largest_n[i]);
      }
      for (std::size_t i = 0; i < stiffness.size(); ++i) {
        if (stable_every_n[i]) {
          largest_k_every_n = std::max(largest_k_every_n, stiffness[i]);
        }
      }
      std::printf("\n  largest stable stiffness at n = %d: %d N/m\n", kDefaultN, largest_k_at_default);
      std::printf("  largest stiffness stable at every n: %d N/m\n", largest_k_every_n);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-shift-sweep: %s\n", e.what());
    return 2;
  }
  return 0;
}
