// The fixed scenes the snapshot tests render.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "haptos/viz/renderer.hpp"
#include "haptos/viz/scene.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz::snapshot {

inline constexpr int kWidth_px = 640;
inline constexpr int kHeight_px = 480;

// Every kind of scene element once: box, cylinder, sphere, capsule, force arrows, a line-strip
// trail, a mesh, a translucent torus surface patch, a screen title and a label on a point, seen
// from a fixed camera.
Scene primitives_scene();

// A robot as haptos-viz draws it at joint values q: preset iso camera, title, caption.
Scene robot_scene_at(const std::filesystem::path& urdf, const std::vector<double>& q,
                     const std::string& title);

// A fixed telemetry state of the PUMA 560 (6 joints at the Robotics Toolbox's qn, gravity tool,
// ACTIVE, a 17.5 N push on the handle), and the same robot lower down on the wall tool in contact
// with its default floor plane (12 mm in, 24 N): what haptos-viz --replay draws for such frames.
wire::TelemetryFrame puma_telemetry_frame();
wire::TelemetryFrame wall_telemetry_frame();
Scene telemetry_puma_scene(const std::filesystem::path& models_dir);
Scene telemetry_wall_scene(const std::filesystem::path& models_dir);

// One renderer for the whole test program (creating a context and compiling the shaders costs more
// than a frame).
Renderer& renderer();

}  // namespace haptos::viz::snapshot
