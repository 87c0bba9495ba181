// Per-frame setup (host/viz/src/frame_setup): the shadow-casting light goes first, the shadow
// camera sees all of the scene, the ground receives what a flat upward surface would.
#include <gtest/gtest.h>

#include "frame_setup.hpp"

namespace haptos::viz {
namespace {

TEST(FrameSetup, ShadowCastingLightComesFirstAndAloneCasts) {
  Scene scene;
  scene.lights = studio_lights();
  std::swap(scene.lights[0], scene.lights[2]);  // the key light (the caster) last
  scene.lights[1].casts_shadow = true;          // a second caster: only the first one counts
  const std::vector<DirectionalLight> lights = shader_lights(scene);
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_TRUE(lights[0].casts_shadow);
  EXPECT_EQ(lights[0].direction, scene.lights[1].direction);
  EXPECT_FALSE(lights[1].casts_shadow);
  EXPECT_FALSE(lights[2].casts_shadow);

  scene.lights.assign(kMaxShaderLights + 2, DirectionalLight{});
  EXPECT_EQ(shader_lights(scene).size(), static_cast<std::size_t>(kMaxShaderLights));
}

TEST(FrameSetup, ShadowMapSeesTheWholeScene) {
  Bounds b;
  b.add({-0.4, -0.2, 0.0});
  b.add({0.6, 0.5, 1.1});
  const std::vector<DirectionalLight> lights = studio_lights();
  const ShadowSetup s = plan_shadow(lights, b, 1024);
  ASSERT_TRUE(s.on);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? b.max_m.x() : b.min_m.x(),
                            (corner & 2) ? b.max_m.y() : b.min_m.y(),
                            (corner & 4) ? b.max_m.z() : b.min_m.z());
    const Eigen::Vector3f t = (s.texture_matrix * p.cast<float>().homogeneous()).head<3>();
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(t[k], 0.0f) << corner;
      EXPECT_LE(t[k], 1.0f) << corner;
    }
  }
  // A point nearer the light has a smaller depth in the map.
  const Eigen::Vector3d c = b.center_m();
  const Eigen::Vector3d towards_light = -lights[0].direction.normalized() * 0.1;
  const float near = (s.texture_matrix * (c + towards_light).cast<float>().homogeneous()).z();
  const float far = (s.texture_matrix * c.cast<float>().homogeneous()).z();
  EXPECT_LT(near, far);
}

// One shadow texel per drawn pixel or so: a 2 × 2 supersampled 640 × 480 frame (drawn 1280 × 960)
// keeps the 1024² map the goldens were made with; a plain 640 × 480 one gets 512².
TEST(FrameSetup, ShadowMapFollowsTheDrawnPictureUpToTheRequestedSide) {
  EXPECT_EQ(shadow_map_side_px(1024, 1280, 960), 1024);
  EXPECT_EQ(shadow_map_side_px(1024, 640, 480), 512);
  EXPECT_EQ(shadow_map_side_px(1024, 1280, 720), 1024);
  EXPECT_EQ(shadow_map_side_px(1024, 2560, 1440), 1024);  // never above the request
  EXPECT_EQ(shadow_map_side_px(2048, 2560, 1440), 2048);
  EXPECT_EQ(shadow_map_side_px(1024, 160, 120), kMinShadowMap_px);  // never below the floor
  EXPECT_EQ(shadow_map_side_px(128, 640, 480), 128);                // a smaller request holds
}

TEST(FrameSetup, NoShadowWithoutACasterOrAScene) {
  std::vector<DirectionalLight> lights = studio_lights();
  EXPECT_FALSE(plan_shadow(lights, Bounds{}, 1024).on);
  Bounds b;
  b.add(Eigen::Vector3d::Zero());
  lights[0].casts_shadow = false;
  EXPECT_FALSE(plan_shadow(lights, b, 1024).on);
}

TEST(FrameSetup, GroundGetsAmbientSkyAndEachLightsCosine) {
  Scene scene;
  DirectionalLight down;
  down.direction = -Eigen::Vector3d::UnitZ();
  down.color = {0.5f, 0.5f, 0.5f};
  down.casts_shadow = true;
  DirectionalLight slanted;
  slanted.direction = Eigen::Vector3d(1.0, 0.0, -1.0).normalized();  // 45°: cos = 1/√2
  slanted.color = {0.2f, 0.2f, 0.2f};
  DirectionalLight below;  // shines upward: the ground's top never sees it
  below.direction = Eigen::Vector3d::UnitZ();
  below.color = {1.0f, 1.0f, 1.0f};
  scene.lights = {down, slanted, below};
  const std::vector<DirectionalLight> lights = shader_lights(scene);
  const GroundLight with_shadow = ground_light(scene, lights, true);
  EXPECT_NEAR(with_shadow.key.x(), 0.5f, 1e-6f);
  EXPECT_NEAR(with_shadow.base.x(), scene.ambient.sky.x() + 0.2f / std::sqrt(2.0f), 1e-6f);
  const GroundLight without = ground_light(scene, lights, false);
  EXPECT_NEAR(without.key.x(), 0.0f, 1e-6f);
  EXPECT_NEAR(without.base.x(), with_shadow.base.x() + 0.5f, 1e-6f);
}

}  // namespace
}  // namespace haptos::viz
