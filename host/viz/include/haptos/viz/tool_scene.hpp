// The virtual tools' scenes (issue 7 "Scenes"): what each tool adds to the telemetry scene beyond
// the robot, the handle and the F/T arrow (telemetry_scene.hpp), built from the frame's 24 tool
// words (layouts and units: each tool's header, whose index constants are used here) and the
// tool's parameters (tool_params.hpp). Plain data in, plain data out.
//
//   torus 4      the torus patch from (L1, L2, C), the virtual 2-DOF arm C → A → E, the closest
//                point, the error vector E − R, normal and tangential force arrows
//   shift 5      the torus with the H pattern on it (allowed region, Lamé walls, gear points; the
//                engaged gear highlighted) and the knob's trail
//   dumbbell 6   shaft and wheels with spokes, the contact plane, contact points and normal
//                forces, the hand's wrench, the workspace box
//   coupling 7   the virtual UR5e (red head) beside the real one (green head), seed 002 Fig. 1.2,
//                and the virtual wall
//   phantom 9/10 the virtual object (plane or sphere) dented by the tip; the teacher's circle, the
//                teacher's and the trainee's paths
//
// Each tool scene also names what its camera preset frames (`focus`): the tool's geometry and
// the handle; the --view preset still chooses the direction and --camera overrides it.
#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "haptos/viz/scene.hpp"
#include "haptos/viz/tool_params.hpp"
#include "haptos/viz/urdf_robot.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz {

// servo_config.cpp's fixed tool ids of the plain tools (the tools' own ids come from their headers).
inline constexpr std::uint16_t kIdleToolId = 1;
inline constexpr std::uint16_t kGravityToolId = 2;

// A tool's force drawn as an arrow from the handle: 1 cm per newton, as the F/T arrow.
inline constexpr double kToolForce_m_per_N = 0.01;
inline constexpr double kToolArrowShaft_m = 0.005;
// Trails (the shift knob's, the PHANToM paths) cover this much time before the frame.
inline constexpr double kTrailWindow_s = 4.0;
inline constexpr std::size_t kTrailMaxFrames = 240;

struct ToolSceneInput {
  const RobotModel& robot;                         // the robot drawn (the real arm)
  const ToolParams& params;
  const wire::TelemetryFrame& frame;
  const std::vector<wire::TelemetryFrame>& trail;  // earlier frames, oldest first
  // The first frame of the tool's current active run (torque on), if known: the dumbbell's
  // workspace box is centred where the dumbbell was then.
  const std::optional<wire::TelemetryFrame>& run_start;
  const std::vector<double>& q_rad;
  Eigen::Isometry3d T_world_handle;
};

struct ToolSceneOut {
  bool drawn = false;           // the tool has a scene here
  std::optional<Bounds> focus;  // what the camera preset frames; none: the whole scene
  // The direction (target → camera) the default iso preset looks from instead of its own, where
  // the tool's geometry is best seen (the torus and the shift pattern from outside the torus, past
  // the wrist that sits on them); the other presets keep theirs.
  std::optional<Eigen::Vector3d> iso_from;
};

// Adds the scene of frame.tool_id (nothing for a tool without one).
ToolSceneOut add_tool_scene(Scene& scene, const ToolSceneInput& in);

// True for the tools this build draws (their libraries exist).
bool tool_has_scene(std::uint16_t tool_id);

// The overlay's line for the tool (empty for tools without one), e.g.
// "shift: gear 3   x = 41.2 mm, y = 52.0 mm   wall 0.0 mm   Fn = 2.1 N".
std::string tool_overlay_line(const ToolParams& params, const wire::TelemetryFrame& frame);

// The tool's name from its ToolEntry ("torus", "phantom-contact", ...); empty for one unknown here.
std::string tool_entry_name(std::uint16_t tool_id);

// The robot a tool's telemetry is drawn with when the stream names none ("ur5e" for the
// coupling tool; empty: by joint count).
std::string tool_robot_name(std::uint16_t tool_id);

// The per-tool builders add_tool_scene dispatches to.
ToolSceneOut add_torus_scene(Scene& scene, const ToolSceneInput& in);
ToolSceneOut add_shift_scene(Scene& scene, const ToolSceneInput& in);
ToolSceneOut add_dumbbell_scene(Scene& scene, const ToolSceneInput& in);
ToolSceneOut add_coupling_scene(Scene& scene, const ToolSceneInput& in);
ToolSceneOut add_phantom_scene(Scene& scene, const ToolSceneInput& in);

}  // namespace haptos::viz
