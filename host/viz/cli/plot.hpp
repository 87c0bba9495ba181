// haptos-viz --plot DIR (and `./haptos plot FILE`): the recording as time-series PNGs drawn by
// gnuplot — joints.png (joint angles, °), torques.png (commanded torques after safety, N·m),
// force.png (F/T force components and |F|, N), safety.png (supervisor state over time with the
// fault events marked) — plus the CSV tables of host/telemetry's exporter (telemetry.csv,
// event.csv). Each file is written under a temporary name and renamed, so a failure leaves no
// half-written picture.
#pragma once

#include <filesystem>
#include <ostream>

#include "haptos/viz/replay.hpp"

namespace haptos::viz::cli {

inline constexpr int kPlotWidth_px = 960;
inline constexpr int kPlotHeight_px = 540;

// Throws VizError (gnuplot missing or failing, no telemetry, a file that cannot be written).
void write_plots(const std::filesystem::path& recording, const Replay& replay,
                 const std::filesystem::path& dir, std::ostream& err);

}  // namespace haptos::viz::cli
