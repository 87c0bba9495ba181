// The dumbbell tool's scene (tool 6; seed 000 §3.2, §7.1, Fig. 7.14-7.23): the virtual dumbbell
// at the pose the tool streams — the shaft along the axle x_D, the two wheels with crossed spokes
// turned by their angles so spin shows (one spoke red), at ±L/2 (wheel 1 at +x_D) — the contact
// plane z = z_s (orange while a wheel is on it), each wheel's contact point on the plane with the
// plane's normal force on it, the hand's wrench on the dumbbell (force and moment at the handle
// point) and the workspace box the tool keeps the centre of mass in (±box_half about where the
// dumbbell was when the tool took over: dumbbell_model.hpp "Workspace box").
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "haptos/viz/wall_scene.hpp"
#include "tool_draw.hpp"

namespace haptos::viz {
namespace {

namespace db = tools::dumbbell;

constexpr double kMPerMm = 1e-3;
constexpr double kHalfPi = 0.5 * std::numbers::pi;
// Sharp-edged wheels of "negligible thickness" (§3.2) still need some to be seen.
constexpr double kWheelThickness_m = 0.012;
constexpr double kSpokeWidth_m = 0.012;
constexpr double kSpokeProud_m = 0.002;       // spokes stand out of both faces of the wheel
constexpr double kSpokeLengthPerDiameter = 0.92;
constexpr double kContactRadius_m = 0.010;
constexpr double kMoment_m_per_Nm = 0.10;     // 10 cm per N·m
constexpr float kBoxWidth_px = 1.5f;
constexpr double kAxleVertical = 1e-6;        // |x_D × z| below this: no lowest rim point
constexpr Rgba kShaftColor{0.62f, 0.64f, 0.68f, 1.0f};
constexpr Rgba kWheelColor{0.22f, 0.23f, 0.26f, 1.0f};
constexpr Rgba kSpokeColor{0.92f, 0.92f, 0.90f, 1.0f};
constexpr Rgba kMarkedSpoke{0.85f, 0.12f, 0.10f, 1.0f};
constexpr Rgba kMomentColor{0.45f, 0.20f, 0.75f, 1.0f};
constexpr Rgba kBoxColor{0.30f, 0.55f, 0.30f, 1.0f};

struct Sizes {
  double shaft_radius_m, shaft_length_m, wheel_radius_m, surface_z_m, box_half_m;
};

Sizes dumbbell_sizes(const ToolParams& p) {
  const auto mm = [&](std::uint16_t id, std::int32_t fallback) {
    return p.value(db::kDumbbellToolId, id, fallback) * kMPerMm;
  };
  return {mm(db::kParamShaftRadius_mm, db::kShaftRadiusDefault_mm),
          mm(db::kParamShaftLength_mm, db::kShaftLengthDefault_mm),
          mm(db::kParamWheelRadius_mm, db::kWheelRadiusDefault_mm),
          mm(db::kParamSurfaceZ_mm, db::kSurfaceZDefault_mm),
          mm(db::kParamBoxHalf_mm, db::kBoxHalfDefault_mm)};
}

// R_base_D = Rz(α) Ry(β) Rx(γ) (seed 000 eq. 3.8).
Eigen::Matrix3d axle_frame(const wire::TelemetryFrame& f) {
  const Eigen::Vector3d e = draw::words3(f.tool_state, db::kWordEuler_urad, draw::kPerMicro);
  return (Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void add_wheel(Scene& scene, const Eigen::Vector3d& c_m, const Eigen::Matrix3d& R_base_D,
               double wheel_angle_rad, double radius_m, const std::string& name) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = c_m;
  // The cylinder's axis (its z) along x_D.
  T.linear() = R_base_D * Eigen::AngleAxisd(kHalfPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.shapes.push_back(Shape{Cylinder{radius_m, kWheelThickness_m}, T,
                               draw::matte(kWheelColor, 0.4f), name});
  // Two crossed spokes in the wheel's plane, turned by the wheel's angle about x_D.
  const Eigen::Matrix3d R_spoke =
      R_base_D * Eigen::AngleAxisd(wheel_angle_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double length_m = kSpokeLengthPerDiameter * 2.0 * radius_m;
  const double thick_m = kWheelThickness_m + 2.0 * kSpokeProud_m;
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
  S.translation() = c_m;
  S.linear() = R_spoke;
  scene.shapes.push_back(Shape{Box{{thick_m, length_m, kSpokeWidth_m}}, S,
                               draw::matte(kMarkedSpoke), name + "_spoke"});
  scene.shapes.push_back(Shape{Box{{thick_m, kSpokeWidth_m, length_m}}, S,
                               draw::matte(kSpokeColor), name + "_spoke"});
}

}  // namespace

ToolSceneOut add_dumbbell_scene(Scene& scene, const ToolSceneInput& in) {
  const auto& w = in.frame.tool_state;
  const Sizes size = dumbbell_sizes(in.params);
  const Eigen::Vector3d p_m = draw::words3(w, db::kWordHandle_um, draw::kPerMicro);
  const Eigen::Matrix3d R_base_D = axle_frame(in.frame);
  const Eigen::Vector3d x_D = R_base_D.col(0);
  ToolSceneOut out;
  out.drawn = true;
  out.focus = Bounds{};

  Eigen::Isometry3d T_shaft = Eigen::Isometry3d::Identity();
  T_shaft.translation() = p_m;
  T_shaft.linear() =
      R_base_D * Eigen::AngleAxisd(kHalfPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.shapes.push_back(Shape{Cylinder{size.shaft_radius_m, size.shaft_length_m}, T_shaft,
                               draw::matte(kShaftColor, 0.6f), "tool:dumbbell_shaft"});

  // The lowest point of a wheel's rim: from its centre along −z with the axle's part removed.
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + x_D.z() * x_D;
  down = down.norm() > kAxleVertical ? down.normalized() : Eigen::Vector3d::Zero();
  bool any_contact = false;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? 1.0 : -1.0;  // wheel 1 at +x_D
    const Eigen::Vector3d c_m = p_m + side * 0.5 * size.shaft_length_m * x_D;
    add_wheel(scene, c_m, R_base_D, w[db::kWordWheelAngle_urad + k] * draw::kPerMicro,
              size.wheel_radius_m, "tool:dumbbell_wheel" + std::to_string(k + 1));
    out.focus->add(c_m + size.wheel_radius_m * Eigen::Vector3d::Ones());
    out.focus->add(c_m - size.wheel_radius_m * Eigen::Vector3d::Ones());
    if (w[db::kWordContact + k] == 0) continue;
    any_contact = true;
    Eigen::Vector3d contact_m = c_m + size.wheel_radius_m * down;
    contact_m.z() = size.surface_z_m;
    draw::point(scene, contact_m, kContactRadius_m, draw::kClosestPoint,
                "tool:contact" + std::to_string(k + 1));
    // The plane's push on the wheel, drawn ending at the contact from below the plane.
    const double n_N = w[db::kWordNormalForce_mN + k] * draw::kPerMilli;
    const Eigen::Vector3d v_m = kToolForce_m_per_N * n_N * Eigen::Vector3d::UnitZ();
    draw::arrow(scene, contact_m - v_m, v_m, kToolArrowShaft_m, draw::kNormalForce,
                "tool:normal_force" + std::to_string(k + 1));
  }

  const Eigen::Vector3d f_N = draw::words3(w, db::kWordForce_mN, draw::kPerMilli);
  const Eigen::Vector3d m_Nm = draw::words3(w, db::kWordMoment_uNm, draw::kPerMicro);
  draw::arrow(scene, p_m, kToolForce_m_per_N * f_N, kToolArrowShaft_m, draw::kTangentialForce,
              "tool:hand_force");
  draw::arrow(scene, p_m, kMoment_m_per_Nm * m_Nm, kToolArrowShaft_m, kMomentColor,
              "tool:hand_moment");

  WallGeometry plane;
  plane.plane.normal = Eigen::Vector3d::UnitZ();
  plane.plane.offset_m = size.surface_z_m;
  add_wall(scene, plane, p_m, any_contact);

  const Eigen::Vector3d box_centre_m =
      in.run_start ? draw::words3(in.run_start->tool_state, db::kWordHandle_um, draw::kPerMicro)
                   : p_m;
  const Eigen::Vector3d half_m = Eigen::Vector3d::Constant(size.box_half_m);
  draw::box_outline(scene, box_centre_m, half_m, kBoxColor, kBoxWidth_px);
  out.focus->add(box_centre_m + half_m);
  out.focus->add(box_centre_m - half_m);
  out.focus->add(in.T_world_handle.translation());
  return out;
}

}  // namespace haptos::viz
