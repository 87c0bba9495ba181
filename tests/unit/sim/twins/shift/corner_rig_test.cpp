// The shift tool in closed loop (corner_rig.hpp: the firmware's servo_step against the double
// PUMA plant): at the default n = 12, the default wall (12000 N/m, 20 N·s/m) and 1 kHz both corner
// kinds are stable — no fault, no oscillation beyond 0.5 mm after 0.2 s (issue 5), no energy gain
// beyond kEnergyGainLimit_J — and the knob stays within 2 mm of the region while a 10 N push
// holds it in the corner (10 N over 12000 N/m is 0.8 mm).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace haptos::twins::shift
