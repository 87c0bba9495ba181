#include "options.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "haptos/viz/renderer.hpp"
#include "haptos/viz/telemetry_names.hpp"

namespace haptos::viz::cli {
namespace {

constexpr double kMaxFov_deg = 170.0;  // beyond this the perspective is all distortion
constexpr double kDefaultUserFov_deg = 40.0;

double parse_number(const std::string& flag, std::string_view item) {
  double value = 0.0;
  const char* first = item.data();
  const char* last = item.data() + item.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || end != last || !std::isfinite(value)) {
    throw std::invalid_argument(flag + ": '" + std::string(item) + "' is not a number");
  }
  return value;
}

std::string joined_views() {
  std::string s;
  for (const CameraView v :
       {CameraView::kIso, CameraView::kFront, CameraView::kSide, CameraView::kTop}) {
    if (!s.empty()) s += ", ";
    s += camera_view_name(v);
  }
  return s;
}

void check_output_path(const std::filesystem::path& path) {
  if (path.extension() != ".png") {
    throw std::invalid_argument("--out: '" + path.string() + "' must name a .png file");
  }
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw std::invalid_argument("--out: the directory '" + dir.string() + "' does not exist");
  }
}

// A directory to write into: it exists, or (create) its parent does and it will be made.
void check_output_dir(const std::string& flag, const std::filesystem::path& dir, bool create) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (std::filesystem::exists(dir, ec)) {
    throw std::invalid_argument(flag + ": '" + dir.string() + "' is not a directory");
  }
  const std::filesystem::path parent = dir.has_parent_path() ? dir.parent_path() : ".";
  if (create && std::filesystem::is_directory(parent, ec) && !std::filesystem::exists(dir, ec)) {
    return;
  }
  throw std::invalid_argument(flag + ": the directory '" + (create ? parent : dir).string() +
                              "' does not exist");
}

}  // namespace

