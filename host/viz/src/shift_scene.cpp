// The shift tool's scene (tool 5; seed 000 §4.3, §7.3, Fig. 4.4, 7.26-7.29): the torus of the
// torus tool (its default geometry, shift_tool.hpp) with the H pattern drawn on its surface — the
// allowed region filled, its walls (the Lamé curves O, U, D where they bound the region, corners
// with n = lame_n), the four gear points with the engaged one highlighted — the knob's trail over
// the last seconds, and the torus controller's normal force. The pattern's geometry comes from the
// shift tool's double twin (sim/twins/shift: pattern_preset, pattern_curves, gear_point,
// pattern_inside), mapped onto the torus by the tool's coordinates x = ρ1 θ1, y = L2 θ2,
// ρ1 = L1 + L2 (the pattern centred at θ = 0).
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <string>

#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"
#include "haptos/viz/tool_scene.hpp"
#include "tool_draw.hpp"
#include "torus_geometry.hpp"

namespace haptos::viz {
namespace {

namespace st = tools::shift;
namespace tw = twins::shift;

constexpr double kMPerUm = 1e-6;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// The pattern floats this far above the (translucent) torus so it is never z-fighting it; the
// engaged gear's gate a little above the region.
constexpr double kRegionLift_m = 0.0015;
constexpr double kGateLift_m = 0.002;
constexpr double kWallLift_m = 0.0025;
constexpr double kTrailLift_m = 0.004;
// The region is filled on a grid of this pitch; its walls are drawn exactly on top.
constexpr double kRegionCell_m = 0.002;
constexpr double kRegionMargin_m = 0.004;
constexpr int kCurveSamples = 720;
constexpr float kWallWidth_px = 2.5f;
constexpr float kTrailWidth_px = 3.0f;
constexpr double kGearRadius_m = 0.006;
constexpr double kGearEngagedRadius_m = 0.010;
constexpr Rgba kRegionColor{0.97f, 0.93f, 0.78f, 1.0f};
constexpr Rgba kGearIdle{0.55f, 0.55f, 0.58f, 1.0f};
constexpr Rgba kGearEngaged{0.95f, 0.55f, 0.05f, 1.0f};
constexpr Rgba kGateEngaged{1.0f, 0.72f, 0.38f, 1.0f};  // the engaged gate, lighter than its point
constexpr int kGears = 4;
constexpr double kViewMargin_m = 0.08;
const Eigen::Vector3d kShiftViewFrom(0.7, -0.9, 1.6);

struct PatternDrawing {
  std::shared_ptr<const TriangleMesh> region;
  std::array<std::shared_ptr<const TriangleMesh>, kGears> gates;  // gear k's gate at [k − 1]
  std::vector<std::vector<Eigen::Vector3d>> walls;  // polylines on the region's boundary
};

tw::PatternGeometry shift_geometry(const ToolParams& p) {
  const auto preset = static_cast<tw::PatternPreset>(
      p.value(st::kShiftToolId, st::kParamPreset, static_cast<std::int32_t>(st::PatternPreset::kWide)));
  return tw::pattern_preset(preset, p.value(st::kShiftToolId, st::kParamLameExponent,
                                            st::kLameExponentDefault));
}

tw::DetentParams shift_detent(const ToolParams& p) {
  tw::DetentParams d;
  d.depth_m = p.value(st::kShiftToolId, st::kParamDetentDepth_um, st::kDetentDepthDefault_um) *
              kMPerUm;
  return d;
}

// A pattern point (x, y) on the torus, lifted along the normal.
Eigen::Vector3d on_torus(const TorusShape& torus, const tw::Vec2& p_m, double lift_m) {
  const double rho1_m = torus.L1_m + torus.L2_m;
  const TorusFramePoint f = torus_frame_point(torus, p_m.x() / rho1_m, p_m.y() / torus.L2_m);
  return f.E_m + lift_m * f.n;
}

double gauge(const tw::LameCurve& c, const tw::Vec2& p_m) {
  const tw::LameProjection pr = tw::lame_project(c, p_m);
  return pr.valid ? pr.rho : 0.0;  // invalid only at the curve's own centre
}

// The gate a pattern point lies in: the gear (1..4) whose gear point shares its quadrant, outside
// the neutral bar |y| ≤ bar half width; 0 in the bar. The numbering is the twin's (gear_point).
int gate_of(const tw::PatternGeometry& g, const tw::Vec2& p_m) {
  if (std::fabs(p_m.y()) <= g.bar_half_width_m) return 0;
  for (int k = 1; k <= kGears; ++k) {
    const tw::Vec2 gear = tw::gear_point(g, tw::DetentParams{}, k);
    if ((gear.x() < 0.0) == (p_m.x() < 0.0) && (gear.y() < 0.0) == (p_m.y() < 0.0)) return k;
  }
  return 0;
}

// A grid cell (x0, y0)–(x0 + cell, y0 + cell) of the pattern as two triangles on the torus,
// lifted along its normal and wound counter-clockwise seen from that side, so that the renderer
// (which lights a face by its winding) lights its outside.
void add_cell(TriangleMesh& mesh, const TorusShape& torus, double x0, double y0, double lift_m) {
  const double rho1_m = torus.L1_m + torus.L2_m;
  std::array<std::uint32_t, 4> v{};
  std::array<Eigen::Vector3d, 4> p;
  const double xs[4] = {x0, x0 + kRegionCell_m, x0 + kRegionCell_m, x0};
  const double ys[4] = {y0, y0, y0 + kRegionCell_m, y0 + kRegionCell_m};
  Eigen::Vector3d n_sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < v.size(); ++k) {
    const TorusFramePoint f = torus_frame_point(torus, xs[k] / rho1_m, ys[k] / torus.L2_m);
    p[k] = f.E_m + lift_m * f.n;
    n_sum += f.n;
    mesh.positions_m.push_back(p[k].cast<float>());
    mesh.normals.push_back(f.n.cast<float>());
    v[k] = static_cast<std::uint32_t>(mesh.positions_m.size() - 1);
  }
  const bool along_n = (p[1] - p[0]).cross(p[2] - p[0]).dot(n_sum) >= 0.0;
  if (along_n) {
    mesh.triangles.push_back({v[0], v[1], v[2]});
    mesh.triangles.push_back({v[0], v[2], v[3]});
  } else {
    mesh.triangles.push_back({v[0], v[2], v[1]});
    mesh.triangles.push_back({v[0], v[3], v[2]});
  }
}

PatternDrawing make_drawing(const TorusShape& torus, const tw::PatternGeometry& g) {
  const tw::PatternCurves curves = tw::pattern_curves(g);
  PatternDrawing d;
  // The region: every grid cell whose centre is allowed; each gate's cells once more on their own.
  auto mesh = std::make_shared<TriangleMesh>();
  std::array<std::shared_ptr<TriangleMesh>, kGears> gates;
  for (auto& gate : gates) gate = std::make_shared<TriangleMesh>();
  const double x_max = curves[tw::kCurveOuter].a_m + kRegionMargin_m;
  const double y_max = curves[tw::kCurveOuter].b_m + kRegionMargin_m;
  const int nx = static_cast<int>(std::ceil(2.0 * x_max / kRegionCell_m));
  const int ny = static_cast<int>(std::ceil(2.0 * y_max / kRegionCell_m));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const double x0 = -x_max + i * kRegionCell_m, y0 = -y_max + j * kRegionCell_m;
      const tw::Vec2 centre(x0 + 0.5 * kRegionCell_m, y0 + 0.5 * kRegionCell_m);
      if (!tw::pattern_inside(curves, centre)) continue;
      add_cell(*mesh, torus, x0, y0, kRegionLift_m);
      const int gate = gate_of(g, centre);
      if (gate > 0) add_cell(*gates[static_cast<std::size_t>(gate - 1)], torus, x0, y0, kGateLift_m);
    }
  }
  for (std::size_t k = 0; k < gates.size(); ++k) d.gates[k] = std::move(gates[k]);
  d.region = std::move(mesh);
  // The walls: each curve where it bounds the region (O outside the blocks, a block inside O).
  for (std::size_t k = 0; k < tw::kPatternCurves; ++k) {
    std::vector<Eigen::Vector3d> run;
    for (int s = 0; s <= kCurveSamples; ++s) {
      const tw::Vec2 p = tw::lame_point(curves[k], kTwoPi * s / kCurveSamples);
      bool bounds_region = true;
      for (std::size_t other = 0; other < tw::kPatternCurves; ++other) {
        if (other == k) continue;
        const double rho = gauge(curves[other], p);
        bounds_region = bounds_region && (other == tw::kCurveOuter ? rho <= 1.0 : rho >= 1.0);
      }
      if (bounds_region) {
        run.push_back(on_torus(torus, p, kWallLift_m));
      } else if (!run.empty()) {
        d.walls.push_back(std::move(run));
        run.clear();
      }
    }
    if (!run.empty()) d.walls.push_back(std::move(run));
  }
  return d;
}

