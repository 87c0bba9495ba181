// haptos-viz on telemetry: a recording (--replay) or a live stream (--live) drawn as a PNG at a
// time, a PNG sequence, an MP4 (ffmpeg), or plotted (plot.hpp).
#pragma once

#include <ostream>

#include "haptos/viz/telemetry_scene.hpp"
#include "options.hpp"

namespace haptos::viz::cli {

// The robot a stream of n_joints on tool tool_id is drawn with: --urdf, --robot, the tool's robot
// (the UR5e for the coupling tool), or the joint count's (TelemetryOptions); throws VizError.
RobotModel telemetry_robot(const TelemetryOptions& options, std::uint8_t n_joints,
                           std::uint16_t tool_id = 0);

// Runs a ReplaySource or LiveSource; errors as one line each on err, progress lines on err.
// Returns the exit code (0, or 1 on failure, with nothing half-written).
int run_telemetry(const Options& options, std::ostream& err);

}  // namespace haptos::viz::cli
