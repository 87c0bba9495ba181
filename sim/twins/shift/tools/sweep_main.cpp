// haptos-shift-sweep: the shift pattern's corner stability over the Lamé exponent n and the wall
// stiffness at each servo rate (issue 5; seed 000 §4.3: "the largest n value for stable operation
// may be identified experimentally"). Each cell is one corner_rig run (the firmware's servo_step
// with the shift tool against the double PUMA plant and a 300 N/m hand pushing 15 mm into the
// corner): "ok" when stable (hold and release oscillation <= 0.5 mm after 0.2 s, no energy gain,
// no fault), else "X" (or "-" when the firmware refuses the parameters, e.g. the passivity bound).
// Then, per rate, the largest stable n at each stiffness (0: none) and the largest stiffness
// stable at n = 12.
//
//   haptos-shift-sweep [--rates 1000,4000] [--stiffness 2000,4000,8000,16000]
//                      [--n-min 2] [--n-max 40] [--corner block|outer|both] [--damping 20]
//                      [--preset wide|narrow] [--models-dir DIR]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "haptos/twins/shift/corner_rig.hpp"

namespace {

using haptos::twins::shift::Corner;
using haptos::twins::shift::CornerRunResult;
using haptos::twins::shift::CornerRunSpec;

constexpr double kMmPerM = 1e3;
constexpr int kDefaultN = 12;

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
  std::vector<std::int32_t> stiffness{2000, 4000, 8000, 16000};
  std::int32_t n_min = 2;
  std::int32_t n_max = 40;
  std::int32_t damping = 20;
  std::string corner = "both";
  std::string preset = "wide";
  std::string models_dir = HAPTOS_MODELS_DIR;
  app.add_option("--rates", rates, "servo rates, Hz")->delimiter(',')->check(CLI::Range(1000, 4000));
  app.add_option("--stiffness", stiffness, "wall stiffness values, N/m")
      ->delimiter(',')
      ->check(CLI::Range(0, 20000));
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
        std::printf(" %9d", k);
      }
      std::printf("   (cell: ok/X and the worst oscillation amplitude, mm)\n");
      std::vector<std::int32_t> largest_n(stiffness.size(), 0);
      std::int32_t largest_k_at_default = 0;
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
            const CornerRunResult r = haptos::twins::shift::run_corner(spec, models_dir);
            cell.refused = cell.refused || !r.params_accepted;
            cell.stable = cell.stable && r.stable();
            cell.worst_amplitude_m =
                std::max({cell.worst_amplitude_m, r.hold_amplitude_m, r.release_amplitude_m});
          }
          if (cell.refused) {
            std::printf(" %9s", "-");
            continue;
          }
          std::printf("  %2s %5.3f", cell.stable ? "ok" : "X", cell.worst_amplitude_m * kMmPerM);
          if (cell.stable) {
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
      std::printf("\n  largest stable stiffness at n = %d: %d N/m\n", kDefaultN, largest_k_at_default);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-shift-sweep: %s\n", e.what());
    return 2;
  }
  return 0;
}
