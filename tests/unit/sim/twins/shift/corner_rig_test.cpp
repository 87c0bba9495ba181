// The shift tool in closed loop (corner_rig.hpp: the firmware's servo_step against the double
// PUMA plant): at the default n = 12, the default wall (12000 N/m, 20 N·s/m) and 1 kHz both corner
// kinds are stable — no fault, no oscillation beyond 0.5 mm after 0.2 s (issue 5), no energy gain
// beyond kEnergyGainLimit_J — and the knob stays within 2 mm of the region while a 10 N push
// holds it in the corner (10 N over 12000 N/m is 0.8 mm).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/twins/shift/corner_rig.hpp"

namespace haptos::twins::shift {
namespace {

constexpr double kMaxOutside_m = 2e-3;

TEST(ShiftCornerRig, DefaultIsStableAtBothCorners) {
  for (const Corner c : {Corner::kBlock, Corner::kOuter}) {
    CornerRunSpec spec;
    spec.lame_n = tools::shift::kLameExponentDefault;
    spec.wall_stiffness_N_per_m = tools::shift::kWallStiffnessDefault_N_per_m;
    spec.wall_damping_N_s_per_m = tools::shift::kWallDampingDefault_N_s_per_m;
    spec.rate_Hz = 1000;
    spec.corner = c;
    const CornerRunResult r = run_corner(spec, HAPTOS_MODELS_DIR);
    std::printf("corner %d: hold %.3f mm, release %.3f mm, energy gain %.3g J, outside %.3f mm, "
                "firmware depth %.3f mm\n",
                static_cast<int>(c), r.hold_amplitude_m * 1e3, r.release_amplitude_m * 1e3,
                r.energy_gain_J, r.max_outside_m * 1e3, r.max_penetration_m * 1e3);
    EXPECT_TRUE(r.params_accepted);
    EXPECT_FALSE(r.faulted);
    EXPECT_LE(r.hold_amplitude_m, kOscillationLimit_m);
    EXPECT_LE(r.release_amplitude_m, kOscillationLimit_m);
    EXPECT_LE(r.energy_gain_J, kEnergyGainLimit_J);
    EXPECT_LE(r.max_outside_m, kMaxOutside_m);
    // The push reached the wall: the firmware saw a penetration.
    EXPECT_GT(r.max_penetration_m, 1e-4);
    EXPECT_TRUE(r.stable());
  }
}

// The firmware refuses a wall that breaks the sampled-passivity bound D > K T / 2 (shift_tool.hpp):
// 16000 N/m needs more than 8 N·s/m at 1 kHz.
TEST(ShiftCornerRig, RefusesANonPassiveWall) {
  CornerRunSpec spec;
  spec.wall_stiffness_N_per_m = 16000;
  spec.wall_damping_N_s_per_m = 5;
  spec.hold_s = 0.3;
  spec.release_s = 0.3;
  const CornerRunResult r = run_corner(spec, HAPTOS_MODELS_DIR);
  EXPECT_FALSE(r.params_accepted);
}

// The sweep's limit on a reduced grid (haptos-shift-sweep prints the full table, README): both
// corners of the wide pattern with the default wall damping (20 N·s/m). At 4 kHz and n = 2 the
// wall is stable at 64 kN/m and not at 100 kN/m, which the firmware's passivity guard still
// admits there (D > K T / 2 = 12.5 N·s/m): the limit the sweep reports. At 1 kHz and the default
// n = 12 the 100 kN/m wall, refused by the guard (K T / 2 = 50 N·s/m), run past it is stable:
// the guard is conservative there.
bool stable_at(std::uint32_t rate_Hz, std::int32_t n, std::int32_t k, bool past_guard) {
  bool stable = true;
  for (const Corner c : {Corner::kBlock, Corner::kOuter}) {
    CornerRunSpec spec;
    spec.rate_Hz = rate_Hz;
    spec.lame_n = n;
    spec.wall_stiffness_N_per_m = k;
    spec.past_guard = past_guard;
    spec.corner = c;
    const CornerRunResult r = run_corner(spec, HAPTOS_MODELS_DIR);
    std::printf("%u Hz, n %d, K %d, corner %d: accepted %d, hold %.3f mm, release %.3f mm, "
                "energy gain %.3g J, fault %d\n",
                rate_Hz, n, k, static_cast<int>(c), r.params_accepted ? 1 : 0,
                r.hold_amplitude_m * 1e3, r.release_amplitude_m * 1e3, r.energy_gain_J,
                r.faulted ? 1 : 0);
    stable = stable && r.stable();
  }
  return stable;
}

TEST(ShiftCornerSweep, ReducedGridFindsTheStiffnessLimit) {
  constexpr std::int32_t kStableK_N_per_m = 64000;
  constexpr std::int32_t kUnstableK_N_per_m = 100000;
  EXPECT_TRUE(stable_at(4000, 2, kStableK_N_per_m, false));
  EXPECT_FALSE(stable_at(4000, 2, kUnstableK_N_per_m, false));
  EXPECT_TRUE(stable_at(1000, tools::shift::kLameExponentDefault, kUnstableK_N_per_m, true));
}

}  // namespace
}  // namespace haptos::twins::shift
