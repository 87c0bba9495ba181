// The PHANToM tools' scenes (tools 8-10; seeds 001, 003): the device at q (the telemetry scene),
// and
//   contact (9): the virtual object φ(q) = 0 of constraint.hpp — the seed plane z = y0 − l2, a
//     plane n·p = d or a sphere |p − c| = R, from the tool's parameters — dented where the tip
//     presses into it by the tip's depth −φ (the deformable m-b-k object of 001 eq. 10-11, seen
//     as a smooth dimple of width kDentWidth_m), the normal force λ at the tip along the surface
//     normal, the phase (a free, b collision, c deformation) in the overlay;
//   guidance (10): the teacher's circle of 003 §6.1 (the firmware's circle_centre_m and
//     circle_point_m, so the drawn circle is the one the tool follows), the teacher's point p_d
//     and its path so far, the trainee's (the tip's) path, and the tracking error p_d − p; in
//     modes 3 and 4 (the circle on the plane, the calligraphy stroke: guidance_tool.hpp) also the
//     plane φ = 0 of 003 §6.1 the teacher draws on (z = y0 − l2, y0 = 20 mm), dented by the tip's
//     depth −φ (word 16), the normal force λ (word 13) at the tip, and for mode 4 the stroke
//     (stroke_path.hpp's stroke_pen, its forward half) in place of the circle;
//   free (8) and contact: the tip's trail.
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/constraint.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"
#include "haptos/viz/tessellate.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "tool_draw.hpp"

