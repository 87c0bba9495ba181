#include "draw_list.hpp"

#include <algorithm>

namespace haptos::viz {
namespace {

// A rotation taking +z onto direction d (any, when d is zero).
Eigen::Matrix3d z_onto(const Eigen::Vector3d& d) {
  if (d.norm() <= 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
}

void push(std::vector<DrawItem>& out, const Shape& shape, UnitMesh mesh, const TriangleMesh* custom,
          const Eigen::Isometry3d& T_shape_part, const Eigen::Vector3d& scale) {
  const Eigen::Isometry3d T_world_part = shape.T_world_shape * T_shape_part;
  Eigen::Affine3d model = Eigen::Affine3d(T_world_part) * Eigen::Scaling(scale);
  DrawItem item;
  item.mesh = mesh;
  item.custom = custom;
  item.model = model.matrix().cast<float>();
  item.material = &shape.material;
  item.translucent = shape.material.color.a < 1.0f;
  item.centre_world_m = T_world_part.translation();
  const Eigen::Vector3d s = scale.cwiseAbs();
  if (mesh == UnitMesh::kSphere) item.round_radius_m = s.maxCoeff();
  if (mesh == UnitMesh::kCylinder || mesh == UnitMesh::kCone)
    item.round_radius_m = std::max(s.x(), s.y());
  out.push_back(item);
}

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = p;
  return T;
}

}  // namespace

void append_draw_items(const Shape& shape, std::vector<DrawItem>& out) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  struct Visitor {
    const Shape& shape;
    std::vector<DrawItem>& out;
    const Eigen::Isometry3d& I;
    void operator()(const Box& g) const { push(out, shape, UnitMesh::kBox, nullptr, I, g.size_m); }
    void operator()(const Cylinder& g) const {
      push(out, shape, UnitMesh::kCylinder, nullptr, I, {g.radius_m, g.radius_m, g.length_m});
    }
    void operator()(const Sphere& g) const {
      push(out, shape, UnitMesh::kSphere, nullptr, I, Eigen::Vector3d::Constant(g.radius_m));
    }
    void operator()(const Capsule& g) const {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(g.radius_m);
      const Eigen::Vector3d half = Eigen::Vector3d(0.0, 0.0, 0.5 * g.length_m);
      push(out, shape, UnitMesh::kCylinder, nullptr, I, {g.radius_m, g.radius_m, g.length_m});
      push(out, shape, UnitMesh::kSphere, nullptr, pose(Eigen::Matrix3d::Identity(), half), r);
      push(out, shape, UnitMesh::kSphere, nullptr, pose(Eigen::Matrix3d::Identity(), -half), r);
    }
    void operator()(const Arrow& g) const {
      const Eigen::Vector3d v = g.tip_m - g.tail_m;
      if (v.norm() <= 0.0) return;  // a zero force draws nothing
      const ArrowParts parts = arrow_parts(g);
      const Eigen::Matrix3d R = z_onto(v);
      const double shaft_m = (parts.head_base_m - g.tail_m).norm();
      if (shaft_m > 0.0) {
        push(out, shape, UnitMesh::kCylinder, nullptr,
             pose(R, 0.5 * (g.tail_m + parts.head_base_m)),
             {g.shaft_radius_m, g.shaft_radius_m, shaft_m});
      }
      push(out, shape, UnitMesh::kCone, nullptr, pose(R, parts.head_base_m),
           {parts.head_radius_m, parts.head_radius_m, parts.head_length_m});
    }
    void operator()(const MeshRef& g) const {
      if (!g.mesh || g.mesh->triangles.empty()) return;
      push(out, shape, UnitMesh::kCustom, g.mesh.get(), I, g.scale);
    }
  };
  std::visit(Visitor{shape, out, I}, shape.geometry);
}

void sort_for_drawing(std::vector<DrawItem>& items, const Eigen::Vector3d& eye_world_m) {
  std::stable_sort(items.begin(), items.end(), [&](const DrawItem& a, const DrawItem& b) {
    if (a.translucent != b.translucent) return !a.translucent;
    const double da = (a.centre_world_m - eye_world_m).squaredNorm();
    const double db = (b.centre_world_m - eye_world_m).squaredNorm();
    return a.translucent ? da > db : da < db;
  });
}

}  // namespace haptos::viz
