#include "scenes.hpp"

#include <cmath>
#include <numbers>

#include "haptos/viz/mesh_io.hpp"
#include "haptos/viz/telemetry_scene.hpp"
#include "haptos/viz/tessellate.hpp"
#include "haptos/viz/urdf_robot.hpp"
#include "robot_snapshot.hpp"

namespace haptos::viz::snapshot {
namespace {

const std::filesystem::path kTestData = HAPTOS_VIZ_TEST_DATA;

Shape shape(Geometry g, const Eigen::Vector3d& p_m, Rgba color) {
  Shape s;
  s.geometry = std::move(g);
  s.T_world_shape.translation() = p_m;
  s.material.color = color;
  return s;
}

}  // namespace

Scene primitives_scene() {
  Scene scene;
  scene.shapes.push_back(
      shape(Box{{0.24, 0.16, 0.12}}, {0.0, 0.0, 0.06}, {0.80f, 0.30f, 0.22f, 1.0f}));
  scene.shapes.push_back(
      shape(Cylinder{0.06, 0.32}, {0.36, 0.22, 0.16}, {0.20f, 0.46f, 0.80f, 1.0f}));
  scene.shapes.push_back(shape(Sphere{0.09}, {-0.42, 0.34, 0.09}, {0.30f, 0.68f, 0.32f, 1.0f}));
  Shape capsule = shape(Capsule{0.045, 0.26}, {-0.34, -0.16, 0.12}, {0.58f, 0.40f, 0.78f, 1.0f});
  capsule.T_world_shape.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.shapes.push_back(capsule);

  // A contact point on the box's top with its normal (green) and tangential (orange) forces.
  const Eigen::Vector3d contact_m(0.05, -0.02, 0.12);
  scene.shapes.push_back(shape(Sphere{0.012}, contact_m, {0.12f, 0.12f, 0.14f, 1.0f}));
  scene.shapes.push_back(shape(Arrow{contact_m, contact_m + Eigen::Vector3d(0.0, 0.0, 0.22), 0.006},
                               Eigen::Vector3d::Zero(), {0.20f, 0.70f, 0.30f, 1.0f}));
  scene.shapes.push_back(
      shape(Arrow{contact_m, contact_m + Eigen::Vector3d(0.16, -0.10, 0.0), 0.006},
            Eigen::Vector3d::Zero(), {0.95f, 0.55f, 0.10f, 1.0f}));

  // The test arm's STL palm, as a mesh, standing on the ground.
  Shape palm =
      shape(MeshRef{load_mesh(kTestData / "gripper_palm.stl"), Eigen::Vector3d::Constant(2.0)},
            {0.30, -0.28, 0.0}, {0.85f, 0.70f, 0.25f, 1.0f});
  scene.shapes.push_back(palm);

  // A translucent patch of a torus (the kind of surface a virtual tool constrains the hand to).
  SurfacePatch patch;
  patch.p_m = [](double u, double v) {
    constexpr double R = 0.22;
    constexpr double r = 0.07;
    return Eigen::Vector3d((R + r * std::cos(v)) * std::cos(u) + 0.08,
                           (R + r * std::cos(v)) * std::sin(u) + 0.42, 0.40 + r * std::sin(v));
  };
  patch.u0 = 0.3;
  patch.u1 = 0.3 + 1.5 * std::numbers::pi;
  patch.v0 = 0.0;
  patch.v1 = 2.0 * std::numbers::pi;
  patch.nu = 72;
  patch.nv = 24;
  Shape torus = shape(MeshRef{std::make_shared<const TriangleMesh>(surface_mesh(patch))},
                      Eigen::Vector3d::Zero(), {0.80f, 0.84f, 0.92f, 0.55f});
  torus.material.specular = 0.6f;
  scene.shapes.push_back(torus);

  // A trail: a rising spiral around the sphere.
  LineStrip trail;
  constexpr int kTrailPoints = 120;
  for (int i = 0; i < kTrailPoints; ++i) {
    const double t = 4.0 * std::numbers::pi * i / (kTrailPoints - 1);
    trail.points_world_m.emplace_back(-0.42 + 0.15 * std::cos(t), 0.34 + 0.15 * std::sin(t),
                                      0.02 + 0.02 * t);
  }
  trail.color = {0.85f, 0.12f, 0.15f, 1.0f};
  trail.width_px = 2.5f;
  scene.lines.push_back(trail);

  Label title;
  title.text = "primitives — |F| = 2.5 N, θ = 30°";
  title.size_px = 19.0f;
  title.p_screen_px = {12.0, 12.0};
  scene.labels.push_back(title);
  Label point;
  point.text = "contact";
  point.anchor = LabelAnchor::kWorld;
  point.p_world_m = contact_m;
  point.size_px = 14.0f;
  scene.labels.push_back(point);

  scene.camera.position_m = {1.05, -1.15, 0.85};
  scene.camera.target_m = {0.0, 0.02, 0.14};
  scene.camera.fov_y_deg = 40.0;
  place_ground(scene);
  return scene;
}

Scene robot_scene_at(const std::filesystem::path& urdf, const std::vector<double>& q,
                     const std::string& title) {
  const RobotModel model = load_urdf(urdf);
  cli::ViewOptions view;
  view.width_px = kWidth_px;
  view.height_px = kHeight_px;
  view.title = title;
  return cli::robot_snapshot_scene(model, q, view);
}

namespace {

constexpr double kUradPerRad = 1e6;
constexpr std::uint64_t kFrameTime_ns = 2'500'000'000;  // 2.5 s after the recording's start
constexpr std::uint8_t kStateActive = 3;                 // safety::SafetyState::kActive
constexpr std::uint16_t kGravityTool = 2;
constexpr std::uint16_t kWallTool = 3;

wire::TelemetryFrame frame_at(const std::vector<double>& q_rad, std::uint16_t tool,
                              const Eigen::Vector3d& force_N) {
  wire::TelemetryFrame f;
  f.seq = 2500;
  f.t_ns = kFrameTime_ns;
  f.cycle = 2500;
  f.tool_id = tool;
  f.safety_state = kStateActive;
  f.ft_status = wire::FtStatus::kOk;
  f.n_joints = static_cast<std::uint8_t>(q_rad.size());
  for (std::size_t k = 0; k < q_rad.size(); ++k) {
    f.q_urad[k] = static_cast<std::int32_t>(std::lround(q_rad[k] * kUradPerRad));
  }
  for (int a = 0; a < 3; ++a) {
    f.force_sensor_mN[a] = static_cast<std::int32_t>(std::lround(force_N[a] * 1000.0));
  }
  return f;
}

const std::vector<double> kWallPose_rad = {0.3, 0.9, 2.6, 0.0, 0.6, 0.0};
constexpr double kWallPenetration_m = 0.012;

Scene telemetry_scene_of(const std::filesystem::path& models_dir,
                         const wire::TelemetryFrame& frame, const WallGeometry& wall) {
  TelemetrySceneModel model{load_urdf(models_dir / "puma560.urdf"), wall};
  FrameView view;
  view.width_px = kWidth_px;
  view.height_px = kHeight_px;
  return telemetry_scene(model, frame, TelemetryContext{0, ""}, view);
}

}  // namespace

wire::TelemetryFrame puma_telemetry_frame() {
  return frame_at({0.0, std::numbers::pi / 4, std::numbers::pi, 0.0, std::numbers::pi / 4, 0.0},
                  kGravityTool, {8.0, -4.0, -15.0});
}

wire::TelemetryFrame wall_telemetry_frame() {
  wire::TelemetryFrame f = frame_at(kWallPose_rad, kWallTool, {0.0, 0.0, -24.0});
  f.tool_state[kWallPenetrationWord_um] = 12'000;
  f.tool_state[kWallForceWord_mN] = 24'000;
  f.tool_state[kWallContactWord] = 1;
  return f;
}

Scene telemetry_puma_scene(const std::filesystem::path& models_dir) {
  return telemetry_scene_of(models_dir, puma_telemetry_frame(), WallGeometry{});
}

// The floor plane 12 mm above the handle, so the handle is in contact as the frame says.
Scene telemetry_wall_scene(const std::filesystem::path& models_dir) {
  const RobotModel robot = load_urdf(models_dir / "puma560.urdf");
  const wire::TelemetryFrame frame = wall_telemetry_frame();
  WallGeometry wall;
  wall.plane.offset_m =
      handle_pose(robot, telemetry_joint_angles(robot, frame)).translation().z() +
      kWallPenetration_m;
  return telemetry_scene_of(models_dir, frame, wall);
}

Renderer& renderer() {
  static Renderer r;
  return r;
}

}  // namespace haptos::viz::snapshot