namespace haptos::viz {
namespace {

namespace ph = tools::phantom;

constexpr double kMPerUm = 1e-6;
constexpr double kPi = std::numbers::pi;
constexpr double kObjectHalf_m = 0.09;  // the plane drawn ±9 cm about the tip (workspace ~0.2 m)
constexpr double kDentWidth_m = 0.025;
constexpr int kPlaneSteps = 40;
constexpr int kSphereSteps = 48;
constexpr int kCircleSamples = 180;
constexpr int kStrokeSamples = 90;
constexpr double kStrokeForwardTurns = 0.5;  // stroke_pen goes forward in the first half period
constexpr double kTipRadius_m = 0.004;
constexpr double kTeacherRadius_m = 0.005;
constexpr double kPhantomArrowShaft_m = 0.0018;
constexpr float kPathWidth_px = 3.0f;
constexpr float kGuidancePathWidth_px = 4.0f;  // the paths are what the guidance scene is about
constexpr float kCircleWidth_px = 1.5f;
constexpr Rgba kObjectColor{0.80f, 0.62f, 0.45f, 0.70f};
constexpr Rgba kTeacher{0.10f, 0.60f, 0.25f, 1.0f};
constexpr Rgba kCircleColor{0.45f, 0.65f, 0.50f, 1.0f};
constexpr Rgba kTrainee{0.15f, 0.30f, 0.80f, 1.0f};
// The guidance scene is seen from high above the front of the circle: from the iso corner the
// device's lower arm and tip stand in front of the circle's far side, where the paths behind the
// tip run, and hid them. From above, the arm covers only a short stretch next to the tip.
const Eigen::Vector3d kGuidanceViewFrom(0.45, -0.35, 1.0);

Eigen::Vector3d to_m(const fx::Vec<3, robot::QPos>& v) {
  return Eigen::Vector3d(v[0].to_double(), v[1].to_double(), v[2].to_double());
}

Eigen::Vector3d tip_m(const RobotModel& robot, const wire::TelemetryFrame& f) {
  std::vector<double> q(robot.actuated.size());
  for (std::size_t k = 0; k < q.size() && k < f.n_joints; ++k) q[k] = f.q_urad[k] * draw::kPerMicro;
  return link_poses(robot, q).back().translation();
}

// How far the object gives at a distance r_m from the dent's centre.
double dent_m(double depth_m, double r_m) {
  return depth_m * std::exp(-(r_m * r_m) / (kDentWidth_m * kDentWidth_m));
}

// The plane n·p = d (unit n) as a patch ±kObjectHalf_m about where the tip projects onto it,
// dented there by depth_m along −n.
SurfacePatch dented_plane(const Eigen::Vector3d& n, double d_m, const Eigen::Vector3d& p_tip_m,
                          double depth_m) {
  const Eigen::Vector3d o_m = p_tip_m - (n.dot(p_tip_m) - d_m) * n;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
  const Eigen::Vector3d e1 = R.col(0), e2 = R.col(1);
  SurfacePatch patch;
  patch.p_m = [o_m, e1, e2, n, depth_m](double u, double v) {
    return Eigen::Vector3d(o_m + u * e1 + v * e2 - dent_m(depth_m, std::hypot(u, v)) * n);
  };
  patch.u0 = patch.v0 = -kObjectHalf_m;
  patch.u1 = patch.v1 = kObjectHalf_m;
  patch.nu = patch.nv = kPlaneSteps;
  return patch;
}

void add_object_mesh(Scene& scene, const SurfacePatch& patch, Bounds& focus) {
  Shape object{MeshRef{std::make_shared<const TriangleMesh>(surface_mesh(patch))},
               Eigen::Isometry3d::Identity(), draw::matte(kObjectColor, 0.25f), "tool:object"};
  const Bounds b = shape_bounds(object);
  focus.add(b.min_m);
  focus.add(b.max_m);
  scene.shapes.push_back(std::move(object));
}

// The contact tool's object, dented at the tip; returns the outward normal at the tip.
Eigen::Vector3d add_object(Scene& scene, const ToolParams& params, const Eigen::Vector3d& p_tip_m,
                           double depth_m, Bounds& focus) {
  const auto value = [&](std::uint16_t id, std::int32_t fallback) {
    return params.value(ph::kPhantomContactToolId, id, fallback);
  };
  const auto shape = static_cast<ph::Shape>(value(ph::kParamShape, 0));
  const double level_m = value(ph::kParamLevel_um, ph::kSeedY0Default_um) * kMPerUm;
  const Eigen::Vector3d vec(value(ph::kParamVecX, 0), value(ph::kParamVecY, 0),
                            value(ph::kParamVecZ, tools::kPermille));
  SurfacePatch patch;
  Eigen::Vector3d n_tip = Eigen::Vector3d::UnitZ();
  if (shape == ph::Shape::kSphere) {
    const Eigen::Vector3d c_m = vec * kMPerUm;
    const Eigen::Vector3d toward = p_tip_m - c_m;
    if (toward.norm() > 0.0) n_tip = toward.normalized();
    patch.p_m = [c_m, level_m, n_tip, depth_m](double lon, double lat) {
      const Eigen::Vector3d u(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon),
                              std::sin(lat));
      const double arc_m = level_m * std::acos(std::clamp(u.dot(n_tip), -1.0, 1.0));
      return Eigen::Vector3d(c_m + (level_m - dent_m(depth_m, arc_m)) * u);
    };
    patch.u0 = -kPi;
    patch.u1 = kPi;
    patch.v0 = -0.5 * kPi;
    patch.v1 = 0.5 * kPi;
    patch.nu = kSphereSteps;
    patch.nv = kSphereSteps / 2;
  } else {
    // The seed plane is z = y0 − l2 in the base (constraint.hpp), normal +z; a plane n·p = d.
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
    double d_m = level_m - ph::kL2_m;
    if (shape == ph::Shape::kPlane && vec.norm() > 0.0) {
      n = vec.normalized();
      d_m = level_m;
    }
    n_tip = n;
    patch = dented_plane(n, d_m, p_tip_m, depth_m);
  }
  add_object_mesh(scene, patch, focus);
  return n_tip;
}

}  // namespace

