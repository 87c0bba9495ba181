// Shapes → draw calls: every primitive becomes one or more scaled unit meshes (a capsule is a
// cylinder and two spheres, an arrow a cylinder and a cone), each with its model matrix.
#pragma once

#include <vector>

#include "haptos/viz/scene.hpp"

namespace haptos::viz {

enum class UnitMesh { kBox, kCylinder, kSphere, kCone, kCustom };

struct DrawItem {
  UnitMesh mesh = UnitMesh::kBox;
  const TriangleMesh* custom = nullptr;                 // for kCustom, owned by the scene's MeshRef
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();  // unit mesh → world
  const Material* material = nullptr;                   // owned by the scene's Shape
  bool translucent = false;
  Eigen::Vector3d centre_world_m = Eigen::Vector3d::Zero();  // for back-to-front sorting
  double round_radius_m = 0.0;  // radius of a cylinder, sphere or cone, for its level of detail
};

void append_draw_items(const Shape& shape, std::vector<DrawItem>& out);

// Opaque items first, from the nearest to the farthest (by centre), so that the depth test
// rejects what they hide before it is shaded (early z); then translucent ones from the farthest
// to the nearest, so that blending composites them in the order light would pass through them.
void sort_for_drawing(std::vector<DrawItem>& items, const Eigen::Vector3d& eye_world_m);

}  // namespace haptos::viz
