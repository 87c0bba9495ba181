// Telemetry state → scene (host/viz telemetry_scene.hpp, wall_scene.hpp, telemetry_names.hpp):
// the robot at the streamed angles, the force arrow at the handle, the wall for tool 3, and an
// overlay that names what the codes mean. No OpenGL: the renders are in tests/snapshot.
#include <gtest/gtest.h>

#include <numbers>

#include "haptos/viz/error.hpp"
#include "haptos/viz/telemetry_names.hpp"
#include "haptos/viz/telemetry_scene.hpp"

namespace haptos::viz {
namespace {

const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
// Joint angles travel in µrad; a round trip through them is exact to half a µrad.
constexpr double kAngleTol_rad = 0.5e-6;
constexpr double kLengthTol_m = 1e-9;

wire::TelemetryFrame frame(std::uint16_t tool) {
  wire::TelemetryFrame f;
  f.t_ns = 3'250'000'000;
  f.n_joints = 6;
  f.tool_id = tool;
  f.safety_state = 3;
  f.ft_status = wire::FtStatus::kOk;
  const double q[] = {0.1, 0.7, 2.9, -0.2, 0.5, 0.3};
  for (int k = 0; k < 6; ++k) f.q_urad[k] = static_cast<std::int32_t>(q[k] * 1e6);
  f.force_sensor_mN = {3'000, 0, -4'000};  // |F| = 5 N
  return f;
}

const Shape* find(const Scene& s, const std::string& name) {
  for (const Shape& shape : s.shapes)
    if (shape.name == name) return &shape;
  return nullptr;
}

TelemetrySceneModel puma() { return {load_urdf(kModels / "puma560.urdf"), {}}; }

TEST(TelemetryScene, RobotAtTheStreamedAnglesAndArrowEndingAtTheHandle) {
  const TelemetrySceneModel model = puma();
  const wire::TelemetryFrame f = frame(2);
  const std::vector<double> q = telemetry_joint_angles(model.robot, f);
  EXPECT_NEAR(q[2], 2.9, kAngleTol_rad);
  const Scene scene = telemetry_scene(model, f, {}, {});
  const Eigen::Isometry3d T_handle = handle_pose(model.robot, q);
  const Shape* arrow = find(scene, "force");
  ASSERT_NE(arrow, nullptr);
  const Arrow& a = std::get<Arrow>(arrow->geometry);
  EXPECT_NEAR((a.tip_m - T_handle.translation()).norm(), 0.0, kLengthTol_m);
  EXPECT_NEAR((a.tip_m - a.tail_m).norm(), 5.0 * kForceArrow_m_per_N, kLengthTol_m);
  // Its direction is the sensor force rotated into the world by the handle's orientation.
  const Eigen::Vector3d f_world = T_handle.linear() * Eigen::Vector3d(3.0, 0.0, -4.0);
  EXPECT_NEAR((a.tip_m - a.tail_m).normalized().dot(f_world.normalized()), 1.0, 1e-12);
  EXPECT_EQ(find(scene, "tool:wall"), nullptr);  // not the wall tool
  EXPECT_NE(find(scene, "puma560/link3"), nullptr);
}

TEST(TelemetryScene, NoArrowWithoutSensorOrBelowNoise) {
  wire::TelemetryFrame f = frame(2);
  f.ft_status = wire::FtStatus::kAbsent;
  EXPECT_EQ(find(telemetry_scene(puma(), f, {}, {}), "force"), nullptr);
  f.ft_status = wire::FtStatus::kOk;
  f.force_sensor_mN = {100, 100, 0};  // 0.14 N < kForceArrowMin_N
  EXPECT_EQ(find(telemetry_scene(puma(), f, {}, {}), "force"), nullptr);
}

TEST(TelemetryScene, WallToolDrawsItsPlaneAtTheOffset) {
  TelemetrySceneModel model = puma();
  model.wall.plane.offset_m = 0.55;
  const Scene scene = telemetry_scene(model, frame(3), {}, {});
  const Shape* wall = find(scene, "tool:wall");
  ASSERT_NE(wall, nullptr);
  // The slab's top face lies on the plane z = d.
  const Box& box = std::get<Box>(wall->geometry);
  EXPECT_NEAR(wall->T_world_shape.translation().z() + 0.5 * box.size_m.z(), 0.55, kLengthTol_m);
}

TEST(TelemetryScene, OverlayNamesTimeToolStateFaultAndForce) {
  wire::TelemetryFrame f = frame(3);
  f.safety_state = 4;
  f.last_fault_code = 6;
  f.tool_state[kWallContactWord] = 1;
  f.tool_state[kWallPenetrationWord_um] = 2'500;
  f.tool_state[kWallForceWord_mN] = 5'000;
  const std::string text = telemetry_overlay_text(puma(), f, {250'000'000, "Fz 140 N > 130 N"});
  for (const char* part : {"PUMA 560", "t = 3.000 s", "tool: wall", "safety: FAULT",
                           "last fault: F/T force overload (Fz 140 N > 130 N)", "|F| = 5.0 N",
                           "2.5 mm in, 5.0 N"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part << " not in: " << text;
  }
  // An event text that only repeats the code's name is not printed twice.
  const std::string same = telemetry_overlay_text(puma(), f, {0, "F/T force overload"});
  EXPECT_EQ(same.find("(F/T force overload)"), std::string::npos) << same;
}

TEST(TelemetryScene, WrongJointCountIsAClearError) {
  wire::TelemetryFrame f = frame(2);
  f.n_joints = 3;
  try {
    (void)telemetry_scene(puma(), f, {}, {});
    FAIL() << "no error";
  } catch (const VizError& e) {
    EXPECT_NE(std::string(e.what()).find("has 3 joints"), std::string::npos) << e.what();
  }
}

TEST(TelemetryNames, UnknownCodesAreNamedNotFatal) {
  EXPECT_EQ(safety_state_name(5), "SAFE STOP");
  EXPECT_EQ(safety_state_name(42), "state 42");
  EXPECT_EQ(fault_code_name(17), "emergency stop");
  EXPECT_EQ(fault_code_name(999), "fault 999");
  EXPECT_EQ(tool_name(1), "idle");
  EXPECT_EQ(tool_name(9), "phantom-contact");
  EXPECT_EQ(tool_name(99), "tool 99");
  EXPECT_EQ(robot_kind_for_joints(3), RobotKind::kPhantom10a);
  EXPECT_FALSE(robot_kind_for_joints(4).has_value());
}

TEST(WallScene, ParsesPlaneAndBoxAndNamesBadInput) {
  const WallGeometry p = parse_wall("plane:0,0,2,0.3");
  EXPECT_FALSE(p.is_box);
  EXPECT_NEAR(p.plane.normal.z(), 1.0, 1e-15);
  EXPECT_NEAR(p.plane.offset_m, 0.3, 1e-15);
  const WallGeometry b = parse_wall("box:0.6,0,0.5,0.1,0.2,0.05");
  EXPECT_TRUE(b.is_box);
  EXPECT_NEAR(b.box.half_m.y(), 0.2, 1e-15);
  for (const char* bad : {"wedge:1", "plane:0,0,0,1", "plane:1,2", "box:0,0,0,1,1,0", "plane:a,0,1,0"}) {
    EXPECT_THROW(parse_wall(bad), std::invalid_argument) << bad;
  }
}

TEST(WallScene, ParameterEventsSetTheGeometry) {
  auto set = [](std::int32_t id, std::int32_t v) {
    wire::EventFrame e;
    e.code = 202;  // runtime kParamSet
    e.n_values = 2;
    e.values = {id, v, 0, 0};
    return e;
  };
  WallGeometry wall;
  const int applied = apply_wall_param_events(
      wall, {set(4, 2000), set(6, 0), set(7, 1000), set(8, 0), set(9, 1030), set(10, 1)});
  EXPECT_EQ(applied, 5);  // stiffness (4) is not geometry
  EXPECT_NEAR(wall.plane.normal.y(), 1.0, 1e-15);
  EXPECT_NEAR(wall.plane.offset_m, 1.03, 1e-12);
  EXPECT_TRUE(wall.is_box);
}

}  // namespace
}  // namespace haptos::viz
