// Frames per second of haptos-viz's telemetry scenes (issue 7), as --live and --video draw them:
// per frame, a new TelemetryFrame → telemetry_scene (robot at the streamed angles, force arrow,
// overlay; the wall for the wall tool) → render → pixels read back, with the camera fixed as a
// sequence keeps it. The sizes and anti-aliasing modes of bench_modes.hpp.
// Reported, not judged: `./haptos bench viz`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "haptos/viz/renderer.hpp"
#include "haptos/viz/telemetry_scene.hpp"

#include "bench_modes.hpp"

namespace {

namespace viz = haptos::viz;
const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
constexpr double kPi = std::numbers::pi;
constexpr double kUradPerRad = 1e6;
// Joints sweep ±0.2 rad at 0.5 Hz of a 60 Hz frame clock and the push grows, so frames differ.
constexpr double kSweep_rad = 0.2;
constexpr double kSweepStep_rad = 2.0 * kPi * 0.5 / 60.0;
constexpr double kPush_mN = 20'000.0;
constexpr std::uint64_t kFramePeriod_ns = 16'666'667;

void telemetry_frames(benchmark::State& state, std::uint16_t tool_id) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  viz::RendererOptions options = haptos::viz::bench::renderer_options(state);
  const viz::TelemetrySceneModel model{viz::load_urdf(kModels / "puma560.urdf"), {}};
  const double q0_rad[] = {0.0, kPi / 4, kPi, 0.0, kPi / 4, 0.0};
  haptos::wire::TelemetryFrame frame;
  frame.n_joints = 6;
  frame.tool_id = tool_id;
  frame.safety_state = 3;
  frame.ft_status = haptos::wire::FtStatus::kOk;
  viz::Renderer renderer(options);
  viz::FrameView view;
  view.width_px = width;
  view.height_px = height;
  double phase = 0.0;
  const auto set_pose = [&] {
    for (int k = 0; k < 6; ++k) {
      frame.q_urad[k] =
          static_cast<std::int32_t>((q0_rad[k] + kSweep_rad * std::sin(phase)) * kUradPerRad);
    }
    frame.force_sensor_mN[2] = static_cast<std::int32_t>(-kPush_mN * (0.5 + 0.5 * std::sin(phase)));
    frame.t_ns += kFramePeriod_ns;
    phase += kSweepStep_rad;
  };
  set_pose();
  view.camera = viz::telemetry_scene(model, frame, {}, view).camera;
  renderer.render(viz::telemetry_scene(model, frame, {}, view), width, height);  // JIT
  for (auto _ : state) {
    set_pose();
    const viz::Image image =
        renderer.render(viz::telemetry_scene(model, frame, {}, view), width, height);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}


constexpr std::uint16_t kGravityTool = 2;
constexpr std::uint16_t kWallTool = 3;
BENCHMARK_CAPTURE(telemetry_frames, puma560_gravity, kGravityTool)
    ->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK_CAPTURE(telemetry_frames, puma560_wall, kWallTool)
    ->Apply(haptos::viz::bench::sizes_and_modes);

}  // namespace
