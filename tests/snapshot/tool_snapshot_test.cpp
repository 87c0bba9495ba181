// The virtual tools' scenes against their goldens (tests/snapshots/tool_*.png), and for each one a
// changed state that must fail the comparison (the goldens can fail). Metric: snapshot.hpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "scenes.hpp"
#include "snapshot.hpp"
#include "tool_scenes.hpp"

namespace haptos::viz::snapshot {
namespace {

const std::filesystem::path kModels = HAPTOS_MODELS_DIR;

Image render(const ToolState& s) {
  return renderer().render(tool_state_scene(s), kWidth_px, kHeight_px);
}

void expect_golden(const ToolState& s) { EXPECT_TRUE(matches_golden(render(s), s.golden)); }

// The state changed by `change` must not pass as the golden of the unchanged one.
void expect_rejected(ToolState s, const char* what, const std::function<void(ToolState&)>& change) {
  if (updating_goldens()) GTEST_SKIP() << "goldens are being rewritten";
  change(s);
  const Comparison c = compare_images(render(s), read_png(golden_path(s.golden)));
  EXPECT_FALSE(c.matches()) << s.golden << ", " << what << ": " << c.differing_px
                            << " pixels differ, " << c.max_tile_differing_px << " in the worst tile";
  std::printf("snapshot sensitivity: %-24s %-34s %6.3f %% of pixels differ, %3d in the worst tile\n",
              s.golden.c_str(), what, 100.0 * c.differing_fraction(), c.max_tile_differing_px);
}

TEST(ToolSnapshot, Torus) { expect_golden(torus_state(kModels)); }
TEST(ToolSnapshot, Shift) { expect_golden(shift_state(kModels)); }
TEST(ToolSnapshot, Dumbbell) { expect_golden(dumbbell_state(kModels)); }
TEST(ToolSnapshot, CouplingUr5ePair) { expect_golden(coupling_state(kModels)); }
TEST(ToolSnapshot, PhantomContact) { expect_golden(phantom_contact_state(kModels)); }
TEST(ToolSnapshot, PhantomGuidance) { expect_golden(phantom_guidance_state(kModels)); }
TEST(ToolSnapshot, PhantomGuidancePlane) { expect_golden(phantom_guidance_plane_state(kModels)); }

TEST(ToolSnapshotSensitivity, TorusClosestPointMoved) {
  // θ1 0.25 → 0.30 rad: the virtual arm and the closest point move 15 mm, the overlay's θ₁ too.
  expect_rejected(torus_state(kModels), "theta1 + 0.05 rad", [](ToolState& s) {
    s.frame.tool_state[tools::torus::kTorusStateTheta1_urad] += 50'000;
  });
}

TEST(ToolSnapshotSensitivity, ShiftOtherGear) {
  // The engaged highlight moves from gear 3 to gear 4 (and the overlay says so).
  expect_rejected(shift_state(kModels), "gear 3 -> 4", [](ToolState& s) {
    s.frame.tool_state[tools::shift::kShiftStateGear] = 4;
  });
}

TEST(ToolSnapshotSensitivity, DumbbellWheelTurned) {
  // Wheel 1 turned 0.4 rad relative to the axle: only its spokes move — spin is visible.
  expect_rejected(dumbbell_state(kModels), "wheel 1 + 0.4 rad", [](ToolState& s) {
    s.frame.tool_state[tools::dumbbell::kWordWheelAngle_urad] += 400'000;
  });
}

TEST(ToolSnapshotSensitivity, CouplingVirtualArmMoved) {
  // The virtual arm's shoulder turned 0.1 rad: only the red-headed arm moves.
  expect_rejected(coupling_state(kModels), "virtual q1 + 0.1 rad", [](ToolState& s) {
    s.frame.tool_state[tools::kCouplingStateQ2_urad] += 100'000;
  });
}

TEST(ToolSnapshotSensitivity, PhantomDeeperDent) {
  // 4 → 8 mm into the plane: a deeper dent and another φ in the overlay.
  expect_rejected(phantom_contact_state(kModels), "phi -4 -> -8 mm", [](ToolState& s) {
    s.frame.tool_state[tools::phantom::kContactPhi_um] -= 4'000;
  });
}

TEST(ToolSnapshotSensitivity, PhantomTeacherAhead) {
  // The teacher's point 6 mm further along its circle (its path and the error line follow).
  expect_rejected(phantom_guidance_state(kModels), "teacher 6 mm ahead", [](ToolState& s) {
    s.frame.tool_state[tools::phantom::kGuidanceTeacher_um + 1] += 6'000;
  });
}

TEST(ToolSnapshotSensitivity, PhantomGuidancePlaneMissing) {
  // Mode 3 drawn as mode 0 (the circle in the air): the plane, its dent and λ must be missed.
  expect_rejected(phantom_guidance_plane_state(kModels), "plane mode 3 -> 0", [](ToolState& s) {
    namespace ph = tools::phantom;
    s.model.params.by_tool[ph::kPhantomGuidanceToolId][ph::kParamMode] = ph::kGuidanceModePid;
  });
}

}  // namespace
}  // namespace haptos::viz::snapshot
