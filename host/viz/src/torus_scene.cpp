// The torus tool's scene (tool 4; seed 000 §3.3, §7.2, Fig. 7.24-7.25): the torus patch, the
// virtual 2-DOF manipulator, the handle R, the closest point E, the error E − R and the force the
// handle applies to the hand split into its normal and tangential parts.
#include <array>
#include <cmath>
#include <map>
#include <mutex>

#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/viz/tessellate.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "tool_draw.hpp"
#include "torus_geometry.hpp"

namespace haptos::viz {
namespace {

namespace tt = tools::torus;

constexpr double kMPerMm = 1e-3;
constexpr int kPatchStepsTheta1 = 48;
constexpr int kPatchStepsTheta2 = 40;
constexpr Rgba kTorusSurface{0.55f, 0.72f, 0.90f, 0.45f};
constexpr double kLinkRadius_m = 0.008;
constexpr double kJointRadius_m = 0.014;
constexpr double kPointRadius_m = 0.012;
constexpr double kCentreRadius_m = 0.018;
constexpr double kErrorShaft_m = 0.003;
// The error is millimetres: drawn 5 times enlarged so it shows beside the handle's ball.
constexpr double kErrorScale = 5.0;

using PatchKey = std::array<double, 5>;

}  // namespace

// The arm reaches the torus from the base (−x of it): seen from +x and above, past the wrist.
const Eigen::Vector3d kTorusViewFrom(1.0, -0.55, 0.8);

TorusFramePoint torus_frame_point(const TorusShape& torus, double theta1_rad, double theta2_rad) {
  const double s1 = std::sin(theta1_rad), c1 = std::cos(theta1_rad);
  const double s2 = std::sin(theta2_rad), c2 = std::cos(theta2_rad);
  const double r_m = torus.L1_m + torus.L2_m * c2;
  TorusFramePoint p;
  p.E_m = torus.C_m + Eigen::Vector3d(s1 * r_m, -torus.L2_m * s2, c1 * r_m);
  p.A_m = torus.C_m + torus.L1_m * Eigen::Vector3d(s1, 0.0, c1);
  p.t1 = Eigen::Vector3d(c1, 0.0, -s1);
  p.t2 = Eigen::Vector3d(s1 * s2, c2, c1 * s2);
  p.n = p.t1.cross(p.t2);
  return p;
}

TorusShape torus_default_shape() {
  TorusShape t;
  t.L1_m = tt::kTorusL1Default_mm * kMPerMm;
  t.L2_m = tt::kTorusL2Default_mm * kMPerMm;
  t.C_m = Eigen::Vector3d(tt::kTorusCentreDefaultX_mm, tt::kTorusCentreDefaultY_mm,
                          tt::kTorusCentreDefaultZ_mm) *
          kMPerMm;
  return t;
}

TorusShape torus_shape(const ToolParams& params, std::uint16_t tool_id) {
  TorusShape t = torus_default_shape();
  if (tool_id != tt::kTorusToolId) return t;
  const auto mm = [&](std::uint16_t id, double fallback_m) {
    return params.value(tool_id, id, static_cast<std::int32_t>(std::lround(fallback_m / kMPerMm))) *
           kMPerMm;
  };
  t.L1_m = mm(tt::kParamTorusL1_mm, t.L1_m);
  t.L2_m = mm(tt::kParamTorusL2_mm, t.L2_m);
  t.C_m = Eigen::Vector3d(mm(tt::kParamTorusCentreX_mm, t.C_m.x()),
                          mm(tt::kParamTorusCentreY_mm, t.C_m.y()),
                          mm(tt::kParamTorusCentreZ_mm, t.C_m.z()));
  return t;
}

std::shared_ptr<const TriangleMesh> torus_patch_mesh(const TorusShape& torus) {
  static std::mutex mutex;
  static std::map<PatchKey, std::shared_ptr<const TriangleMesh>> cache;
  const PatchKey key{torus.L1_m, torus.L2_m, torus.C_m.x(), torus.C_m.y(), torus.C_m.z()};
  const std::lock_guard lock(mutex);
  auto& mesh = cache[key];
  if (!mesh) {
    SurfacePatch patch;
    patch.p_m = [torus](double u, double v) { return torus_frame_point(torus, u, v).E_m; };
    patch.u0 = -kPatchTheta1_rad;
    patch.u1 = kPatchTheta1_rad;
    patch.v0 = -kPatchTheta2_rad;
    patch.v1 = kPatchTheta2_rad;
    patch.nu = kPatchStepsTheta1;
    patch.nv = kPatchStepsTheta2;
    mesh = std::make_shared<const TriangleMesh>(surface_mesh(patch));
  }
  return mesh;
}

Bounds add_torus_body(Scene& scene, const TorusShape& torus, double theta1_rad,
                      double theta2_rad) {
  Shape patch{MeshRef{torus_patch_mesh(torus)}, Eigen::Isometry3d::Identity(),
              draw::matte(kTorusSurface, 0.2f), "tool:torus"};
  const Bounds bounds = shape_bounds(patch);
  scene.shapes.push_back(std::move(patch));
  const TorusFramePoint p = torus_frame_point(torus, theta1_rad, theta2_rad);
  // The virtual manipulator (seed 000 Fig. 3.9): joint 1 at C about the base y axis, link L1 to
  // the elbow A, joint 2 there, link L2 out to the end point E.
  draw::point(scene, torus.C_m, kCentreRadius_m, draw::kVirtualJoint, "tool:torus_joint1");
  draw::rod(scene, torus.C_m, p.A_m, kLinkRadius_m, draw::kVirtualLink, "tool:torus_link1");
  draw::point(scene, p.A_m, kJointRadius_m, draw::kVirtualJoint, "tool:torus_joint2");
  draw::rod(scene, p.A_m, p.E_m, kLinkRadius_m, draw::kVirtualLink, "tool:torus_link2");
  draw::point(scene, p.E_m, kPointRadius_m, draw::kClosestPoint, "tool:closest_point");
  return bounds;
}

ToolSceneOut add_torus_scene(Scene& scene, const ToolSceneInput& in) {
  const auto& w = in.frame.tool_state;
  const TorusShape torus = torus_shape(in.params, tt::kTorusToolId);
  const double theta1_rad = w[tt::kTorusStateTheta1_urad] * draw::kPerMicro;
  const double theta2_rad = w[tt::kTorusStateTheta2_urad] * draw::kPerMicro;
  ToolSceneOut out;
  out.drawn = true;
  out.focus = add_torus_body(scene, torus, theta1_rad, theta2_rad);
  // The handle point R as the firmware sees it (its tool frame, which may sit beyond the URDF's
  // flange): R = E_desired − (E − R), from the words.
  const Eigen::Vector3d error_m = draw::words3(w, tt::kTorusStateError_um, draw::kPerMicro);
  const Eigen::Vector3d p_handle_m =
      draw::words3(w, tt::kTorusStateDesired_um, draw::kPerMicro) - error_m;
  draw::point(scene, p_handle_m, kPointRadius_m, draw::kDarkLine, "tool:handle_point");
  out.focus->add(p_handle_m);
  out.focus->add(in.T_world_handle.translation());
  out.iso_from = kTorusViewFrom;
  const TorusFramePoint p = torus_frame_point(torus, theta1_rad, theta2_rad);
  draw::arrow(scene, p_handle_m, kErrorScale * error_m, kErrorShaft_m, draw::kError,
              "tool:error");
  const double fn_N = w[tt::kTorusStateForceNormal_mN] * draw::kPerMilli;
  const Eigen::Vector3d ft_N = (w[tt::kTorusStateForceT1_mN] * p.t1 +
                                w[tt::kTorusStateForceT2_mN] * p.t2) *
                               draw::kPerMilli;
  draw::arrow(scene, p_handle_m, kToolForce_m_per_N * fn_N * p.n, kToolArrowShaft_m,
              draw::kNormalForce, "tool:force_normal");
  draw::arrow(scene, p_handle_m, kToolForce_m_per_N * ft_N, kToolArrowShaft_m,
              draw::kTangentialForce, "tool:force_tangential");
  return out;
}

}  // namespace haptos::viz