std::vector<double> parse_number_list(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = std::string_view(text).substr(
        start, comma == std::string::npos ? std::string::npos : comma - start);
    out.push_back(parse_number(flag, item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  int w = 0;
  int h = 0;
  const auto parse_side = [&](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
  };
  if (x == std::string::npos || !parse_side(std::string_view(text).substr(0, x), w) ||
      !parse_side(std::string_view(text).substr(x + 1), h)) {
    throw std::invalid_argument("--size: '" + text + "' is not WIDTHxHEIGHT (e.g. 640x480)");
  }
  if (w < 1 || h < 1 || w > kMaxImageSide_px || h > kMaxImageSide_px) {
    throw std::invalid_argument("--size: " + text + " is outside 1.." +
                                std::to_string(kMaxImageSide_px) + " pixels a side");
  }
  return {w, h};
}

UserCamera parse_camera(const std::string& text) {
  const std::vector<double> v = parse_number_list("--camera", text);
  if (v.size() != 6 && v.size() != 7) {
    throw std::invalid_argument(
        "--camera: expected px,py,pz,tx,ty,tz[,fov] (6 or 7 numbers), got " +
        std::to_string(v.size()));
  }
  UserCamera c{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v.size() == 7 ? v[6] : kDefaultUserFov_deg};
  if (!(c.fov_y_deg > 0.0 && c.fov_y_deg < kMaxFov_deg)) {
    throw std::invalid_argument("--camera: the field of view must be between 0 and " +
                                std::to_string(static_cast<int>(kMaxFov_deg)) + " degrees");
  }
  if ((c.position_m - c.target_m).norm() <= 0.0) {
    throw std::invalid_argument("--camera: position and target are the same point");
  }
  return c;
}

ParseResult parse_command_line(int argc, const char* const* argv) {
  CLI::App app{
      "haptos-viz: renders haptos scenes offscreen (OSMesa).\n"
      "  a robot:    --urdf FILE [--q ...] --out x.png\n"
      "  a recording: --replay FILE.htrec --snapshot T --out x.png | --frames DIR | --video x.mp4 "
      "| --plot DIR\n"
      "  live:       --live udp://HOST:PORT [--duration S] --out x.png | --frames DIR | --video x.mp4",
      "haptos-viz"};
  std::string urdf;
  std::string q;
  std::string out;
  std::string size;
  std::string camera;
  std::string view = "iso";
  std::string title;
  std::string replay;
  std::string live;
  std::string frames;
  std::string video;
  std::string plot;
  std::string wall;
  std::optional<double> snapshot_s;
  int supersample = kDefaultSupersample;
  int multisample = 0;
  bool fxaa = false;
  Options options;
  TelemetryOptions& t = options.telemetry;
  double duration_s = LiveSource{}.duration_s;
  app.add_option("--urdf", urdf, "robot description (URDF); with telemetry: the robot drawn");
  app.add_option("--q", q, "joint values a,b,c,... in rad (m for prismatic joints); default all 0");
  app.add_option("--replay", replay, "a telemetry recording (.htrec) to draw");
  app.add_option("--live", live, "udp://HOST:PORT to receive telemetry on (port 0: any)");
  app.add_option("--duration", duration_s, "seconds to watch the live stream (default 10)");
  app.add_option("--robot", t.robot, "puma560, ur5e or phantom10a from --models-dir (default: by "
                                     "the stream's joint count, 6: puma560, 3: phantom10a)");
  app.add_option("--models-dir", t.models_dir, "where --robot's URDF is (default shared/models)");
  app.add_option("--wall", wall, "the wall tool's geometry, base frame, m: plane:nx,ny,nz,d or "
                                 "box:cx,cy,cz,hx,hy,hz (default: the tool's plane:0,0,1,0.4)");
  app.add_option("--snapshot", snapshot_s, "with --replay --out: seconds from the first frame");
  app.add_option("--out", out, "the PNG to write");
  app.add_option("--frames", frames, "write a PNG sequence frame-NNNNN.png into this directory");
  app.add_option("--video", video, "write an MP4 (H.264, needs ffmpeg)");
  app.add_option("--plot", plot, "write time-series PNGs (gnuplot) and CSV into this directory");
  app.add_option("--fps", options.view.fps, "frames a second of --frames/--video (default 30)");
  app.add_option("--start", t.start_s, "replay from this many seconds after the first frame");
  app.add_option("--end", t.end_s, "replay up to this many seconds after the first frame");
  app.add_option("--speed", t.speed, "recording seconds per video second (default 1)");
  app.add_option("--size", size, "image size WIDTHxHEIGHT (default 640x480)");
  app.add_option("--camera", camera, "user camera px,py,pz,tx,ty,tz[,fov_deg] in metres, z up");
  app.add_option("--view", view, "camera preset: " + joined_views() + " (default iso)");
  app.add_option("--title", title, "text drawn at the top left");
  app.add_option("--supersample", supersample, "anti-aliasing factor per axis, 1..4 (default 2)")
      ->check(CLI::Range(1, kMaxSupersample));
  app.add_option(
      "--msaa", multisample,
      "multisample anti-aliasing with N samples a pixel (2 or 4) instead of supersampling: "
      "about half the frame rate of none");
  app.add_flag("--fxaa", fxaa,
               "FXAA post-pass anti-aliasing instead of supersampling: the fastest, for live "
               "views and videos");

  ParseResult result;
  try {
    // CLI11 wants argv in its own order from the program name on, as main received it.
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    result.action = ParseResult::Action::kHelp;
    result.message = app.help();
    return result;
  } catch (const CLI::ParseError& e) {
    result.message = e.what();
    return result;
  }
  try {
    const int n_sources = !urdf.empty() + !replay.empty() + !live.empty();
    const bool telemetry = !replay.empty() || !live.empty();
    if (n_sources == 0 || (!replay.empty() && !live.empty())) {
      throw std::invalid_argument(
          "--urdf is required (or --replay FILE / --live udp://HOST:PORT, one of them)");
    }
    const int n_outputs = !out.empty() + !frames.empty() + !video.empty() + !plot.empty();
    if (n_outputs != 1) {
      throw std::invalid_argument(telemetry ? "give one output: --out, --frames, --video or --plot"
                                            : "--out is required");
    }
    std::error_code ec;
    if (!urdf.empty() && !std::filesystem::is_regular_file(urdf, ec)) {
      throw std::invalid_argument("--urdf: '" + urdf + "' is not a file");
    }
    if (telemetry) {
      t.urdf = urdf;
      if (!q.empty()) throw std::invalid_argument("--q: the joint values come from the telemetry");
      if (!t.robot.empty() && !urdf.empty())
        throw std::invalid_argument("--robot and --urdf exclude each other; choose one");
      if (!t.robot.empty() && !robot_kind_from_name(t.robot))
        throw std::invalid_argument("--robot: '" + t.robot + "' is not puma560, ur5e or phantom10a");
      if (!wall.empty()) t.wall = parse_wall(wall);
      if (!replay.empty()) {
        if (!std::filesystem::is_regular_file(replay, ec))
          throw std::invalid_argument("--replay: '" + replay + "' is not a file");
        options.source = ReplaySource{replay};
      } else {
        if (!(duration_s > 0.0))
          throw std::invalid_argument("--duration: must be more than 0 seconds");
        options.source = LiveSource{live, duration_s};
      }
      if (!(options.view.fps > 0.0 && options.view.fps <= kMaxFps))
        throw std::invalid_argument("--fps: must be in (0, " +
                                    std::to_string(static_cast<int>(kMaxFps)) + "]");
      if (!(t.speed > 0.0)) throw std::invalid_argument("--speed: must be more than 0");
      if (t.start_s < 0.0 || (t.end_s >= 0.0 && t.end_s <= t.start_s))
        throw std::invalid_argument("--start/--end: need 0 <= start < end");
    } else {
      RobotSource source;
      source.urdf = urdf;
      source.q = parse_number_list("--q", q);
      options.source = source;
    }
    if (!out.empty()) {
      check_output_path(out);
      if (!replay.empty() && !snapshot_s)
        throw std::invalid_argument("--out with --replay needs --snapshot T (seconds)");
      if (snapshot_s && !(*snapshot_s >= 0.0))
        throw std::invalid_argument("--snapshot: must be 0 seconds or more");
      options.output = PngOutput{out, snapshot_s.value_or(0.0)};
    } else if (!telemetry) {
      throw std::invalid_argument("--out is required");
    } else if (!frames.empty()) {
      check_output_dir("--frames", frames, true);
      options.output = FramesOutput{frames};
    } else if (!video.empty()) {
      if (std::filesystem::path(video).extension() != ".mp4")
        throw std::invalid_argument("--video: '" + video + "' must name a .mp4 file");
      const std::filesystem::path p = video;
      check_output_dir("--video", p.has_parent_path() ? p.parent_path() : ".", false);
      options.output = VideoOutput{video};
    } else {
      if (replay.empty()) throw std::invalid_argument("--plot needs --replay FILE");
      check_output_dir("--plot", plot, true);
      options.output = PlotOutput{plot};
    }
    ViewOptions& v = options.view;
    if (!size.empty()) std::tie(v.width_px, v.height_px) = parse_size(size);
    if (std::holds_alternative<VideoOutput>(options.output) &&
        (v.width_px % 2 != 0 || v.height_px % 2 != 0)) {
      throw std::invalid_argument("--size: a video needs an even width and height (H.264 4:2:0)");
    }
    const std::optional<CameraView> preset = camera_view_from_name(view);
    if (!preset)
      throw std::invalid_argument("--view: '" + view + "' is not one of " + joined_views());
    v.preset = *preset;
    if (!camera.empty()) v.camera = parse_camera(camera);
    v.title = title;
    if (fxaa && multisample != 0)
      throw std::invalid_argument("--fxaa and --msaa exclude each other; choose one");
    if (fxaa && app.count("--supersample") > 0 && supersample > 1)
      throw std::invalid_argument("--fxaa and --supersample exclude each other; choose one");
    if (fxaa) supersample = 1;
    if (multisample != 0) {
      if (app.count("--supersample") > 0 && supersample > 1) {
        throw std::invalid_argument("--msaa and --supersample exclude each other; choose one");
      }
      if (multisample < 2)
        throw std::invalid_argument("--msaa: " + std::to_string(multisample) +
                                    " is not 2 or more samples");
      supersample = 1;
    }
    v.supersample = supersample;
    v.multisample = multisample;
    v.fxaa = fxaa;
    result.options = options;
    result.action = ParseResult::Action::kRun;
  } catch (const std::invalid_argument& e) {
    result.message = e.what();
  }
  return result;
}

}  // namespace haptos::viz::cli
