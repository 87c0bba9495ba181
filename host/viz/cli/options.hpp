// The haptos-viz command line: what to draw (a source), where to put it (an output), and how to
// look at it (the view). Sources and outputs are variants so that the replay and live sources and
// the video output slot in beside the robot source and the PNG output.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "haptos/viz/camera.hpp"
#include "haptos/viz/wall_scene.hpp"

namespace haptos::viz::cli {

// A robot from its URDF at fixed joint values (rad for revolute joints, m for prismatic ones).
struct RobotSource {
  std::filesystem::path urdf;
  std::vector<double> q;  // empty: every actuated joint at zero
};
// A telemetry recording (.htrec, host/telemetry).
struct ReplaySource {
  std::filesystem::path file;
};
// Telemetry arriving on a UDP address, watched for duration_s (or until SIGINT).
struct LiveSource {
  std::string url;
  double duration_s = 10.0;
};
using Source = std::variant<RobotSource, ReplaySource, LiveSource>;

// One picture: of the robot source, of a recording at snapshot_s seconds from its first telemetry
// frame, or of the newest live state when the watch ends.
struct PngOutput {
  std::filesystem::path path;
  double snapshot_s = 0.0;
};
// A PNG sequence DIR/frame-00000.png ... at ViewOptions::fps.
struct FramesOutput {
  std::filesystem::path dir;
};
// An H.264 MP4 made by ffmpeg from raw RGB frames at ViewOptions::fps.
struct VideoOutput {
  std::filesystem::path path;
};
// Time-series PNGs (gnuplot) and CSV tables of a recording, into dir.
struct PlotOutput {
  std::filesystem::path dir;
};
using Output = std::variant<PngOutput, FramesOutput, VideoOutput, PlotOutput>;

// Which robot a telemetry stream is drawn with: a URDF file, or a robot of models_dir by name,
// or (both empty) the robot its joint count implies (telemetry_names.hpp).
struct TelemetryOptions {
  std::filesystem::path urdf;
  std::string robot;
  std::filesystem::path models_dir;
  // The wall tool's geometry (not in the telemetry): --wall, else the recording's parameter
  // events, else the tool's defaults.
  std::optional<WallGeometry> wall;
  double start_s = 0.0;      // replay window for frames and videos, from the first frame
  double end_s = -1.0;       // < 0: the recording's end
  double speed = 1.0;        // recording seconds per video second
};

inline constexpr double kDefaultFps = 30.0;
inline constexpr double kMaxFps = 240.0;

// A camera given on the command line: position, target, vertical field of view.
struct UserCamera {
  Eigen::Vector3d position_m;
  Eigen::Vector3d target_m;
  double fov_y_deg;
};

inline constexpr int kDefaultWidth_px = 640;
inline constexpr int kDefaultHeight_px = 480;
inline constexpr int kDefaultSupersample = 2;

struct ViewOptions {
  int width_px = kDefaultWidth_px;
  int height_px = kDefaultHeight_px;
  CameraView preset = CameraView::kIso;
  std::optional<UserCamera> camera;  // overrides the preset
  std::string title;                 // drawn top left when not empty
  int supersample = kDefaultSupersample;
  int multisample = 0;  // samples a pixel instead of supersampling; 0 is off
  bool fxaa = false;    // FXAA post pass instead of supersampling
  double fps = kDefaultFps;  // frames a second of --frames, --video and the live view
};

struct Options {
  Source source;
  Output output;
  ViewOptions view;
  TelemetryOptions telemetry;
};

// What the command line asks for: run with options, print help, or fail with one line.
struct ParseResult {
  enum class Action { kRun, kHelp, kError };
  Action action = Action::kError;
  Options options;
  std::string message;  // the help text, or the error (one line, without the program name)
};

ParseResult parse_command_line(int argc, const char* const* argv);

// "a,b,c" → numbers; "WxH" → size; "px,py,pz,tx,ty,tz[,fov]" → camera. Each throws
// std::invalid_argument with a message naming the flag and the offending text.
std::vector<double> parse_number_list(const std::string& flag, const std::string& text);
std::pair<int, int> parse_size(const std::string& text);
UserCamera parse_camera(const std::string& text);

}  // namespace haptos::viz::cli
