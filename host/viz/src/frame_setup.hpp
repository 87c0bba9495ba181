// What a frame takes from the scene before drawing: the lights in the order the shaders want
// them, the shadow camera, and the light on the ground. Plain data and math, no OpenGL.
#pragma once

#include <vector>

#include "haptos/viz/scene.hpp"

namespace haptos::viz {

// Lights the shaders take (the mesh program's light arrays).
inline constexpr int kMaxShaderLights = 4;

// Gamma 2, as the shaders decode (kColour in shaders.cpp).
Eigen::Vector3f to_linear(const Rgba& c);

// The scene's lights as the shaders take them: the first shadow-casting light moved to the front
// (the shaders shadow light 0 only), at most kMaxShaderLights.
std::vector<DirectionalLight> shader_lights(const Scene& scene);

struct ShadowSetup {
  bool on = false;
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();  // world → shadow clip space
  Eigen::Matrix4f texture_matrix = Eigen::Matrix4f::Identity();  // world → shadow-map coordinates
  float offset_m = 0.0f;  // normal offset of the lookups against self-shadowing
};

// An orthographic shadow camera along light 0 that sees the whole bounding sphere of `bounds`;
// off when light 0 casts no shadow or there is nothing to cast one.
// The shadow map's side: the largest power of two not above the drawn picture's longer side
// (about one shadow texel per drawn pixel where the scene fills the view), at least
// kMinShadowMap_px and at most the requested side. The shadow pass fills the whole map, so a map
// larger than the picture costs more than the picture's own shading (1024² for a 640 × 480 frame
// cost a quarter of it on llvmpipe, measured) without a visibly sharper shadow.
inline constexpr int kMinShadowMap_px = 256;
int shadow_map_side_px(int requested_px, int drawn_width_px, int drawn_height_px);

ShadowSetup plan_shadow(const std::vector<DirectionalLight>& lights, const Bounds& bounds,
                        int map_px);

// What the upward-facing ground receives: everything but light 0's shadowed part (base), and
// light 0 where it is not in shadow (key).
struct GroundLight {
  Eigen::Vector3f base;
  Eigen::Vector3f key;
};

GroundLight ground_light(const Scene& scene, const std::vector<DirectionalLight>& lights,
                         bool shadow_on);

struct FrameSetup {
  Eigen::Vector3d eye_m;
  double px_per_m_at_1m;  // in the image drawn (supersampled when supersampling)
  std::vector<DirectionalLight> lights;
  Eigen::Matrix4f view_proj;
  ShadowSetup shadow;
};

}  // namespace haptos::viz
