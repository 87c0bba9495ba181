#include "robot_snapshot.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "haptos/viz/error.hpp"
#include "haptos/viz/renderer.hpp"
#include "haptos/viz/robot_scene.hpp"
#include "telemetry_run.hpp"

namespace haptos::viz::cli {
namespace {

constexpr int kExitFailure = 1;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

float label_em_px(double per_height, int height_px) {
  return static_cast<float>(std::max(kMinLabelEm_px, per_height * height_px));
}

// "PUMA 560   q = (0.0°, −90.0°, 30.0 mm)": revolute angles in degrees, prismatic in mm.
std::string caption(const RobotModel& model, const std::vector<double>& q) {
  constexpr double kMmPerM = 1000.0;
  std::string s = model.name + "   q = (";
  for (std::size_t k = 0; k < model.actuated.size(); ++k) {
    const RobotJoint& j = model.joints[static_cast<std::size_t>(model.actuated[k])];
    const bool prismatic = j.type == JointType::kPrismatic;
    char number[32];
    std::snprintf(number, sizeof number, "%.1f", prismatic ? q[k] * kMmPerM : q[k] * kRadToDeg);
    if (k > 0) s += ", ";
    s += number;
    s += prismatic ? " mm" : "°";
  }
  return s + ")";
}

struct Job {
  const Options& options;
  std::ostream& err;

  Scene operator()(const ReplaySource&) const { throw VizError("not a robot source"); }
  Scene operator()(const LiveSource&) const { throw VizError("not a robot source"); }
  Scene operator()(const RobotSource& source) const {
    const RobotModel model = load_urdf(source.urdf);
    for (const std::string& w : model.warnings) err << "haptos-viz: warning: " << w << "\n";
    const std::vector<double> q =
        source.q.empty() ? std::vector<double>(model.actuated.size(), 0.0) : source.q;
    return robot_snapshot_scene(model, q, options.view);
  }
};

void write(const Output& output, const Image& image) {
  write_png(std::get<PngOutput>(output).path, image);
}

}  // namespace

Scene robot_snapshot_scene(const RobotModel& model, const std::vector<double>& q,
                           const ViewOptions& view) {
  Scene scene;
  add_robot(scene, model, q);
  place_ground(scene);
  const double aspect = static_cast<double>(view.width_px) / view.height_px;
  if (view.camera) {
    scene.camera =
        look_at_camera(view.camera->position_m, view.camera->target_m, view.camera->fov_y_deg);
  } else {
    scene.camera = robot_camera(scene, view.preset, aspect);
  }
  const double margin_px = kLabelMarginPerHeight * view.height_px;
  if (!view.title.empty()) {
    Label title;
    title.text = view.title;
    title.size_px = label_em_px(kTitleEmPerHeight, view.height_px);
    title.p_screen_px = {margin_px, margin_px};
    scene.labels.push_back(title);
  }
  Label info;
  info.text = caption(model, q);
  info.size_px = label_em_px(kCaptionEmPerHeight, view.height_px);
  info.p_screen_px = {margin_px, view.height_px - margin_px - 1.2 * info.size_px};
  info.color = {0.20f, 0.22f, 0.25f, 1.0f};
  info.background.a = 0.0f;
  scene.labels.push_back(info);
  return scene;
}

int run(const Options& options, std::ostream& err) {
  if (!std::holds_alternative<RobotSource>(options.source)) return run_telemetry(options, err);
  try {
    const Scene scene = std::visit(Job{options, err}, options.source);
    RendererOptions renderer_options;
    renderer_options.supersample = options.view.supersample;
    renderer_options.multisample = options.view.multisample;
    renderer_options.fxaa = options.view.fxaa;
    Renderer renderer(renderer_options);
    const Image image = renderer.render(scene, options.view.width_px, options.view.height_px);
    write(options.output, image);
  } catch (const std::exception& e) {
    err << "haptos-viz: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}

}  // namespace haptos::viz::cli