ToolSceneOut add_phantom_scene(Scene& scene, const ToolSceneInput& in) {
  const auto& w = in.frame.tool_state;
  ToolSceneOut out;
  out.drawn = true;
  Bounds focus;
  const Eigen::Vector3d p_tip_m = in.T_world_handle.translation();
  focus.add(p_tip_m);
  // The telemetry scene's handle ball is sized for an arm; at the PHANToM's scale it would hide
  // the dent and the paths, so the tip gets its own small one instead.
  for (Shape& shape : scene.shapes) {
    if (shape.name == "handle") shape.geometry = Sphere{kTipRadius_m};
  }
  draw::point(scene, p_tip_m, kTipRadius_m, kTrainee, "tool:tip");

  std::vector<Eigen::Vector3d> tip_path;
  for (const wire::TelemetryFrame& f : in.trail) {
    if (f.tool_id == in.frame.tool_id && f.n_joints == in.robot.actuated.size()) {
      tip_path.push_back(tip_m(in.robot, f));
    }
  }
  tip_path.push_back(p_tip_m);

  if (in.frame.tool_id == ph::kPhantomContactToolId) {
    const double depth_m = std::max(0.0, -w[ph::kContactPhi_um] * kMPerUm);
    const Eigen::Vector3d n = add_object(scene, in.params, p_tip_m, depth_m, focus);
    const double lambda_N = w[ph::kContactLambda_mN] * draw::kPerMilli;
    draw::arrow(scene, p_tip_m, kToolForce_m_per_N * lambda_N * n, kPhantomArrowShaft_m,
                draw::kNormalForce, "tool:normal_force");
  } else if (in.frame.tool_id == ph::kPhantomGuidanceToolId) {
    const std::int32_t radius_um =
        in.params.value(ph::kPhantomGuidanceToolId, ph::kParamRadius_um,
                        static_cast<std::int32_t>(std::lround(ph::kCircleRadius_m / kMPerUm)));
    const auto radius = robot::QPos::from_double(radius_um * kMPerUm);
    const std::int32_t mode =
        in.params.value(ph::kPhantomGuidanceToolId, ph::kParamMode, ph::kGuidanceModePid);
    const bool stroke = mode == ph::kGuidanceModeStroke;
    std::vector<Eigen::Vector3d> circle;
    const int samples = stroke ? kStrokeSamples : kCircleSamples;
    for (int s = 0; s <= samples; ++s) {
      const double turns = static_cast<double>(s % kCircleSamples) / kCircleSamples;
      circle.push_back(to_m(
          stroke ? ph::stroke_pen(fx::Q<30>::from_double(kStrokeForwardTurns * s / samples)).p_m
                 : ph::circle_point_m(radius, fx::Q<30>::from_double(turns))));
      focus.add(circle.back());
    }
    const Eigen::Vector3d centre_m = to_m(ph::circle_centre_m());
    draw::label(scene, centre_m, stroke ? "teacher's stroke" : "teacher's circle");
    if (mode == ph::kGuidanceModePlaneCircle || stroke) {
      // The plane the teacher draws on: the seed plane at 003 §6.1's y0 (guidance_tool.hpp).
      const double depth_m = std::max(0.0, -w[ph::kGuidancePhi_um] * kMPerUm);
      // The camera keeps framing the circle (or stroke) and the tip, not the plane's 18 cm.
      const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
      Bounds plane_bounds;
      add_object_mesh(scene, dented_plane(n, ph::kCircleY0_m - ph::kL2_m, p_tip_m, depth_m),
                      plane_bounds);
      const double lambda_N = w[ph::kGuidanceLambda_mN] * draw::kPerMilli;
      draw::arrow(scene, p_tip_m, kToolForce_m_per_N * lambda_N * n, kPhantomArrowShaft_m,
                  draw::kNormalForce, "tool:normal_force");
    }

    std::vector<Eigen::Vector3d> teacher_path;
    for (const wire::TelemetryFrame& f : in.trail) {
      if (f.tool_id == in.frame.tool_id) {
        teacher_path.push_back(draw::words3(f.tool_state, ph::kGuidanceTeacher_um, kMPerUm));
      }
    }
    const Eigen::Vector3d p_d_m = draw::words3(w, ph::kGuidanceTeacher_um, kMPerUm);
    teacher_path.push_back(p_d_m);
    draw::polyline(scene, std::move(teacher_path), kTeacher, kGuidancePathWidth_px);
    // The thin circle after the thick path on it: lines write depth, so the later of two lines at
    // the same depth loses where they overlap.
    draw::polyline(scene, std::move(circle), kCircleColor, kCircleWidth_px);
    draw::point(scene, p_d_m, kTeacherRadius_m, kTeacher, "tool:teacher");
    draw::rod(scene, p_tip_m, p_d_m, 0.5 * kPhantomArrowShaft_m, draw::kError, "tool:error");
    out.iso_from = kGuidanceViewFrom;
  }
  const bool guidance = in.frame.tool_id == ph::kPhantomGuidanceToolId;
  draw::polyline(scene, std::move(tip_path), kTrainee,
                 guidance ? kGuidancePathWidth_px : kPathWidth_px);
  out.focus = focus;  // the object or the circle and the tip: the workspace, not the device's base
  return out;
}

}  // namespace haptos::viz
