// Shapes → draw calls (host/viz/src/draw_list): each primitive becomes the scaled unit meshes that
// reproduce it, at its pose, and translucent items come last, farthest first.
#include <gtest/gtest.h>

#include "draw_list.hpp"

namespace haptos::viz {
namespace {

constexpr float kTolerance = 1e-6f;  // float model matrices of metre-sized shapes

Eigen::Vector3f apply(const DrawItem& item, const Eigen::Vector3f& p) {
  return (item.model * p.homogeneous()).head<3>();
}

TEST(DrawList, ArrowIsAShaftAndAHeadEndingAtTheTip) {
  Shape s;
  const Eigen::Vector3d tail(0.1, 0.2, 0.3);
  const Eigen::Vector3d tip(0.1, 0.5, 0.7);  // 0.5 m long
  s.geometry = Arrow{tail, tip, 0.01};
  s.T_world_shape.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  std::vector<DrawItem> items;
  append_draw_items(s, items);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].mesh, UnitMesh::kCylinder);
  EXPECT_EQ(items[1].mesh, UnitMesh::kCone);
  const Eigen::Vector3f world_tail = (tail + Eigen::Vector3d(1, 0, 0)).cast<float>();
  const Eigen::Vector3f world_tip = (tip + Eigen::Vector3d(1, 0, 0)).cast<float>();
  // The unit cylinder's bottom centre (0, 0, −½) lands on the tail; the cone's apex on the tip.
  EXPECT_LT((apply(items[0], {0.0f, 0.0f, -0.5f}) - world_tail).norm(), kTolerance);
  EXPECT_LT((apply(items[1], {0.0f, 0.0f, 1.0f}) - world_tip).norm(), kTolerance);
  // The shaft ends where the head begins.
  EXPECT_LT((apply(items[0], {0.0f, 0.0f, 0.5f}) - apply(items[1], Eigen::Vector3f::Zero())).norm(),
            kTolerance);
  EXPECT_NEAR(items[1].round_radius_m, kArrowHeadRadiusPerShaft * 0.01, 1e-12);
}

TEST(DrawList, ZeroArrowDrawsNothing) {
  Shape s;
  s.geometry = Arrow{Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones(), 0.01};
  std::vector<DrawItem> items;
  append_draw_items(s, items);
  EXPECT_TRUE(items.empty());
}

TEST(DrawList, CapsuleIsACylinderAndTwoCaps) {
  Shape s;
  s.geometry = Capsule{0.05, 0.3};
  std::vector<DrawItem> items;
  append_draw_items(s, items);
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[0].mesh, UnitMesh::kCylinder);
  EXPECT_EQ(items[1].mesh, UnitMesh::kSphere);
  EXPECT_EQ(items[2].mesh, UnitMesh::kSphere);
  EXPECT_NEAR(items[1].centre_world_m.z(), 0.15, 1e-12);
  EXPECT_NEAR(items[2].centre_world_m.z(), -0.15, 1e-12);
  EXPECT_NEAR(items[1].round_radius_m, 0.05, 1e-12);
}

// Opaque items nearest first (the depth test then rejects hidden pixels before they are shaded;
// given here farther first, so keeping the given order fails), translucent ones last, farthest
// first (blending composites them in the order light passes through them).
TEST(DrawList, OpaqueNearestFirstThenTranslucentFarthestFirst) {
  std::vector<DrawItem> items;
  for (const auto& [x, alpha] :
       {std::pair{1.0, 0.5f}, std::pair{2.0, 1.0f}, std::pair{3.0, 0.5f}, std::pair{0.5, 1.0f}}) {
    Shape s;
    s.geometry = Sphere{0.1};
    s.T_world_shape.translation() = Eigen::Vector3d(x, 0.0, 0.0);
    s.material.color.a = alpha;
    append_draw_items(s, items);
  }
  sort_for_drawing(items, Eigen::Vector3d::Zero());
  ASSERT_EQ(items.size(), 4u);
  EXPECT_FALSE(items[0].translucent);
  EXPECT_FALSE(items[1].translucent);
  EXPECT_DOUBLE_EQ(items[0].centre_world_m.x(), 0.5);  // the nearer opaque one first
  EXPECT_DOUBLE_EQ(items[1].centre_world_m.x(), 2.0);
  EXPECT_DOUBLE_EQ(items[2].centre_world_m.x(), 3.0);  // the farther translucent one first
  EXPECT_DOUBLE_EQ(items[3].centre_world_m.x(), 1.0);
}

}  // namespace
}  // namespace haptos::viz