const PatternDrawing& pattern_drawing(const TorusShape& torus, const tw::PatternGeometry& g) {
  using Key = std::array<double, 10>;
  static std::mutex mutex;
  static std::map<Key, PatternDrawing> cache;
  const Key key{torus.L1_m,   torus.L2_m,          torus.C_m.x(),      torus.C_m.y(),
                torus.C_m.z(), g.gate_x_m,          g.gate_half_width_m, g.gate_length_m,
                g.bar_half_width_m, static_cast<double>(g.n)};
  const std::lock_guard lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, make_drawing(torus, g)).first;
  return it->second;
}

}  // namespace

ToolSceneOut add_shift_scene(Scene& scene, const ToolSceneInput& in) {
  const auto& w = in.frame.tool_state;
  const TorusShape torus = torus_default_shape();
  const double theta1_rad = w[st::kShiftStateTheta1_urad] * draw::kPerMicro;
  const double theta2_rad = w[st::kShiftStateTheta2_urad] * draw::kPerMicro;
  ToolSceneOut out;
  out.drawn = true;
  const tw::PatternGeometry g = shift_geometry(in.params);
  const PatternDrawing& pattern = pattern_drawing(torus, g);
  // The pattern and the arm first: the torus patch is translucent and drawn after what it covers.
  Shape region{MeshRef{pattern.region}, Eigen::Isometry3d::Identity(),
               draw::matte(kRegionColor, 0.15f), "tool:shift_region"};
  // The camera frames the pattern (its region with a margin for the wrist above it) from high
  // above its outer side, where the wrist standing on the knob covers the least of it.
  out.focus = shape_bounds(region);
  out.focus->add(out.focus->min_m - Eigen::Vector3d::Constant(kViewMargin_m));
  out.focus->add(out.focus->max_m + Eigen::Vector3d::Constant(kViewMargin_m));
  out.iso_from = kShiftViewFrom;
  scene.shapes.push_back(std::move(region));
  const std::int32_t gear = w[st::kShiftStateGear];
  if (gear >= 1 && gear <= kGears) {
    scene.shapes.push_back(Shape{MeshRef{pattern.gates[static_cast<std::size_t>(gear - 1)]},
                                 Eigen::Isometry3d::Identity(), draw::matte(kGateEngaged, 0.15f),
                                 "tool:shift_gate_engaged"});
  }
  for (const auto& wall : pattern.walls) draw::polyline(scene, wall, draw::kDarkLine, kWallWidth_px);
  add_torus_body(scene, torus, theta1_rad, theta2_rad);

  const tw::DetentParams detent = shift_detent(in.params);
  for (int k = 1; k <= kGears; ++k) {
    const Eigen::Vector3d p_m = on_torus(torus, tw::gear_point(g, detent, k), kWallLift_m);
    const bool engaged = k == gear;
    draw::point(scene, p_m, engaged ? kGearEngagedRadius_m : kGearRadius_m,
                engaged ? kGearEngaged : kGearIdle, engaged ? "tool:gear_engaged" : "tool:gear");
    draw::label(scene, p_m, engaged ? "gear " + std::to_string(k) : std::to_string(k));
    if (engaged) scene.labels.back().background = kGearEngaged;
  }
  draw::label(scene, on_torus(torus, tw::Vec2::Zero(), kWallLift_m), gear == 0 ? "N ●" : "N");

  // The knob's trail: where the closest point was over the last seconds.
  std::vector<Eigen::Vector3d> trail;
  const TorusShape& t = torus;
  const double rho1_m = t.L1_m + t.L2_m;
  for (const wire::TelemetryFrame& f : in.trail) {
    if (f.tool_id != st::kShiftToolId) continue;
    const tw::Vec2 p(f.tool_state[st::kShiftStateTheta1_urad] * draw::kPerMicro * rho1_m,
                     f.tool_state[st::kShiftStateTheta2_urad] * draw::kPerMicro * t.L2_m);
    trail.push_back(on_torus(t, p, kTrailLift_m));
  }
  trail.push_back(on_torus(t, tw::Vec2(theta1_rad * rho1_m, theta2_rad * t.L2_m), kTrailLift_m));
  draw::polyline(scene, std::move(trail), draw::kTrail, kTrailWidth_px);

  const Eigen::Vector3d p_handle_m = in.T_world_handle.translation();
  out.focus->add(p_handle_m);
  const double fn_N = w[st::kShiftStateNormalForce_mN] * draw::kPerMilli;
  const TorusFramePoint f = torus_frame_point(torus, theta1_rad, theta2_rad);
  draw::arrow(scene, p_handle_m, kToolForce_m_per_N * fn_N * f.n, kToolArrowShaft_m,
              draw::kNormalForce, "tool:force_normal");
  return out;
}

}  // namespace haptos::viz
