// The coupling tool's scene (tool 7; seed 002 Fig. 1.2, ch. 3-5): the real UR5e (the master the
// hand moves, drawn by the telemetry scene at q) with a green head, and beside it the virtual
// UR5e the firmware simulates, at its joint angles from the tool's words, with a red head; the
// virtual arm's tool point, the virtual wall x = kWallX_m (normal −x, virtual_arm.hpp) beside the
// virtual arm, orange while the virtual tool point is in it, and the coupling wrench u: −u on the
// real arm's tool point (τ1 = −J1ᵀ u), +u on the virtual one (J2ᵀ u).
//
// Both arms work in the same base frame (the offsets Δp, ΔR of eq. 3.2 relate their tool poses);
// the virtual one is drawn shifted by kPairSpacing_m along the base y axis so the two stand side
// by side as in the seed's figure.
#include <Eigen/Geometry>

#include <string>

#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/viz/robot_scene.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "haptos/viz/wall_scene.hpp"
#include "tool_draw.hpp"

namespace haptos::viz {
namespace {

namespace ct = tools;

constexpr double kPairSpacing_m = 1.3;  // the UR5e reaches 0.85 m: the arms never overlap
constexpr std::size_t kHeadLinks = 3;   // the wrist links with visuals (UR5e: wrist 1, 2, 3)
constexpr std::size_t kArmJoints = 6;
constexpr Rgba kRealHead{0.15f, 0.70f, 0.25f, 1.0f};
constexpr Rgba kVirtualHead{0.85f, 0.15f, 0.12f, 1.0f};
constexpr double kToolPointRadius_m = 0.015;
constexpr double kLabelHeight_m = 0.25;

// The names of the last kHeadLinks links that have visuals.
std::vector<std::string> head_link_names(const RobotModel& robot) {
  std::vector<std::string> names;
  for (auto it = robot.links.rbegin(); it != robot.links.rend() && names.size() < kHeadLinks;
       ++it) {
    if (!it->visuals.empty()) names.push_back(robot_shape_name(robot, it->name));
  }
  return names;
}

void paint_head(Scene& scene, std::size_t first_shape, const std::vector<std::string>& head,
                const Rgba& color) {
  for (std::size_t i = first_shape; i < scene.shapes.size(); ++i) {
    for (const std::string& name : head) {
      if (scene.shapes[i].name == name) scene.shapes[i].material.color = color;
    }
  }
}

}  // namespace

ToolSceneOut add_coupling_scene(Scene& scene, const ToolSceneInput& in) {
  const auto& w = in.frame.tool_state;
  ToolSceneOut out;
  out.drawn = true;
  const std::vector<std::string> head = head_link_names(in.robot);
  paint_head(scene, 0, head, kRealHead);

  if (in.robot.actuated.size() == kArmJoints) {
    std::vector<double> q2_rad(kArmJoints);
    for (std::size_t k = 0; k < kArmJoints; ++k) {
      q2_rad[k] = w[ct::kCouplingStateQ2_urad + k] * draw::kPerMicro;
    }
    Eigen::Isometry3d T_world_virtual = Eigen::Isometry3d::Identity();
    T_world_virtual.translation() = kPairSpacing_m * Eigen::Vector3d::UnitY();
    const std::size_t first = scene.shapes.size();
    add_robot(scene, in.robot, q2_rad, T_world_virtual);
    paint_head(scene, first, head, kVirtualHead);
    for (std::size_t i = first; i < scene.shapes.size(); ++i) {
      scene.shapes[i].name = "virtual:" + scene.shapes[i].name;
    }
    const Eigen::Vector3d p2_m =
        T_world_virtual * draw::words3(w, ct::kCouplingStateP2_um, draw::kPerMicro);
    draw::point(scene, p2_m, kToolPointRadius_m, kVirtualHead, "tool:virtual_tool_point");
    const Eigen::Vector3d u_N = draw::words3(w, ct::kCouplingStateForce_mN, draw::kPerMilli);
    draw::arrow(scene, p2_m, kToolForce_m_per_N * u_N, kToolArrowShaft_m, draw::kNormalForce,
                "tool:coupling_force_virtual");
    draw::arrow(scene, in.T_world_handle.translation(), -kToolForce_m_per_N * u_N,
                kToolArrowShaft_m, draw::kNormalForce, "tool:coupling_force_real");
    if (in.params.value(ct::kCouplingToolId, ct::kParamCouplingWallStiffness,
                        ct::kCouplingWallDefault_N_per_m) > 0) {
      WallGeometry wall;
      wall.plane.normal = -Eigen::Vector3d::UnitX();
      wall.plane.offset_m = -tools::coupling::kWallX_m;
      add_wall(scene, wall, p2_m, (w[ct::kCouplingStateFlags] & ct::kCouplingFlagWall) != 0);
    }
    draw::label(scene, T_world_virtual * Eigen::Vector3d(0.0, 0.0, kLabelHeight_m),
                "virtual (slave)", kVirtualHead);
  }
  draw::label(scene, Eigen::Vector3d(0.0, 0.0, kLabelHeight_m), "real (master)", kRealHead);
  // The camera frames both arms (the wall's square may reach past the picture).
  out.focus = Bounds{};
  for (const Shape& shape : scene.shapes) {
    if (shape.name.find(in.robot.name + "/") == std::string::npos) continue;
    const Bounds b = shape_bounds(shape);
    out.focus->add(b.min_m);
    out.focus->add(b.max_m);
  }
  out.focus->add(Eigen::Vector3d::Zero());
  return out;
}

}  // namespace haptos::viz
