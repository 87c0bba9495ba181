#include "haptos/viz/telemetry_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "haptos/tools/wall_tool.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/robot_scene.hpp"
#include "haptos/viz/telemetry_names.hpp"
#include "haptos/viz/tool_scene.hpp"

namespace haptos::viz {
namespace {

constexpr double kRadPerUrad = 1e-6;
constexpr double kNPerMn = 1e-3;
constexpr double kMmPerUm = 1e-3;
constexpr double kNsPerS = 1e9;
// Overlay sizes as fractions of the image height (19 px and 15 px at 480 rows), as haptos-viz's
// robot snapshots use.
constexpr double kOverlayEmPerHeight = 0.032;
constexpr double kMinOverlayEm_px = 12.0;
constexpr double kOverlayMarginPerHeight = 0.025;
constexpr double kHandleRadius_m = 0.018;
constexpr Rgba kForceColor{0.90f, 0.30f, 0.12f, 1.0f};
constexpr Rgba kHandleColor{0.15f, 0.15f, 0.17f, 1.0f};
constexpr Rgba kFaultText{0.70f, 0.05f, 0.05f, 1.0f};
constexpr double kToolGroundClearance_m = 0.01;

Eigen::Vector3d force_sensor_N(const wire::TelemetryFrame& frame) {
  return Eigen::Vector3d(frame.force_sensor_mN[0], frame.force_sensor_mN[1],
                         frame.force_sensor_mN[2]) *
         kNPerMn;
}

std::string format(const char* fmt, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

}  // namespace

std::vector<double> telemetry_joint_angles(const RobotModel& robot,
                                           const wire::TelemetryFrame& frame) {
  if (frame.n_joints != robot.actuated.size()) {
    throw VizError("telemetry frame " + std::to_string(frame.seq) + " has " +
                   std::to_string(frame.n_joints) + " joints, the robot '" + robot.name +
                   "' has " + std::to_string(robot.actuated.size()) + " (choose --robot or --urdf)");
  }
  std::vector<double> q_rad(frame.n_joints);
  for (std::size_t k = 0; k < q_rad.size(); ++k) q_rad[k] = frame.q_urad[k] * kRadPerUrad;
  return q_rad;
}

Eigen::Isometry3d handle_pose(const RobotModel& robot, const std::vector<double>& q_rad) {
  return link_poses(robot, q_rad).back();
}

std::string telemetry_overlay_text(const TelemetrySceneModel& model,
                                   const wire::TelemetryFrame& frame,
                                   const TelemetryContext& context) {
  const double t_s =
      static_cast<double>(static_cast<std::int64_t>(frame.t_ns - context.t0_ns)) / kNsPerS;
  std::string text = robot_display_name(model.robot.name) + format("   t = %.3f s", t_s) +
                     "   tool: " + tool_name(frame.tool_id) + "\n";
  const std::string fault = fault_code_name(frame.last_fault_code);
  text += "safety: " + safety_state_name(frame.safety_state) + "   last fault: " + fault;
  // The event's text adds to the code's name only when it says something else.
  if (!context.last_event.empty() && context.last_event != fault) {
    text += " (" + context.last_event + ")";
  }
  text += "\n";
  if (frame.ft_status == wire::FtStatus::kAbsent) {
    text += "|F|: no sensor";
  } else {
    text += format("|F| = %.1f N", force_sensor_N(frame).norm());
  }
  if (frame.tool_id == tools::kWallToolId) {
    const bool contact = frame.tool_state[kWallContactWord] != 0;
    text += contact ? format("   wall: %.1f mm in, %.1f N",
                             frame.tool_state[kWallPenetrationWord_um] * kMmPerUm,
                             frame.tool_state[kWallForceWord_mN] * kNPerMn)
                    : "   wall: free";
  }
  const std::string tool_line = tool_overlay_line(model.params, frame);
  if (!tool_line.empty()) text += "\n" + tool_line;
  return text;
}

Scene telemetry_scene(const TelemetrySceneModel& model, const wire::TelemetryFrame& frame,
                      const TelemetryContext& context, const FrameView& view) {
  const std::vector<double> q_rad = telemetry_joint_angles(model.robot, frame);
  Scene scene;
  add_robot(scene, model.robot, q_rad);
  const Eigen::Isometry3d T_world_handle = handle_pose(model.robot, q_rad);
  const Eigen::Vector3d p_handle_m = T_world_handle.translation();

  Eigen::Isometry3d T_world_ball = Eigen::Isometry3d::Identity();
  T_world_ball.translation() = p_handle_m;
  Material ball;
  ball.color = kHandleColor;
  scene.shapes.push_back(Shape{Sphere{kHandleRadius_m}, T_world_ball, ball, "handle"});

  const Eigen::Vector3d f_world_N = T_world_handle.linear() * force_sensor_N(frame);
  if (frame.ft_status != wire::FtStatus::kAbsent && f_world_N.norm() >= kForceArrowMin_N) {
    const double length_m = std::min(kForceArrowMax_m, f_world_N.norm() * kForceArrow_m_per_N);
    Material paint;
    paint.color = kForceColor;
    // The load on the handle as a push that ends at it: an arrow leaving the handle would mostly
    // vanish inside the forearm, since the hand pushes the handle back towards the arm.
    scene.shapes.push_back(Shape{
        Arrow{p_handle_m - length_m * f_world_N.normalized(), p_handle_m, kForceArrowShaft_m},
        Eigen::Isometry3d::Identity(), paint, "force"});
  }
  if (frame.tool_id == tools::kWallToolId) {
    add_wall(scene, model.wall, p_handle_m, frame.tool_state[kWallContactWord] != 0);
  }
  const ToolSceneOut tool = add_tool_scene(
      scene, ToolSceneInput{model.robot, model.params, frame, context.trail, context.run_start,
                            q_rad, T_world_handle});
  place_ground(scene);
  // A tool's paths may be the lowest thing in the scene (the PHANToM's teacher circle): the floor
  // goes a little lower, so lines lying on it do not fight it for depth.
  if (tool.drawn) scene.ground.z_m -= kToolGroundClearance_m;
  const double aspect = static_cast<double>(view.width_px) / view.height_px;
  if (view.camera) {
    scene.camera = *view.camera;
  } else if (tool.focus && !tool.focus->empty()) {
    scene.camera = fit_camera(*tool.focus, view.preset, kRobotFov_deg, aspect);
    if (tool.iso_from && view.preset == CameraView::kIso) {
      // The same fitted distance, from the tool's direction.
      const Eigen::Vector3d target_m = scene.camera.target_m;
      scene.camera = look_at_camera(
          target_m + (scene.camera.position_m - target_m).norm() * tool.iso_from->normalized(),
          target_m, kRobotFov_deg);
    }
  } else {
    scene.camera = robot_camera(scene, view.preset, aspect);
  }

  Label overlay;
  overlay.text = telemetry_overlay_text(model, frame, context);
  overlay.size_px =
      static_cast<float>(std::max(kMinOverlayEm_px, kOverlayEmPerHeight * view.height_px));
  const double margin_px = kOverlayMarginPerHeight * view.height_px;
  overlay.p_screen_px = {margin_px, margin_px};
  if (safety_state_is_fault(frame.safety_state)) overlay.color = kFaultText;
  scene.labels.push_back(overlay);
  return scene;
}

void set_trail(TelemetryContext& context, const std::vector<wire::TelemetryFrame>& frames,
               std::size_t index) {
  context.trail.clear();
  context.run_start.reset();
  if (index >= frames.size()) return;
  const wire::TelemetryFrame& now = frames[index];
  const auto window_ns = static_cast<std::uint64_t>(kTrailWindow_s * kNsPerS);
  std::size_t first = index;
  while (first > 0 && now.t_ns - frames[first - 1].t_ns <= window_ns) --first;
  const std::size_t n = index - first;
  const std::size_t stride = std::max<std::size_t>(1, (n + kTrailMaxFrames - 1) / kTrailMaxFrames);
  // Thinned from the frame backwards, so the newest part of the trail keeps its full density.
  for (std::size_t k = index; k >= first + stride; k -= stride) {
    context.trail.push_back(frames[k - stride]);
  }
  std::reverse(context.trail.begin(), context.trail.end());
  std::size_t start = index;
  while (start > 0 && frames[start - 1].tool_id == now.tool_id &&
         safety_state_passes_torque(frames[start - 1].safety_state)) {
    --start;
  }
  if (safety_state_passes_torque(frames[start].safety_state)) context.run_start = frames[start];
}

}  // namespace haptos::viz
