#include "telemetry_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "haptos/telemetry/recording.hpp"
#include "haptos/viz/error.hpp"
#include "haptos/viz/live.hpp"
#include "haptos/viz/renderer.hpp"
#include "haptos/viz/replay.hpp"
#include "haptos/viz/robot_scene.hpp"
#include "haptos/viz/telemetry_names.hpp"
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
      std::filesystem::create_directories(frames->dir);
    }
  }
  ~FrameSink() {
    if (!tmp_.empty()) {
      std::error_code ec;
      std::filesystem::remove(tmp_, ec);
    }
  }
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  void add(const Image& image) {
    if (ffmpeg_) {
      ffmpeg_->write(image.rgb.data(), image.rgb.size());
    } else if (const auto* frames = std::get_if<FramesOutput>(&options_.output)) {
      char name[32];
      std::snprintf(name, sizeof name, "frame-%05d.png", count_);
      write_png(frames->dir / name, image);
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
    }
  }
  int count() const { return count_; }

 private:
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
  return r;
}

// One camera for a whole sequence, so the picture does not breathe: the preset fitted to the
// first frame's scene and every handle position the sequence visits.
Camera sequence_camera(const TelemetrySceneModel& model, const Replay& replay,
                       const TelemetryContext& context, const FrameView& view) {
  const Scene first = telemetry_scene(model, replay.telemetry.front(), context, view);
  if (view.camera) return *view.camera;
  Bounds bounds = scene_bounds(first);
  for (const wire::TelemetryFrame& f : replay.telemetry) {
    bounds.add(handle_pose(model.robot, telemetry_joint_angles(model.robot, f)).translation());
  }
  bounds.add({bounds.min_m.x(), bounds.min_m.y(), std::min(bounds.min_m.z(), first.ground.z_m)});
  return fit_camera(bounds, view.preset, kRobotFov_deg,
                    static_cast<double>(view.width_px) / view.height_px);
}

int replay_run(const Options& options, const ReplaySource& source, std::ostream& err) {
  const Replay replay = load_replay(source.file);
  err << "haptos-viz: " << source.file.string() << ": " << replay_summary(replay) << "\n";
  if (const auto* plot = std::get_if<PlotOutput>(&options.output)) {
    write_plots(source.file, replay, plot->dir, err);
    return 0;
  }
  if (replay.telemetry.empty()) {
    throw VizError(source.file.string() + ": no telemetry frames to draw");
  }
  TelemetrySceneModel model{telemetry_robot(options.telemetry, replay.telemetry.front().n_joints),
                            {}};
  if (options.telemetry.wall) {
    model.wall = *options.telemetry.wall;
  } else if (apply_wall_param_events(model.wall, replay.events) > 0) {
    err << "haptos-viz: wall geometry from the recording's parameter events\n";
  }
  FrameView view = frame_view(options.view);
  Renderer renderer(renderer_options(options.view));
  TelemetryContext context{replay.t0_ns(), ""};
  if (const auto* png = std::get_if<PngOutput>(&options.output)) {
    const auto t_ns = static_cast<std::uint64_t>(std::llround(png->snapshot_s * kNsPerS));
    const wire::TelemetryFrame& frame = *telemetry_at(replay, t_ns);
    context.last_event = last_fault_event(replay, frame.t_ns);
    write_png(png->path, renderer.render(telemetry_scene(model, frame, context, view),
                                         view.width_px, view.height_px));
    return 0;
  }
  view.camera = sequence_camera(model, replay, context, view);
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
    sink.add(renderer.render(telemetry_scene(model, frame, context, view), view.width_px,
                             view.height_px));
    progress(err, k + 1, total);
  }
  sink.finish();
  return 0;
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
      model = TelemetrySceneModel{telemetry_robot(options.telemetry, s.newest->n_joints),
                                  options.telemetry.wall.value_or(WallGeometry{})};
      renderer.emplace(renderer_options(options.view));
      context.t0_ns = s.newest->t_ns;
      if (!view.camera) view.camera = telemetry_scene(*model, *s.newest, context, view).camera;
      if (sequence) sink.emplace(options);
    }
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

RobotModel telemetry_robot(const TelemetryOptions& options, std::uint8_t n_joints) {
  std::filesystem::path urdf = options.urdf;
  if (urdf.empty()) {
    const std::optional<RobotKind> kind = options.robot.empty()
                                              ? robot_kind_for_joints(n_joints)
                                              : robot_kind_from_name(options.robot);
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
