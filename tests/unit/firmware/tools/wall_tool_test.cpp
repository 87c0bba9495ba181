// The wall's force law and its parameter checks (no robot model needed):
// F = k x + b ẋ inside (x > 0), zero outside, never pulling, capped deep inside (F >= 0 even when the hand withdraws
// faster than the spring pushes); set_tool_param refuses b <= k T / 2 (Colgate & Schenkel's
// sampled-wall relation, wall_tool.hpp) and a zero normal, at the servo rate it is given.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "haptos/fx/status.hpp"
#include "haptos/tools/wall_tool.hpp"

namespace haptos::tools {
namespace {

using robot::QPos;

// Force tolerance: two Q16 products (k x, b ẋ: half an LSB each, 7.6e-6 N) and the exact
// conversion to Q19: 1.6e-5 N; 2e-5 N.
constexpr double kForceTol_N = 2e-5;

TEST(WallForce, SpringPlusDamperInside) {
  constexpr std::int32_t kK = 2000;
  constexpr std::int32_t kB = 5;
  for (const double x : {1e-4, 1e-3, 5e-3, 2e-2}) {
    for (const double xdot : {-0.05, 0.0, 0.1, 0.5}) {
      const double expected = std::max(0.0, kK * x + kB * xdot);
      const double f = wall_force_N(kK, kB, QPos::from_double(x), QPos::from_double(xdot)).to_double();
      EXPECT_NEAR(f, expected, kForceTol_N) << "x " << x << " xdot " << xdot;
    }
  }
}

TEST(WallForce, ZeroOutsideAndOnTheSurface) {
  for (const double x : {0.0, -1e-6, -0.01, -0.5}) {
    for (const double xdot : {-1.0, 0.0, 1.0}) {
      EXPECT_EQ(wall_force_N(kStiffnessMax_N_per_m, kDampingMax_N_s_per_m, QPos::from_double(x),
                             QPos::from_double(xdot))
                    .raw,
                0)
          << "x " << x << " xdot " << xdot;
    }
  }
}

TEST(WallForce, NeverPulls) {
  // 1 mm in, withdrawing at 1 m/s: k x + b ẋ = 2 - 50 N < 0, clamped to 0.
  const double f = wall_force_N(kStiffnessDefault_N_per_m, 50, QPos::from_double(1e-3),
                                QPos::from_double(-1.0))
                       .to_double();
  EXPECT_EQ(f, 0.0);
}

TEST(WallForce, DeepInsideAStiffWallTheForceIsCappedWithoutAFlag) {
  // 1 m inside a 20000 N/m wall, pushed in at 5 m/s: the cap, and no saturation flag (which
  // would trip the supervisor's overflow fault).
  fx::clear_sticky();
  const double f = wall_force_N(kStiffnessMax_N_per_m, kDampingMax_N_s_per_m, QPos::from_double(1.0),
                                QPos::from_double(5.0))
                       .to_double();
  EXPECT_EQ(f, kWallForceMax_N);
  EXPECT_EQ(fx::sticky(), fx::Status::kNone);
  // Beyond x_max the spring stops growing: 0.1 m and 0.5 m give the same force.
  const double at_max = wall_force_N(kStiffnessDefault_N_per_m, 0, QPos::from_double(kPenetrationMax_m),
                                     QPos::zero())
                            .to_double();
  EXPECT_NEAR(at_max, kStiffnessDefault_N_per_m * kPenetrationMax_m, kForceTol_N);
  EXPECT_EQ(wall_force_N(kStiffnessDefault_N_per_m, 0, QPos::from_double(0.5), QPos::zero()).to_double(),
            at_max);
}

runtime::ToolState wall_defaults() {
  runtime::ToolState s;
  reset_tool_state(kWallTool, s);
  return s;
}

TEST(WallParams, DefaultsArePassiveAtEveryRate) {
  for (const std::uint32_t rate : {1000U, 2000U, 4000U}) {
    EXPECT_TRUE(wall_params_ok(wall_defaults().params, rate)) << rate;
  }
}

TEST(WallParams, DampingAtOrBelowKTOver2IsRefused) {
  runtime::ToolState s = wall_defaults();
  // 1 kHz: k = 2000 N/m needs b > 1 N·s/m.
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 2, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 1, 1000));
  EXPECT_EQ(s.params[4], 2);  // unchanged by the refusal
  // At 4 kHz the same wall needs only b > 0.25: 1 N·s/m is enough.
  EXPECT_TRUE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 1, 4000));
  // Stiffening past 2 b / T is refused too: b = 1, 4 kHz → k < 8000.
  EXPECT_TRUE(set_tool_param(kWallTool, s, kParamStiffness_N_per_m, 7999, 4000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamStiffness_N_per_m, 8000, 4000));
  EXPECT_EQ(s.params[3], 7999);
  // The stiffest wall at 1 kHz, 20000 N/m, needs b > 10 N·s/m.
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 11, 1000));
  EXPECT_TRUE(set_tool_param(kWallTool, s, kParamStiffness_N_per_m, kStiffnessMax_N_per_m, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 10, 1000));
  // No spring: any damping, zero included.
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamStiffness_N_per_m, 0, 1000));
  EXPECT_TRUE(set_tool_param(kWallTool, s, kParamDamping_N_s_per_m, 0, 1000));
}

TEST(WallParams, ZeroNormalAndOutOfRangeAreRefused) {
  runtime::ToolState s = wall_defaults();
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamNormalX_permille, 500, 1000));
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamNormalZ_permille, 0, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamNormalX_permille, 0, 1000));  // all three zero
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamOffset_mm, kOffsetMax_mm + 1, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamStiffness_N_per_m, -1, 1000));
  // The box needs no normal, but half sizes of at least 1 mm.
  ASSERT_TRUE(set_tool_param(kWallTool, s, kParamShape, kWallShapeBox, 1000));
  EXPECT_TRUE(set_tool_param(kWallTool, s, kParamNormalX_permille, 0, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamBoxHalfY_mm, 0, 1000));
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamShape, 2, 1000));
  // Back to the plane with every normal component zero: refused.
  EXPECT_FALSE(set_tool_param(kWallTool, s, kParamShape, kWallShapePlane, 1000));
}

}  // namespace
}  // namespace haptos::tools
