// Fixed, self-consistent telemetry states of the virtual tools for their snapshot goldens: the
// robot placed (by inverse kinematics where the tool needs the handle somewhere) so that the tool
// words agree with the geometry — the torus handle 2 mm outside the tube, the shift knob in gear
// 3, a dumbbell wheel resting on its plane, the PHANToM tip 4 mm into its plane.
#pragma once

#include <filesystem>
#include <string>

#include "haptos/viz/scene.hpp"
#include "haptos/viz/telemetry_scene.hpp"

namespace haptos::viz::snapshot {

// What a tool golden renders: the scene model (robot, parameters), the frame and its context.
struct ToolState {
  std::string golden;  // the golden's name in tests/snapshots/
  TelemetrySceneModel model;
  wire::TelemetryFrame frame;
  TelemetryContext context;
};

ToolState torus_state(const std::filesystem::path& models_dir);
ToolState shift_state(const std::filesystem::path& models_dir);
ToolState dumbbell_state(const std::filesystem::path& models_dir);
ToolState coupling_state(const std::filesystem::path& models_dir);
ToolState phantom_contact_state(const std::filesystem::path& models_dir);
ToolState phantom_guidance_state(const std::filesystem::path& models_dir);
// Guidance mode 3: the teacher's circle on the plane of 003 §6.1, the trainee pressing into it.
ToolState phantom_guidance_plane_state(const std::filesystem::path& models_dir);

// The scene haptos-viz draws for the state at 640 × 480 with the tool's camera preset.
Scene tool_state_scene(const ToolState& state);

}  // namespace haptos::viz::snapshot
