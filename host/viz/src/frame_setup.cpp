#include "frame_setup.hpp"

#include <algorithm>
#include <cmath>

#include "haptos/viz/camera.hpp"

namespace haptos::viz {
namespace {

// The shadow camera sits this many scene radii back from the centre, and sees twice as deep.
constexpr double kShadowDistancePerRadius = 2.0;
// Normal offset of shadow lookups, in shadow-map texels.
constexpr double kShadowNormalOffset_texels = 1.5;
constexpr double kMinShadowRadius_m = 0.05;

Eigen::Matrix4d orthographic(double half_width, double near_m, double far_m) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 1.0 / half_width;
  m(1, 1) = 1.0 / half_width;
  m(2, 2) = -2.0 / (far_m - near_m);
  m(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return m;
}

// Clip coordinates [-1, 1] → texture coordinates [0, 1], for the shadow-map lookup.
Eigen::Matrix4d clip_to_texture() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity() * 0.5;
  m.col(3) = Eigen::Vector4d(0.5, 0.5, 0.5, 1.0);
  return m;
}

}  // namespace

int shadow_map_side_px(int requested_px, int drawn_width_px, int drawn_height_px) {
  const int longer_px = std::max(drawn_width_px, drawn_height_px);
  int side_px = kMinShadowMap_px;
  while (side_px * 2 <= longer_px && side_px * 2 <= requested_px) side_px *= 2;
  return std::min(side_px, requested_px);
}

Eigen::Vector3f to_linear(const Rgba& c) {
  return {c.r * c.r, c.g * c.g, c.b * c.b};
}

std::vector<DirectionalLight> shader_lights(const Scene& scene) {
  std::vector<DirectionalLight> lights;
  const auto caster = std::find_if(scene.lights.begin(), scene.lights.end(),
                                   [](const DirectionalLight& l) { return l.casts_shadow; });
  if (caster != scene.lights.end()) lights.push_back(*caster);
  for (auto it = scene.lights.begin(); it != scene.lights.end(); ++it) {
    if (it == caster) continue;
    DirectionalLight l = *it;
    l.casts_shadow = false;
    lights.push_back(l);
  }
  if (lights.size() > static_cast<std::size_t>(kMaxShaderLights)) lights.resize(kMaxShaderLights);
  return lights;
}

ShadowSetup plan_shadow(const std::vector<DirectionalLight>& lights, const Bounds& bounds,
                        int map_px) {
  ShadowSetup s;
  if (lights.empty() || !lights.front().casts_shadow || bounds.empty()) return s;
  s.on = true;
  const Eigen::Vector3d dir = lights.front().direction.normalized();
  const double radius_m = std::max(bounds.radius_m(), kMinShadowRadius_m);
  Camera light_camera;
  light_camera.target_m = bounds.center_m();
  light_camera.position_m = light_camera.target_m - kShadowDistancePerRadius * radius_m * dir;
  light_camera.up = std::abs(dir.z()) > 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix4d light_view_proj =
      orthographic(radius_m, 0.0, 2.0 * kShadowDistancePerRadius * radius_m) *
      view_matrix(light_camera);
  s.light_view_proj = light_view_proj.cast<float>();
  s.texture_matrix = (clip_to_texture() * light_view_proj).cast<float>();
  s.offset_m = static_cast<float>(kShadowNormalOffset_texels * 2.0 * radius_m / map_px);
  return s;
}

GroundLight ground_light(const Scene& scene, const std::vector<DirectionalLight>& lights,
                         bool shadow_on) {
  GroundLight g{scene.ambient.sky, Eigen::Vector3f::Zero()};
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const float n_dot_l = static_cast<float>(std::max(-lights[i].direction.normalized().z(), 0.0));
    (i == 0 && shadow_on ? g.key : g.base) += lights[i].color * n_dot_l;
  }
  return g;
}

}  // namespace haptos::viz
