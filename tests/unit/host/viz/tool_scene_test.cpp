// The tools' scene builders (host/viz tool_scene.hpp), without OpenGL: the geometry they place
// agrees with the tool's words and parameters — on the torus, on the shift pattern, on the
// dumbbell's plane, on the PHANToM's object — and the parameter, trail and tool helpers work.
// Tolerances: 1e-9 m for closed-form placements (double rounding), else as stated.
#include <gtest/gtest.h>

#include <cmath>

#include "haptos/runtime/servo.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/phantom/stroke_path.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"
#include "haptos/viz/telemetry_names.hpp"
#include "haptos/viz/text.hpp"
#include "haptos/viz/telemetry_scene.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "overlay.hpp"

namespace haptos::viz {
namespace {

const std::filesystem::path kModels = HAPTOS_MODELS_DIR;
constexpr double kExact_m = 1e-9;
constexpr double kMm = 1e-3;

wire::TelemetryFrame frame_on(std::uint16_t tool, std::size_t n_joints, std::uint64_t t_ns = 0) {
  wire::TelemetryFrame f;
  f.tool_id = tool;
  f.n_joints = static_cast<std::uint8_t>(n_joints);
  f.safety_state = 3;  // ACTIVE
  f.t_ns = t_ns;
  return f;
}

Scene scene_of(const TelemetrySceneModel& model, const wire::TelemetryFrame& f,
               const TelemetryContext& context = {}) {
  return telemetry_scene(model, f, context, FrameView{});
}

const Shape& named(const Scene& s, const std::string& name) {
  for (const Shape& shape : s.shapes) {
    if (shape.name == name) return shape;
  }
  throw std::runtime_error("no shape " + name);
}

int count_named(const Scene& s, const std::string& name) {
  int n = 0;
  for (const Shape& shape : s.shapes) n += shape.name == name;
  return n;
}

// Distance of p from the default torus's tube surface (0 on it).
double off_torus_m(const Eigen::Vector3d& p) {
  namespace tt = tools::torus;
  const Eigen::Vector3d C = Eigen::Vector3d(tt::kTorusCentreDefaultX_mm, tt::kTorusCentreDefaultY_mm,
                                            tt::kTorusCentreDefaultZ_mm) * kMm;
  const double rho = std::hypot(p.x() - C.x(), p.z() - C.z());
  return std::hypot(rho - tt::kTorusL1Default_mm * kMm, p.y() - C.y()) - tt::kTorusL2Default_mm * kMm;
}

TEST(TorusScene, ClosestPointArmAndForcesFollowTheWords) {
  namespace tt = tools::torus;
  const TelemetrySceneModel model{load_urdf(kModels / "puma560.urdf"), {}};
  wire::TelemetryFrame f = frame_on(tt::kTorusToolId, 6);
  f.q_urad = {550'000, 0, -100'000, -500'000, -1'150'000, 0};
  f.tool_state[tt::kTorusStateTheta1_urad] = 300'000;
  f.tool_state[tt::kTorusStateTheta2_urad] = -400'000;
  f.tool_state[tt::kTorusStateForceNormal_mN] = -8'000;
  const Scene s = scene_of(model, f);
  const Eigen::Vector3d E = named(s, "tool:closest_point").T_world_shape.translation();
  EXPECT_NEAR(off_torus_m(E), 0.0, kExact_m);
  const auto& link2 = std::get<Capsule>(named(s, "tool:torus_link2").geometry);
  EXPECT_NEAR(link2.length_m, tt::kTorusL2Default_mm * kMm, kExact_m);
  const auto& link1 = std::get<Capsule>(named(s, "tool:torus_link1").geometry);
  EXPECT_NEAR(link1.length_m, tt::kTorusL1Default_mm * kMm, kExact_m);
  // 8 N into the tube: 8 cm along −n.
  const auto& fn = std::get<Arrow>(named(s, "tool:force_normal").geometry);
  EXPECT_NEAR((fn.tip_m - fn.tail_m).norm(), 8.0 * kToolForce_m_per_N, kExact_m);
  const Eigen::Vector3d A = named(s, "tool:torus_joint2").T_world_shape.translation();
  EXPECT_NEAR((fn.tip_m - fn.tail_m).normalized().dot((E - A).normalized()), -1.0, 1e-12);
  EXPECT_NE(telemetry_overlay_text(model, f, {}).find("torus: θ₁ = 17.2°"), std::string::npos);
}

TEST(ShiftScene, RegionOnTheTorusGearPointHighlighted) {
  namespace st = tools::shift;
  namespace tw = twins::shift;
  const TelemetrySceneModel model{load_urdf(kModels / "puma560.urdf"), {}};
  wire::TelemetryFrame f = frame_on(st::kShiftToolId, 6);
  f.q_urad = {550'000, 0, -100'000, -500'000, -1'150'000, 0};
  f.tool_state[st::kShiftStateGear] = 2;
  const Scene s = scene_of(model, f);
  const auto& region = std::get<MeshRef>(named(s, "tool:shift_region").geometry);
  ASSERT_GT(region.mesh->triangles.size(), 100U);
  // Every vertex lifted 1.5 mm off the tube (shift_scene.cpp kRegionLift_m), within float rounding.
  for (const Eigen::Vector3f& v : region.mesh->positions_m) {
    ASSERT_NEAR(off_torus_m(v.cast<double>()), 0.0015, 1e-6);
  }
  EXPECT_EQ(count_named(s, "tool:gear_engaged"), 1);
  EXPECT_EQ(count_named(s, "tool:gear"), 3);
  // The engaged marker at gear 2's point of the wide preset (left gate, down): x < 0, below θ2 = 0
  // means +y in the base (E_y = C_y − L2 sθ2).
  const Eigen::Vector3d g = named(s, "tool:gear_engaged").T_world_shape.translation();
  EXPECT_LT(g.x(), tools::torus::kTorusCentreDefaultX_mm * kMm);
  EXPECT_GT(g.y(), tools::torus::kTorusCentreDefaultY_mm * kMm);
  EXPECT_NE(telemetry_overlay_text(model, f, {}).find("shift: gear 2"), std::string::npos);
}

TEST(DumbbellScene, WheelsAtTheAxleEndsContactOnThePlane) {
  namespace db = tools::dumbbell;
  const TelemetrySceneModel model{load_urdf(kModels / "puma560.urdf"), {}};
  wire::TelemetryFrame f = frame_on(db::kDumbbellToolId, 6);
  f.tool_state[db::kWordHandle_um + 0] = 500'000;
  f.tool_state[db::kWordHandle_um + 2] = 320'000;
  f.tool_state[db::kWordEuler_urad + 0] = 300'000;  // α: the axle yawed 0.3 rad
  f.tool_state[db::kWordContact + 1] = 1;
  const Scene s = scene_of(model, f);
  const double L = db::kShaftLengthDefault_mm * kMm;
  const Eigen::Vector3d p(0.5, 0.0, 0.32), x_D(std::cos(0.3), std::sin(0.3), 0.0);
  EXPECT_NEAR((named(s, "tool:dumbbell_wheel1").T_world_shape.translation() - (p + 0.5 * L * x_D)).norm(),
              0.0, kExact_m);
  EXPECT_NEAR((named(s, "tool:dumbbell_wheel2").T_world_shape.translation() - (p - 0.5 * L * x_D)).norm(),
              0.0, kExact_m);
  EXPECT_EQ(count_named(s, "tool:contact1"), 0);
  const Eigen::Vector3d c2 = named(s, "tool:contact2").T_world_shape.translation();
  EXPECT_NEAR(c2.z(), db::kSurfaceZDefault_mm * kMm, kExact_m);
  // The rim's lowest point of a horizontal axle: right under the wheel's centre.
  EXPECT_NEAR(std::hypot(c2.x() - (p - 0.5 * L * x_D).x(), c2.y() - (p - 0.5 * L * x_D).y()), 0.0,
              kExact_m);
}

TEST(CouplingScene, VirtualArmBesideTheRealOneRedAndGreenHeads) {
  const TelemetrySceneModel model{load_urdf(kModels / "ur5e.urdf"), {}};
  wire::TelemetryFrame f = frame_on(tools::kCouplingToolId, 6);
  const Scene s = scene_of(model, f);
  int real = 0, virt = 0;
  for (const Shape& shape : s.shapes) {
    if (shape.name.rfind("virtual:", 0) == 0) {
      ++virt;
    } else if (shape.name.rfind(model.robot.name + "/", 0) == 0) {
      ++real;
    }
  }
  EXPECT_GT(real, 0);
  EXPECT_EQ(real, virt);
  const std::string head = model.robot.name + "/wrist_3_link";
  EXPECT_GT(named(s, head).material.color.g, 0.6f);
  EXPECT_GT(named(s, "virtual:" + head).material.color.r, 0.8f);
  // At equal angles the two heads differ by the side-by-side spacing along y only.
  const Eigen::Vector3d d = named(s, "virtual:" + head).T_world_shape.translation() -
                            named(s, head).T_world_shape.translation();
  EXPECT_NEAR(d.x(), 0.0, kExact_m);
  EXPECT_NEAR(d.z(), 0.0, kExact_m);
  EXPECT_GT(d.y(), 1.0);
}

TEST(PhantomScene, ObjectDentedByTheTipsDepth) {
  namespace ph = tools::phantom;
  const TelemetrySceneModel model{load_urdf(kModels / "phantom10a.urdf"), {}};
  wire::TelemetryFrame f = frame_on(ph::kPhantomContactToolId, 3);
  f.tool_state[ph::kContactPhi_um] = -5'000;
  const Scene s = scene_of(model, f);
  const auto& mesh = std::get<MeshRef>(named(s, "tool:object").geometry);
  const double plane_z = ph::kSeedY0Default_um * 1e-6 - ph::kL2_m;
  float lowest = 1e9f;
  for (const Eigen::Vector3f& v : mesh.mesh->positions_m) lowest = std::min(lowest, v.z());
  // The grid has a vertex at the dent's centre (an even number of steps): exactly 5 mm deep.
  EXPECT_NEAR(lowest, plane_z - 0.005, 1e-6);
}

// Guidance modes 3 and 4 draw on the plane of 003 §6.1 (z = y0 − l2): the plane dented by the
// tip's depth −φ, λ at the tip; mode 4 the stroke (its first point the stroke's P0, in the base
// about the circle's centre) instead of the circle. Modes 0-2 are in the air: no plane.
TEST(PhantomScene, GuidancePlaneAndStrokeInTheirModes) {
  namespace ph = tools::phantom;
  TelemetrySceneModel model{load_urdf(kModels / "phantom10a.urdf"), {}};
  wire::TelemetryFrame f = frame_on(ph::kPhantomGuidanceToolId, 3);
  f.tool_state[ph::kGuidancePhi_um] = -1'500;
  f.tool_state[ph::kGuidanceLambda_mN] = 1'500;
  f.tool_state[ph::kGuidanceLambdaTarget_mN] = 1'000;
  EXPECT_EQ(count_named(scene_of(model, f), "tool:object"), 0);
  const double plane_z = ph::kCircleY0_m - ph::kL2_m;
  const double centre_x = ph::circle_centre_m()[0].to_double();
  const double centre_y = ph::circle_centre_m()[1].to_double();
  for (const std::int32_t mode : {ph::kGuidanceModePlaneCircle, ph::kGuidanceModeStroke}) {
    model.params.by_tool[ph::kPhantomGuidanceToolId][ph::kParamMode] = mode;
    const Scene s = scene_of(model, f);
    const auto& mesh = std::get<MeshRef>(named(s, "tool:object").geometry);
    float lowest = 1e9f, highest = -1e9f;
    for (const Eigen::Vector3f& v : mesh.mesh->positions_m) {
      lowest = std::min(lowest, v.z());
      highest = std::max(highest, v.z());
    }
    // float vertices: 1e-6 m; the dent's centre is a grid vertex, the rim is flat to exp(−52).
    EXPECT_NEAR(highest, plane_z, 1e-6) << mode;
    EXPECT_NEAR(lowest, plane_z - 0.0015, 1e-6) << mode;
    EXPECT_EQ(count_named(s, "tool:normal_force"), 1) << mode;
    const bool stroke = mode == ph::kGuidanceModeStroke;
    bool labelled = false;
    for (const Label& l : s.labels) labelled |= l.text == (stroke ? "teacher's stroke" : "teacher's circle");
    EXPECT_TRUE(labelled) << mode;
    if (stroke) {
      bool from_p0 = false;  // the stroke polyline starts at P0 (fixed point: 1e-6 m)
      for (const LineStrip& line : s.lines) {
        const Eigen::Vector3d& p = line.points_world_m.front();
        from_p0 |= std::abs(p.x() - centre_x - ph::kStrokeP_m[0][0]) < 1e-6 &&
                   std::abs(p.y() - centre_y - ph::kStrokeP_m[0][1]) < 1e-6 &&
                   std::abs(p.z() - plane_z) < 1e-6;
      }
      EXPECT_TRUE(from_p0);
    }
  }
}

TEST(ToolParams, DefaultsFromTheTablesEventsOfTheMainTool) {
  namespace tt = tools::torus;
  ToolParams p = tool_param_defaults();
  EXPECT_EQ(p.value(tt::kTorusToolId, tt::kParamTorusL1_mm), tt::kTorusL1Default_mm);
  wire::EventFrame e;
  e.code = static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamSet);
  e.n_values = 2;
  e.values[0] = tt::kParamTorusL1_mm;
  e.values[1] = 250;
  wire::EventFrame unknown = e;
  unknown.values[0] = 999;
  EXPECT_EQ(apply_tool_param_events(p, tt::kTorusToolId, {e, unknown}), 1);
  EXPECT_EQ(p.value(tt::kTorusToolId, tt::kParamTorusL1_mm), 250);
  EXPECT_EQ(p.value(77, 1, -5), -5);
  EXPECT_EQ(main_tool_id({1, 1, 2, 2, 2, 5, 5, 1}), 5);
  EXPECT_EQ(main_tool_id({1, 2, 2}), 2);
  EXPECT_EQ(main_tool_id({}), 0);
  EXPECT_EQ(tool_name(tt::kTorusToolId), "torus");
  EXPECT_EQ(tool_robot_name(tools::kCouplingToolId), "ur5e");
}

TEST(Trail, WindowThinnedRunStart) {
  constexpr std::uint64_t kPeriod_ns = 1'000'000;  // 1 kHz, 10 s
  std::vector<wire::TelemetryFrame> frames;
  for (int i = 0; i < 10'000; ++i) {
    frames.push_back(frame_on(i < 3'000 ? kGravityToolId : 6, 6, i * kPeriod_ns));
    if (i < 3'500) frames.back().safety_state = 1;  // IDLE until 3.5 s
  }
  TelemetryContext c;
  set_trail(c, frames, 9'000);
  ASSERT_FALSE(c.trail.empty());
  EXPECT_LE(c.trail.size(), kTrailMaxFrames);
  EXPECT_GE(c.trail.front().t_ns, frames[9'000].t_ns - static_cast<std::uint64_t>(kTrailWindow_s * 1e9));
  EXPECT_LT(c.trail.back().t_ns, frames[9'000].t_ns);
  ASSERT_TRUE(c.run_start.has_value());
  EXPECT_EQ(c.run_start->t_ns, 3'500 * kPeriod_ns);
  set_trail(c, frames, 0);
  EXPECT_TRUE(c.trail.empty());
  EXPECT_FALSE(c.run_start.has_value());
}

// Every tool's overlay fits a 640 × 480 picture (the dumbbell's line once ran off its right edge):
// every word at −19.999 in its unit (mm, N, rad/s, ° after scaling: two integer digits and a sign,
// wider than the goldens' states) still leaves the panel, laid out in DejaVu Sans at the
// overlay's size, inside the picture with its margin on both sides.
TEST(ToolOverlay, FitsA640PixelPictureForEveryTool) {
  constexpr std::int32_t kWide = -19'999;
  const TelemetrySceneModel puma{load_urdf(kModels / "puma560.urdf"), {}};
  const TelemetrySceneModel ur5e{load_urdf(kModels / "ur5e.urdf"), {}};
  const TelemetrySceneModel phantom{load_urdf(kModels / "phantom10a.urdf"), {}};
  GlyphAtlas atlas(kDejaVuSansPath);
  const FrameView view;
  for (std::uint16_t tool = 4; tool <= 10; ++tool) {
    const TelemetrySceneModel& model = tool == tools::kCouplingToolId ? ur5e
                                       : tool >= 8                    ? phantom
                                                                      : puma;
    wire::TelemetryFrame f = frame_on(tool, model.robot.actuated.size());
    f.tool_state.fill(kWide);
    f.tool_state[tools::shift::kShiftStateGear] = 3;  // a gear, where the shift line is longest
    const Scene s = scene_of(model, f);
    const Label& overlay = s.labels.back();
    ASSERT_EQ(overlay.anchor, LabelAnchor::kScreen) << tool;
    const TextLayout layout = atlas.layout(overlay.text, overlay.size_px);
    const double right_px = overlay.p_screen_px.x() + layout.width_px +
                            std::round(kLabelPaddingPerEm * overlay.size_px);
    EXPECT_LE(right_px, view.width_px - overlay.p_screen_px.x()) << tool << ": " << overlay.text;
  }
}

}  // namespace
}  // namespace haptos::viz
