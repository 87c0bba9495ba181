#include "haptos/viz/wall_scene.hpp"

#include <Eigen/Geometry>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "haptos/runtime/servo.hpp"
#include "haptos/tools/wall_tool.hpp"

namespace haptos::viz {
namespace {

constexpr Rgba kWallFree{0.35f, 0.55f, 0.85f, 0.35f};
constexpr Rgba kWallContact{0.90f, 0.45f, 0.25f, 0.50f};
constexpr Rgba kOutlineFree{0.15f, 0.30f, 0.60f, 1.0f};
constexpr Rgba kOutlineContact{0.75f, 0.25f, 0.10f, 1.0f};
constexpr float kOutlineWidth_px = 2.0f;
constexpr std::size_t kPlaneArgs = 4;
constexpr std::size_t kBoxArgs = 6;

// A rotation whose z axis is n (unit).
Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& n) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n).toRotationMatrix();
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    double v = 0.0;
    const char* first = text.data() + start;
    const char* last = text.data() + comma;
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || end != last || !std::isfinite(v)) {
      throw std::invalid_argument("--wall: '" + std::string(first, last) + "' is not a number");
    }
    out.push_back(v);
    start = comma + 1;
  }
  return out;
}

constexpr double kPerMille = 1e-3;
constexpr double kMPerMm = 1e-3;

}  // namespace

int apply_wall_param_events(WallGeometry& wall, const std::vector<wire::EventFrame>& events) {
  namespace t = tools;
  // The normal is kept in permille as sent, normalised when drawn (the tool normalises it too).
  Eigen::Vector3d normal_permille = wall.plane.normal / kPerMille;
  int applied = 0;
  for (const wire::EventFrame& e : events) {
    if (e.code != static_cast<std::uint16_t>(runtime::RuntimeEvent::kParamSet) || e.n_values < 2) {
      continue;
    }
    const auto id = static_cast<std::uint16_t>(e.values[0]);
    const double v = e.values[1];
    switch (id) {
      case t::kParamNormalX_permille: normal_permille.x() = v; break;
      case t::kParamNormalY_permille: normal_permille.y() = v; break;
      case t::kParamNormalZ_permille: normal_permille.z() = v; break;
      case t::kParamOffset_mm: wall.plane.offset_m = v * kMPerMm; break;
      case t::kParamShape: wall.is_box = e.values[1] == t::kWallShapeBox; break;
      case t::kParamBoxCentreX_mm: wall.box.centre_m.x() = v * kMPerMm; break;
      case t::kParamBoxCentreY_mm: wall.box.centre_m.y() = v * kMPerMm; break;
      case t::kParamBoxCentreZ_mm: wall.box.centre_m.z() = v * kMPerMm; break;
      case t::kParamBoxHalfX_mm: wall.box.half_m.x() = v * kMPerMm; break;
      case t::kParamBoxHalfY_mm: wall.box.half_m.y() = v * kMPerMm; break;
      case t::kParamBoxHalfZ_mm: wall.box.half_m.z() = v * kMPerMm; break;
      default: continue;
    }
    ++applied;
  }
  if (normal_permille.norm() > 0.0) wall.plane.normal = normal_permille.normalized();
  return applied;
}

void add_wall(Scene& scene, const WallGeometry& wall, const Eigen::Vector3d& p_near_m,
              bool in_contact) {
  Shape slab;
  slab.material.color = in_contact ? kWallContact : kWallFree;
  slab.material.specular = 0.1f;
  slab.name = "tool:wall";
  LineStrip outline;
  outline.color = in_contact ? kOutlineContact : kOutlineFree;
  outline.width_px = kOutlineWidth_px;
  if (wall.is_box) {
    slab.geometry = Box{2.0 * wall.box.half_m};
    slab.T_world_shape.translation() = wall.box.centre_m;
    const Eigen::Vector3d& c = wall.box.centre_m;
    const Eigen::Vector3d& h = wall.box.half_m;
    // The top face's rim: where a hand pressing down meets the box.
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}) {
      outline.points_world_m.push_back(c + Eigen::Vector3d(sx * h.x(), sy * h.y(), h.z()));
    }
  } else {
    const Eigen::Vector3d n = wall.plane.normal.normalized();
    const Eigen::Matrix3d R = frame_with_z(n);
    // The plane's point nearest p_near, moved by half the slab into the wall so its face is at d.
    const Eigen::Vector3d on_plane_m = p_near_m - (n.dot(p_near_m) - wall.plane.offset_m) * n;
    slab.geometry = Box{{kWallPlaneSide_m, kWallPlaneSide_m, kWallSlabThickness_m}};
    slab.T_world_shape.linear() = R;
    slab.T_world_shape.translation() = on_plane_m - 0.5 * kWallSlabThickness_m * n;
    const double half = 0.5 * kWallPlaneSide_m;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}}) {
      outline.points_world_m.push_back(on_plane_m + R * Eigen::Vector3d(sx * half, sy * half, 0.0));
    }
  }
  scene.shapes.push_back(std::move(slab));
  scene.lines.push_back(std::move(outline));
}

WallGeometry parse_wall(const std::string& text) {
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "plane" && kind != "box")) {
    throw std::invalid_argument("--wall: '" + text +
                                "' is not plane:nx,ny,nz,d or box:cx,cy,cz,hx,hy,hz");
  }
  const std::vector<double> v = numbers(text.substr(colon + 1));
  WallGeometry wall;
  if (kind == "plane") {
    if (v.size() != kPlaneArgs) {
      throw std::invalid_argument("--wall: plane needs 4 numbers nx,ny,nz,d_m, got " +
                                  std::to_string(v.size()));
    }
    const Eigen::Vector3d n(v[0], v[1], v[2]);
    if (n.norm() <= 0.0) throw std::invalid_argument("--wall: the plane's normal is zero");
    wall.plane = {n.normalized(), v[3]};
  } else {
    if (v.size() != kBoxArgs) {
      throw std::invalid_argument("--wall: box needs 6 numbers cx,cy,cz,hx,hy,hz in m, got " +
                                  std::to_string(v.size()));
    }
    wall.is_box = true;
    wall.box = {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    if ((wall.box.half_m.array() <= 0.0).any()) {
      throw std::invalid_argument("--wall: the box's half sizes must be positive");
    }
  }
  return wall;
}

}  // namespace haptos::viz
