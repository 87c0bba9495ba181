#include "telemetry_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <unistd.h>

#include "haptos/telemetry/recording.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/live.hpp"
#include "haptos/viz/renderer.hpp"
#include "haptos/viz/replay.hpp"
#include "haptos/viz/robot_scene.hpp"
#include "haptos/viz/telemetry_names.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "plot.hpp"
#include "subprocess.hpp"

namespace haptos::viz::cli {
namespace {

constexpr int kExitFailure = 1;
constexpr double kNsPerS = 1e9;
constexpr int kProgressSteps = 10;  // a progress line every tenth of the work

FrameView frame_view(const ViewOptions& v) {
  FrameView view;
  view.width_px = v.width_px;
  view.height_px = v.height_px;
  view.preset = v.preset;
  if (v.camera) view.camera = look_at_camera(v.camera->position_m, v.camera->target_m, v.camera->fov_y_deg);
  return view;
}

// Where the frames go: PNG files, ffmpeg's stdin, or (for one PNG) nowhere until the end.
class FrameSink {
 public:
  FrameSink(const Options& options) : options_(options) {
    if (const auto* video = std::get_if<VideoOutput>(&options.output)) {
      tmp_ = video->path;
      tmp_ += ".tmp";
      char fps[32];
      std::snprintf(fps, sizeof fps, "%g", options.view.fps);
      const std::string size =
          std::to_string(options.view.width_px) + "x" + std::to_string(options.view.height_px);
      ffmpeg_.emplace(std::vector<std::string>{
          "ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24",
          "-s", size, "-r", fps, "-i", "-", "-c:v", "libx264", "-preset", "veryfast",
          "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp_.string()});
    } else if (const auto* frames = std::get_if<FramesOutput>(&options.output)) {
      // The sequence goes into a temporary sibling of DIR, which becomes DIR (or, for a DIR that
      // exists, gives it its frames) only when every frame is written: a failing run leaves
      // nothing behind.
      const std::filesystem::path dir = frames->dir.lexically_normal();
      const std::filesystem::path name = dir.has_filename() ? dir.filename() : dir.parent_path().filename();
      tmp_ = (dir.has_filename() ? dir : dir.parent_path()).parent_path() /
             ("." + name.string() + ".tmp-" + std::to_string(::getpid()));
      std::filesystem::remove_all(tmp_);
      std::filesystem::create_directory(tmp_);
    }
  }
  ~FrameSink() {
    if (!tmp_.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(tmp_, ec);
    }
  }
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  void add(const Image& image) {
    if (ffmpeg_) {
      ffmpeg_->write(image.rgb.data(), image.rgb.size());
    } else if (std::holds_alternative<FramesOutput>(options_.output)) {
      write_png(tmp_ / frame_name(count_), image);
    }
    ++count_;
  }

  void finish() {
    if (ffmpeg_) {
      const bool ok = ffmpeg_->finish();
      ffmpeg_.reset();
      if (!ok) throw VizError("--video: ffmpeg failed (its message is above)");
      const auto& video = std::get<VideoOutput>(options_.output);
      std::filesystem::rename(tmp_, video.path);
      tmp_.clear();
    } else if (const auto* frames = std::get_if<FramesOutput>(&options_.output)) {
      if (!std::filesystem::exists(frames->dir)) {
        std::filesystem::rename(tmp_, frames->dir);
      } else {
        for (int k = 0; k < count_; ++k) {
          std::filesystem::rename(tmp_ / frame_name(k), frames->dir / frame_name(k));
        }
        std::filesystem::remove_all(tmp_);
      }
      tmp_.clear();
    }
  }
  int count() const { return count_; }

 private:
  static std::string frame_name(int k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%05d.png", k);
    return name;
  }

  const Options& options_;
  std::optional<PipeToProgram> ffmpeg_;
  std::filesystem::path tmp_;
  int count_ = 0;
};

void progress(std::ostream& err, int done, int total) {
  const int step = std::max(1, total / kProgressSteps);
  if (done % step == 0 || done == total) {
    err << "haptos-viz: frame " << done << "/" << total << "\n" << std::flush;
  }
}

RendererOptions renderer_options(const ViewOptions& v) {
  RendererOptions r;
  r.supersample = v.supersample;
  r.multisample = v.multisample;
  r.fxaa = v.fxaa;
  return r;
}

// One camera for a whole sequence, so the picture does not breathe. For a recording about a tool
// with a scene: that tool's preset at its first frame (it frames the tool's geometry, which the
// handle stays near); else the preset fitted to the first frame's scene and every handle position
// the sequence visits (frames that cannot be drawn are left to fail when they are drawn).
Camera sequence_camera(const TelemetrySceneModel& model, const Replay& replay,
                       std::uint16_t main_tool, const FrameView& view) {
  if (view.camera) return *view.camera;
  TelemetryContext context{replay.t0_ns(), ""};
  if (tool_has_scene(main_tool)) {
    for (std::size_t i = 0; i < replay.telemetry.size(); ++i) {
      if (replay.telemetry[i].tool_id != main_tool) continue;
      set_trail(context, replay.telemetry, i);
      return telemetry_scene(model, replay.telemetry[i], context, view).camera;
    }
  }
  const Scene first = telemetry_scene(model, replay.telemetry.front(), context, view);
  Bounds bounds = scene_bounds(first);
  for (const wire::TelemetryFrame& f : replay.telemetry) {
    if (f.n_joints != model.robot.actuated.size()) continue;
    bounds.add(handle_pose(model.robot, telemetry_joint_angles(model.robot, f)).translation());
  }
  bounds.add({bounds.min_m.x(), bounds.min_m.y(), std::min(bounds.min_m.z(), first.ground.z_m)});
  return fit_camera(bounds, view.preset, kRobotFov_deg,
                    static_cast<double>(view.width_px) / view.height_px);
}

std::uint16_t recording_main_tool(const Replay& replay) {
  std::vector<std::uint16_t> ids;
  ids.reserve(replay.telemetry.size());
  for (const wire::TelemetryFrame& f : replay.telemetry) ids.push_back(f.tool_id);
  return main_tool_id(ids);
}

int replay_run(const Options& options, const ReplaySource& source, std::ostream& err) {
  const Replay replay = load_replay(source.file);
  err << "haptos-viz: " << source.file.string() << ": " << replay_summary(replay) << "\n";
  const std::uint16_t main_tool = recording_main_tool(replay);
  if (!replay.telemetry.empty()) {
    err << "haptos-viz: " << source.file.string() << ": main tool: " << tool_name(main_tool)
        << (tool_has_scene(main_tool) ? " (its scene)" : "") << "\n";
  }
  if (const auto* plot = std::get_if<PlotOutput>(&options.output)) {
    write_plots(source.file, replay, plot->dir, err);
    return 0;
  }
  if (replay.telemetry.empty()) {
    throw VizError(source.file.string() + ": no telemetry frames to draw");
  }
  TelemetrySceneModel model{
      telemetry_robot(options.telemetry, replay.telemetry.front().n_joints, main_tool), {}};
  if (options.telemetry.wall) {
    model.wall = *options.telemetry.wall;
  } else if (apply_wall_param_events(model.wall, replay.events) > 0) {
    err << "haptos-viz: wall geometry from the recording's parameter events\n";
  }
  if (apply_tool_param_events(model.params, main_tool, replay.events) > 0) {
    err << "haptos-viz: " << tool_name(main_tool) << " parameters from the recording's events\n";
  }
  FrameView view = frame_view(options.view);
  Renderer renderer(renderer_options(options.view));
  TelemetryContext context{replay.t0_ns(), ""};
  if (const auto* png = std::get_if<PngOutput>(&options.output)) {
    const auto t_ns = static_cast<std::uint64_t>(std::llround(png->snapshot_s * kNsPerS));
    const wire::TelemetryFrame& frame = *telemetry_at(replay, t_ns);
    context.last_event = last_fault_event(replay, frame.t_ns);
    set_trail(context, replay.telemetry, static_cast<std::size_t>(&frame - replay.telemetry.data()));
    write_png(png->path, renderer.render(telemetry_scene(model, frame, context, view),
                                         view.width_px, view.height_px));
    return 0;
  }
  view.camera = sequence_camera(model, replay, main_tool, view);
  const TelemetryOptions& t = options.telemetry;
  const double duration_s = static_cast<double>(replay.duration_ns()) / kNsPerS;
  const double end_s = t.end_s < 0.0 ? duration_s : std::min(t.end_s, duration_s);
  const double step_s = t.speed / options.view.fps;
  const int total = std::max(1, static_cast<int>(std::floor((end_s - t.start_s) / step_s)) + 1);
  FrameSink sink(options);
  for (int k = 0; k < total; ++k) {
    const double at_s = t.start_s + k * step_s;
    const wire::TelemetryFrame& frame =
        *telemetry_at(replay, static_cast<std::uint64_t>(std::llround(at_s * kNsPerS)));
    context.last_event = last_fault_event(replay, frame.t_ns);
    set_trail(context, replay.telemetry, static_cast<std::size_t>(&frame - replay.telemetry.data()));
    sink.add(renderer.render(telemetry_scene(model, frame, context, view), view.width_px,
                             view.height_px));
    progress(err, k + 1, total);
  }
  sink.finish();
  return 0;
}

// The live view's trail: the states it drew, newest last, kept to the trail window; the run
// start is the first state of the current tool's active run.
void add_to_trail(TelemetryContext& context, const wire::TelemetryFrame& newest) {
  std::vector<wire::TelemetryFrame>& trail = context.trail;
  if (!trail.empty() && trail.back().seq == newest.seq) return;
  const bool active = safety_state_passes_torque(newest.safety_state);
  if (!active || (context.run_start && context.run_start->tool_id != newest.tool_id)) {
    context.run_start.reset();
  }
  if (active && !context.run_start) context.run_start = newest;
  trail.push_back(newest);
  const auto window_ns = static_cast<std::uint64_t>(kTrailWindow_s * kNsPerS);
  std::size_t drop = 0;
  while (drop < trail.size() && newest.t_ns - trail[drop].t_ns > window_ns) ++drop;
  drop = std::max(drop, trail.size() > kTrailMaxFrames ? trail.size() - kTrailMaxFrames : 0);
  trail.erase(trail.begin(), trail.begin() + static_cast<std::ptrdiff_t>(drop));
}

int live_run(const Options& options, const LiveSource& source, std::ostream& err) {
  if (std::holds_alternative<PlotOutput>(options.output)) throw VizError("--plot needs --replay");
  LiveSubscriber subscriber(source.url);
  err << "haptos-viz: listening on port " << subscriber.port() << " for " << source.duration_s
      << " s\n" << std::flush;
  const auto period = std::chrono::duration<double>(1.0 / options.view.fps);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(source.duration_s);
  std::optional<TelemetrySceneModel> model;
  std::optional<Renderer> renderer;
  std::optional<FrameSink> sink;
  FrameView view = frame_view(options.view);
  TelemetryContext context;
  auto next_frame = std::chrono::steady_clock::now();
  const bool sequence = !std::holds_alternative<PngOutput>(options.output);
  while (std::chrono::steady_clock::now() < end) {
    const auto wait = std::chrono::duration_cast<std::chrono::nanoseconds>(period).count();
    subscriber.poll(static_cast<std::uint64_t>(wait));
    const LiveState& s = subscriber.state();
    if (!s.newest || std::chrono::steady_clock::now() < next_frame) continue;
    next_frame += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    if (!model) {
      model = TelemetrySceneModel{
          telemetry_robot(options.telemetry, s.newest->n_joints, s.newest->tool_id),
          options.telemetry.wall.value_or(WallGeometry{})};
      renderer.emplace(renderer_options(options.view));
      context.t0_ns = s.newest->t_ns;
      if (!view.camera) view.camera = telemetry_scene(*model, *s.newest, context, view).camera;
      if (sequence) sink.emplace(options);
    }
    add_to_trail(context, *s.newest);
    if (sequence) {
      context.last_event = s.last_fault ? s.last_fault->text.data() : "";
      sink->add(renderer->render(telemetry_scene(*model, *s.newest, context, view), view.width_px,
                                 view.height_px));
    }
  }
  const LiveState& s = subscriber.state();
  err << "haptos-viz: live: " << live_summary(s.stats) << "\n";
  if (!s.newest) throw VizError("--live: no telemetry arrived on " + source.url);
  if (const auto* png = std::get_if<PngOutput>(&options.output)) {
    context.last_event = s.last_fault ? s.last_fault->text.data() : "";
    write_png(png->path, renderer->render(telemetry_scene(*model, *s.newest, context, view),
                                          view.width_px, view.height_px));
  } else {
    sink->finish();
    err << "haptos-viz: " << sink->count() << " frames\n";
  }
  return 0;
}

}  // namespace

RobotModel telemetry_robot(const TelemetryOptions& options, std::uint8_t n_joints,
                           std::uint16_t tool_id) {
  std::filesystem::path urdf = options.urdf;
  if (urdf.empty()) {
    // A robot named on the command line, else the one the tool works on, else by joint count.
    const std::string tool_robot = tool_robot_name(tool_id);
    const std::optional<RobotKind> kind =
        !options.robot.empty() ? robot_kind_from_name(options.robot)
        : !tool_robot.empty()  ? robot_kind_from_name(tool_robot)
                               : robot_kind_for_joints(n_joints);
    if (!kind) {
      throw VizError("the telemetry has " + std::to_string(n_joints) +
                     " joints and no robot of shared/models has that many; give --urdf");
    }
    const std::filesystem::path dir =
        options.models_dir.empty() ? std::filesystem::path(HAPTOS_MODELS_DIR) : options.models_dir;
    urdf = dir / (std::string(robot_file_stem(*kind)) + ".urdf");
  }
  return load_urdf(urdf);
}

int run_telemetry(const Options& options, std::ostream& err) {
  try {
    // The helper programs are looked for before any work, so their absence is the only message.
    if (std::holds_alternative<VideoOutput>(options.output) && find_on_path("ffmpeg").empty()) {
      throw VizError("--video: ffmpeg is not on PATH (Debian package ffmpeg); try --frames DIR");
    }
    if (std::holds_alternative<PlotOutput>(options.output) && find_on_path("gnuplot").empty()) {
      throw VizError("--plot: gnuplot is not on PATH (Debian package gnuplot-nox)");
    }
    if (const auto* replay = std::get_if<ReplaySource>(&options.source)) {
      return replay_run(options, *replay, err);
    }
    return live_run(options, std::get<LiveSource>(options.source), err);
  } catch (const std::exception& e) {
    err << "haptos-viz: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace haptos::viz::cli
