// Telemetry state → scene (DESIGN §7): the robot at the streamed joint angles, the measured F/T
// force as an arrow at the handle, the active tool's geometry (the wall for tool 3, the scenes of
// tool_scene.hpp for tools 4-10), and a text overlay with time, tool, safety state, last fault,
// |F| and the tool's own line. Plain data in, plain data out; the renderer draws the result.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "haptos/viz/camera.hpp"
#include "haptos/viz/scene.hpp"
#include "haptos/viz/tool_params.hpp"
#include "haptos/viz/urdf_robot.hpp"
#include "haptos/viz/wall_scene.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz {

// What stays fixed over a stream: the robot and the tools' parameters telemetry lacks.
struct TelemetrySceneModel {
  RobotModel robot;
  WallGeometry wall;                        // drawn while tool_id is the wall tool's
  ToolParams params = tool_param_defaults();  // the other tools' (tool_params.hpp)
};

// What the scene knows beyond the frame.
struct TelemetryContext {
  std::uint64_t t0_ns = 0;  // the overlay's time zero (the recording's first telemetry frame)
  std::string last_event;   // text of the last fault event before this frame; empty: none
  // Earlier frames, oldest first, at most kTrailMaxFrames over kTrailWindow_s (tool_scene.hpp):
  // the trails of the shift knob and of the PHANToM's tip and teacher.
  std::vector<wire::TelemetryFrame> trail;
  // The first frame of the current tool's active run (the dumbbell's workspace box centre).
  std::optional<wire::TelemetryFrame> run_start;
};

struct FrameView {
  int width_px = 640;
  int height_px = 480;
  CameraView preset = CameraView::kIso;
  std::optional<Camera> camera;  // fixed camera (a video keeps one); else the preset fits the scene
};

// The force arrow (sensor force rotated into the world by the handle's pose) ends at the handle,
// pointing the way the load acts on it: 1 cm per newton, so the tens of newtons a hand pushes with (seed 000 §6.3: the
// ATI's ±130 N range) stay within the arm's size; capped so a spike does not fill the picture.
inline constexpr double kForceArrow_m_per_N = 0.01;
inline constexpr double kForceArrowMax_m = 0.5;
inline constexpr double kForceArrowMin_N = 0.5;  // below this (sensor noise) no arrow is drawn
inline constexpr double kForceArrowShaft_m = 0.008;

// Joint angles in rad from q_urad; throws VizError when the frame's joint count is not the
// robot's.
std::vector<double> telemetry_joint_angles(const RobotModel& robot,
                                           const wire::TelemetryFrame& frame);

// The handle's pose: the robot's last link (the flange, the PHANToM's tip). The F/T sensor frame
// is taken as the flange's (the ATI mounts coaxially on the PUMA's flange, seed 000 §6.3).
Eigen::Isometry3d handle_pose(const RobotModel& robot, const std::vector<double>& q_rad);

// The overlay's lines, e.g. "PUMA 560   t = 1.250 s   tool: wall" / "safety: ACTIVE   last
// fault: none" / "|F| = 12.3 N   wall: 3.2 mm in, 18.0 N".
std::string telemetry_overlay_text(const TelemetrySceneModel& model,
                                   const wire::TelemetryFrame& frame,
                                   const TelemetryContext& context);

// The camera preset (view.preset) frames the tool's geometry and the handle for a tool with a
// scene, the whole scene otherwise; view.camera overrides it.
Scene telemetry_scene(const TelemetrySceneModel& model, const wire::TelemetryFrame& frame,
                      const TelemetryContext& context, const FrameView& view);

// The trail and run start of frame `index` of a sorted sequence (a recording), as
// TelemetryContext holds them: frames within kTrailWindow_s before it, evenly thinned to at most
// kTrailMaxFrames; the first frame of the run of frames with its tool in an active state
// (ARMED or ACTIVE) that leads to it.
void set_trail(TelemetryContext& context, const std::vector<wire::TelemetryFrame>& frames,
               std::size_t index);

}  // namespace haptos::viz
