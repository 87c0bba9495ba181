// Corner stability of the shift pattern, in closed loop without the sim board's processes: the
// firmware's servo_step with the shift tool (the fixed-point image's code, app::build_servo_model)
// against the double-precision PUMA 560 plant (sim/plant) and a spring-damper hand, one process,
// deterministic. Seed 000 §4.3: "Larger n values result in sharper corners, which cause
// instabilities at the corners. The largest n value for stable operation may be identified
// experimentally" — this identifies it in simulation (haptos-shift-sweep prints the table).
//
// One run: the arm starts at the torus's handle point E(0, 0) (neutral, torus.hpp's pose); the
// hand's spring reference (1000 N/m, 20 N·s/m: a firm, co-contracted hand, README's range) moves
// at 0.1 m/s along the region to 5 mm short of a corner, waits there 0.4 s for the knob (the arm's
// friction makes it lag), then goes push_depth_m (10 mm: a 10 N push) past the corner along its
// diagonal,
// holds there for hold_s, then the hand lets go for release_s. Corner B (the block corner at
// (g - w, w_b), pushed toward (-1, 1)/√2: the knob rests on the rounded corner, both walls' normals
// turning under it, Fig. 4.4), or the gate end's outer corner at (g + w, h) (the outer curve's
// corner, pushed toward (1, 1)/√2, reached up the gate).
// Measured (plant truth, pattern coordinates of the handle's closest torus point):
//   hold amplitude     max over x, y of half the peak-to-peak excursion about the least-squares
//                      line in time (a steady creep is not an oscillation), from settle_s after
//                      the reference arrives to the end of the hold
//   release amplitude  the same over the last half of the release
//   energy gain        max over the run of KE(t) - W_hand(0, t) (the arm starts at rest): a
//                      passive loop cannot give the arm more kinetic energy than the hand put in
//   max outside        the largest distance outside the allowed region
// Stable: no fault, both amplitudes <= kOscillationLimit_m (issue 5: 0.5 mm after 0.2 s) and the
// energy gain <= kEnergyGainLimit_J.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace haptos::twins::shift {

inline constexpr double kOscillationLimit_m = 0.5e-3;
inline constexpr double kSettle_s = 0.2;
// The hand's work into the torus spring and walls is returned at most; a sampled-data wall that
// gains energy shows it as KE beyond the hand's work. 1 mJ: 100x the largest value seen in the
// stable runs at the default (the rounding of the work integral at the hand's 300 N/m).
inline constexpr double kEnergyGainLimit_J = 1e-3;

enum class Corner : int { kBlock = 0, kOuter = 1 };

struct CornerRunSpec {
  std::uint32_t rate_Hz = 1000;
  std::int32_t lame_n = 12;
  std::int32_t wall_stiffness_N_per_m = 12000;
  std::int32_t wall_damping_N_s_per_m = 20;
  std::int32_t preset = 0;  // 0 wide, 1 narrow
  Corner corner = Corner::kBlock;
  double hand_stiffness_N_per_m = 1000.0;
  double hand_damping_N_s_per_m = 20.0;
  double push_depth_m = 0.01;
  double hold_s = 0.6;
  double release_s = 0.4;
  // Past the firmware's guard: a wall the tool refuses (D <= K T / 2, wall_tool.hpp) is written
  // into the tool's parameters directly, so the sweep finds where the loop really goes unstable,
  // not only where the guard stops it (the firmware itself never runs such a wall).
  bool past_guard = false;
};

struct CornerRunResult {
  bool params_accepted = false;  // the firmware took every parameter (passivity, ranges)
  bool forced = false;           // refused, and written past the guard (spec.past_guard)
  bool faulted = false;
  double hold_amplitude_m = 0.0;
  double release_amplitude_m = 0.0;
  double energy_gain_J = 0.0;
  double max_outside_m = 0.0;
  double max_penetration_m = 0.0;  // the firmware's reported wall depth (state word 3)
  [[nodiscard]] bool stable() const;
};

// Half the largest peak-to-peak of x and y about their least-squares lines in t (0 for < 2
// samples): the oscillation measure of the rig and of the sim board's shift checks.
[[nodiscard]] double detrended_amplitude(const std::vector<double>& t_s,
                                         const std::vector<Eigen::Vector2d>& xy);

// One run; models_dir holds puma560.drive.toml (shared/models). Throws std::runtime_error on a
// missing model.
[[nodiscard]] CornerRunResult run_corner(const CornerRunSpec& spec,
                                         const std::filesystem::path& models_dir);

}  // namespace haptos::twins::shift
