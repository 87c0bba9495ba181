// Frames per second of the robot scenes (issue 7: at least 60 fps at 640 × 480 so that a live view
// keeps up with 60 Hz telemetry), at the sizes and anti-aliasing modes of bench_modes.hpp.
// Each frame is what a live view does per telemetry state: build the scene at the new joint
// angles, render it, read the pixels back. Reported, not judged: `./haptos bench viz`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "haptos/viz/renderer.hpp"
#include "haptos/viz/urdf_robot.hpp"

#include "bench_modes.hpp"
#include "robot_snapshot.hpp"

namespace {

using haptos::viz::Renderer;
using haptos::viz::RendererOptions;
using haptos::viz::RobotModel;

const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
// The joints sweep ±0.2 rad around the pose at 0.5 Hz of a 60 Hz frame clock, so every frame
// differs (a renderer that cached a frame would not be measured).
constexpr double kSweep_rad = 0.2;
constexpr double kSweepStep_rad = 2.0 * std::numbers::pi * 0.5 / 60.0;

void robot_frames(benchmark::State& state, const char* urdf, std::vector<double> q0) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  RendererOptions options = haptos::viz::bench::renderer_options(state);
  if (!std::filesystem::exists(kModels / urdf)) {
    state.SkipWithError("robot URDF missing");
    return;
  }
  const RobotModel model = haptos::viz::load_urdf(kModels / urdf);
  Renderer renderer(options);
  haptos::viz::cli::ViewOptions view;
  view.width_px = width;
  view.height_px = height;
  view.title = model.name;
  renderer.render(haptos::viz::cli::robot_snapshot_scene(model, q0, view), width, height);  // JIT
  double phase = 0.0;
  for (auto _ : state) {
    std::vector<double> q = q0;
    for (double& v : q) v += kSweep_rad * std::sin(phase);
    phase += kSweepStep_rad;
    const haptos::viz::Image image =
        renderer.render(haptos::viz::cli::robot_snapshot_scene(model, q, view), width, height);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}


constexpr double kPi = std::numbers::pi;
BENCHMARK_CAPTURE(robot_frames, puma560, "puma560.urdf",
                  std::vector<double>{0.0, kPi / 4, kPi, 0.0, kPi / 4, 0.0})
    ->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK_CAPTURE(robot_frames, ur5e, "ur5e.urdf",
                  std::vector<double>{0.0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0.0})
    ->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK_CAPTURE(robot_frames, phantom10a, "phantom10a.urdf", std::vector<double>{0.3, 0.4, -0.3})
    ->Apply(haptos::viz::bench::sizes_and_modes);

}  // namespace
