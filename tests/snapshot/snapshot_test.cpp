// Golden renders (tests/snapshots/*.png): each fixed scene must match its golden under the metric
// of snapshot.hpp, and a deliberately changed scene must not.
#include <gtest/gtest.h>

#include <functional>
#include <numbers>

#include "haptos/viz/telemetry_scene.hpp"
#include "scenes.hpp"
#include "snapshot.hpp"

namespace haptos::viz::snapshot {
namespace {

const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
const std::filesystem::path kTestData = HAPTOS_VIZ_TEST_DATA;
constexpr double kPi = std::numbers::pi;

Image render(const Scene& scene) {
  return renderer().render(scene, kWidth_px, kHeight_px);
}

void expect_robot_golden(const char* urdf_name, const std::vector<double>& q, const char* title,
                         const char* golden) {
  const std::filesystem::path urdf = kModels / urdf_name;
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  EXPECT_TRUE(matches_golden(render(robot_scene_at(urdf, q, title)), golden));
}

TEST(Snapshot, Primitives) {
  EXPECT_TRUE(matches_golden(render(primitives_scene()), "primitives"));
}

TEST(Snapshot, TestArm) {
  EXPECT_TRUE(matches_golden(
      render(robot_scene_at(kTestData / "test_arm.urdf", {0.5, 0.6, 0.9, 0.015}, "test arm")),
      "test_arm"));
}

// The Robotics Toolbox's nominal pose qn = (0, π/4, π, 0, π/4, 0): arm forward, wrist down.
TEST(Snapshot, Puma560Nominal) {
  expect_robot_golden("puma560.urdf", {0.0, kPi / 4, kPi, 0.0, kPi / 4, 0.0}, "PUMA 560",
                      "puma560_nominal");
}

// UR's home pose (0, −π/2, π/2, −π/2, −π/2, 0): upper arm up, forearm forward, tool down.
TEST(Snapshot, Ur5eHome) {
  expect_robot_golden("ur5e.urdf", {0.0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0.0}, "UR5e",
                      "ur5e_home");
}

// Turned 17° to the side, upper arm raised 23°, lower arm 17° back toward the base.
TEST(Snapshot, Phantom10aWorking) {
  expect_robot_golden("phantom10a.urdf", {0.3, 0.4, -0.3}, "PHANToM 1.0A", "phantom10a_working");
}

// haptos-viz's telemetry scenes: the PUMA from a fixed telemetry state with the overlay and the
// force arrow at the handle, and the wall tool in contact with its plane.
TEST(Snapshot, TelemetryPuma560) {
  EXPECT_TRUE(matches_golden(render(telemetry_puma_scene(kModels)), "telemetry_puma560"));
}

TEST(Snapshot, TelemetryWall) {
  EXPECT_TRUE(matches_golden(render(telemetry_wall_scene(kModels)), "telemetry_wall"));
}

// A telemetry state that differs only in the measured force (overlay text and arrow length) must
// not pass as the golden: the telemetry goldens can fail.
TEST(SnapshotSensitivity, ChangedTelemetryStateIsRejected) {
  if (updating_goldens()) GTEST_SKIP() << "goldens are being rewritten";
  wire::TelemetryFrame frame = puma_telemetry_frame();
  frame.force_sensor_mN[2] = -25'000;  // 17.5 N → 26.6 N: a longer arrow, another number
  TelemetrySceneModel model{load_urdf(kModels / "puma560.urdf"), {}};
  FrameView view;
  view.width_px = kWidth_px;
  view.height_px = kHeight_px;
  const Comparison c = compare_images(render(telemetry_scene(model, frame, {}, view)),
                                      read_png(golden_path("telemetry_puma560")));
  EXPECT_FALSE(c.matches()) << c.differing_px << " pixels differ, " << c.max_tile_differing_px
                            << " in the worst tile";
}

// The metric must tell a changed scene from the golden, and let an invisible change pass.
TEST(SnapshotSensitivity, ChangedScenesAreRejectedInvisibleChangesAccepted) {
  if (updating_goldens()) GTEST_SKIP() << "goldens are being rewritten";
  const Image golden = read_png(golden_path("primitives"));
  struct Variant {
    const char* what;
    std::function<void(Scene&)> change;
    bool visible;
  };
  const std::vector<Variant> variants = {
      {"box moved 3 cm", [](Scene& s) { s.shapes[0].T_world_shape.translation().x() += 0.03; },
       true},
      {"box moved 2 mm", [](Scene& s) { s.shapes[0].T_world_shape.translation().x() += 0.002; },
       true},
      {"sphere green to teal",
       [](Scene& s) {
         s.shapes[2].material.color = {0.30f, 0.55f, 0.70f, 1.0f};
       },
       true},
      {"one digit of the title",
       [](Scene& s) { s.labels[0].text = "primitives — |F| = 3.5 N, θ = 30°"; }, true},
      {"trail 1 px wider", [](Scene& s) { s.lines[0].width_px += 1.0f; }, true},
      // 0.1 mm at 1.8 m moves the image by under 0.05 pixel.
      {"camera moved 0.1 mm", [](Scene& s) { s.camera.position_m.x() += 1e-4; }, false},
  };
  for (const Variant& v : variants) {
    Scene scene = primitives_scene();
    v.change(scene);
    const Comparison c = compare_images(render(scene), golden);
    EXPECT_EQ(c.matches(), !v.visible) << v.what << ": " << c.differing_px << " pixels differ, "
                                       << c.max_tile_differing_px << " in the worst tile";
    std::printf(
        "snapshot sensitivity: %-24s %6.3f %% of pixels differ, %3d in the worst tile -> %s\n",
        v.what, 100.0 * c.differing_fraction(), c.max_tile_differing_px,
        c.matches() ? "accepted" : "rejected");
  }
}

}  // namespace
}  // namespace haptos::viz::snapshot
