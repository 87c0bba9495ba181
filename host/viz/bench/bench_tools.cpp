// Frames per second of the tools' scenes (issue 7), as --live and --video draw them: per frame a
// new TelemetryFrame (the tool's words moving: the torus angles sweeping, the shift knob along
// its bar, the dumbbell's wheels turning, the virtual UR5e swinging, the PHANToM tip pressing in
// and out of its plane, the guidance teacher going round) → telemetry_scene with its trail →
// render → pixels read back, the camera fixed as a sequence keeps it. The sizes and anti-aliasing
// modes of bench_modes.hpp. Reported, not judged: `./haptos bench viz`.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>

#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/viz/renderer.hpp"
#include "haptos/viz/telemetry_scene.hpp"

#include "bench_modes.hpp"

namespace {

namespace viz = haptos::viz;
namespace wire = haptos::wire;
namespace tools = haptos::tools;
const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
constexpr double kPi = std::numbers::pi;
constexpr double kMicro = 1e6;
constexpr double kPhaseStep_rad = 2.0 * kPi * 0.5 / 60.0;  // 0.5 Hz at a 60 Hz frame clock
constexpr std::uint64_t kFramePeriod_ns = 16'666'667;
constexpr std::size_t kTrailFrames = 120;  // 2 s of a 60 Hz view

std::int32_t micro(double v) { return static_cast<std::int32_t>(std::lround(v * kMicro)); }

using Animate = std::function<void(wire::TelemetryFrame&, double phase)>;

void tool_frames(benchmark::State& state, const char* urdf, std::uint16_t tool,
                 std::vector<double> q0, const Animate& animate) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  viz::RendererOptions options = haptos::viz::bench::renderer_options(state);
  const viz::TelemetrySceneModel model{viz::load_urdf(kModels / urdf), {}};
  wire::TelemetryFrame frame;
  frame.n_joints = static_cast<std::uint8_t>(q0.size());
  frame.tool_id = tool;
  frame.safety_state = 3;
  frame.ft_status = wire::FtStatus::kOk;
  for (std::size_t k = 0; k < q0.size(); ++k) frame.q_urad[k] = micro(q0[k]);
  viz::Renderer renderer(options);
  viz::FrameView view;
  view.width_px = width;
  view.height_px = height;
  viz::TelemetryContext context;
  double phase = 0.0;
  const auto next = [&] {
    context.trail.push_back(frame);
    if (context.trail.size() > kTrailFrames) context.trail.erase(context.trail.begin());
    frame.t_ns += kFramePeriod_ns;
    ++frame.seq;
    animate(frame, phase);
    phase += kPhaseStep_rad;
  };
  next();
  view.camera = viz::telemetry_scene(model, frame, context, view).camera;
  renderer.render(viz::telemetry_scene(model, frame, context, view), width, height);  // JIT
  for (auto _ : state) {
    next();
    const viz::Image image =
        renderer.render(viz::telemetry_scene(model, frame, context, view), width, height);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}


const std::vector<double> kPumaTorusPose = {0.55, 0.0, -0.1, -0.5, -1.15, 0.0};

void torus(benchmark::State& s) {
  namespace tt = tools::torus;
  tool_frames(s, "puma560.urdf", tt::kTorusToolId, kPumaTorusPose, [](auto& f, double p) {
    f.tool_state[tt::kTorusStateTheta1_urad] = micro(0.3 * std::sin(p));
    f.tool_state[tt::kTorusStateTheta2_urad] = micro(0.4 * std::cos(p));
    f.tool_state[tt::kTorusStateError_um + 2] = micro(0.002 * std::sin(p));
    f.tool_state[tt::kTorusStateForceNormal_mN] = micro(8e-3 * std::sin(p));
    f.tool_state[tt::kTorusStateForceT1_mN] = micro(3e-3 * std::cos(p));
  });
}

void shift(benchmark::State& s) {
  namespace st = tools::shift;
  tool_frames(s, "puma560.urdf", st::kShiftToolId, kPumaTorusPose, [](auto& f, double p) {
    f.tool_state[st::kShiftStateTheta1_urad] = micro(0.15 * std::sin(p));
    f.tool_state[st::kShiftStateGear] = std::sin(p) > 0.9 ? 3 : 0;
    f.tool_state[st::kShiftStateNormalForce_mN] = -5'000;
  });
}

void dumbbell(benchmark::State& s) {
  namespace db = tools::dumbbell;
  tool_frames(s, "puma560.urdf", db::kDumbbellToolId, {0.25, 0.35, 2.75, 0.3, -1.2, 0.4},
              [](auto& f, double p) {
                f.tool_state[db::kWordHandle_um] = micro(0.5 + 0.05 * std::sin(p));
                f.tool_state[db::kWordHandle_um + 2] = micro(0.31);
                f.tool_state[db::kWordEuler_urad] = micro(0.3 * std::sin(p));
                f.tool_state[db::kWordWheelAngle_urad] = micro(std::fmod(3.0 * p, 2.0 * kPi) - kPi);
                f.tool_state[db::kWordWheelAngle_urad + 1] = micro(std::fmod(2.0 * p, 2.0 * kPi) - kPi);
                f.tool_state[db::kWordContact] = f.tool_state[db::kWordContact + 1] = 1;
                f.tool_state[db::kWordNormalForce_mN] = 9'000;
                f.tool_state[db::kWordNormalForce_mN + 1] = 7'000;
                f.tool_state[db::kWordForce_mN] = micro(6e-3 * std::cos(p));
              });
}

void coupling(benchmark::State& s) {
  tool_frames(s, "ur5e.urdf", tools::kCouplingToolId, {0.3, -1.9, 1.6, -1.3, -1.57, 0.2},
              [](auto& f, double p) {
                const double q2[6] = {0.3 + 0.2 * std::sin(p), -1.8, 1.5, -1.3, -1.57, 0.2};
                for (int k = 0; k < 6; ++k) f.tool_state[tools::kCouplingStateQ2_urad + k] = micro(q2[k]);
                f.tool_state[tools::kCouplingStateP2_um] = micro(0.4);
                f.tool_state[tools::kCouplingStateForce_mN] = micro(1e-2 * std::sin(p));
              });
}

void phantom_contact(benchmark::State& s) {
  namespace ph = tools::phantom;
  tool_frames(s, "phantom10a.urdf", ph::kPhantomContactToolId, {0.3, 0.15, -0.45},
              [](auto& f, double p) {
                f.q_urad[1] = micro(0.15 + 0.05 * std::sin(p));
                f.tool_state[ph::kContactPhi_um] = micro(-0.004 * std::max(0.0, std::sin(p)));
                f.tool_state[ph::kContactLambda_mN] = micro(2e-3 * std::max(0.0, std::sin(p)));
              });
}

void phantom_guidance(benchmark::State& s) {
  namespace ph = tools::phantom;
  tool_frames(s, "phantom10a.urdf", ph::kPhantomGuidanceToolId, {0.0, 0.3, -0.3},
              [](auto& f, double p) {
                f.q_urad[0] = micro(0.2 * std::sin(p));
                f.tool_state[ph::kGuidanceTeacher_um] = micro(0.14 + 0.025 * std::sin(p));
                f.tool_state[ph::kGuidanceTeacher_um + 1] = micro(-0.025 + 0.025 * std::cos(p));
                f.tool_state[ph::kGuidanceTeacher_um + 2] = micro(-0.12);
              });
}

BENCHMARK(torus)->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK(shift)->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK(dumbbell)->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK(coupling)->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK(phantom_contact)->Apply(haptos::viz::bench::sizes_and_modes);
BENCHMARK(phantom_guidance)->Apply(haptos::viz::bench::sizes_and_modes);

}  // namespace
