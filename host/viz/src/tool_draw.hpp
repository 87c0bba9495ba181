// Small drawing helpers the tool scenes share: a point, a rod between two points, an arrow from a
// point along a vector, a polyline, a label on a point. Named "tool:<what>" so tests find them.
#pragma once

#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "haptos/viz/scene.hpp"
#include "haptos/wire/telemetry_frame.hpp"

namespace haptos::viz::draw {

// Palette of the tool scenes (sRGB): forces warm, geometry cool, errors magenta.
inline constexpr Rgba kNormalForce{0.85f, 0.20f, 0.15f, 1.0f};
inline constexpr Rgba kTangentialForce{0.95f, 0.62f, 0.10f, 1.0f};
inline constexpr Rgba kError{0.75f, 0.15f, 0.70f, 1.0f};
inline constexpr Rgba kVirtualLink{0.20f, 0.45f, 0.80f, 1.0f};
inline constexpr Rgba kVirtualJoint{0.12f, 0.25f, 0.50f, 1.0f};
inline constexpr Rgba kClosestPoint{0.10f, 0.65f, 0.35f, 1.0f};
inline constexpr Rgba kTrail{0.20f, 0.20f, 0.75f, 1.0f};
inline constexpr Rgba kDarkLine{0.12f, 0.14f, 0.18f, 1.0f};

// The tool words are integers in µm, µrad, mN, µN·m and the like.
inline constexpr double kPerMicro = 1e-6;
inline constexpr double kPerMilli = 1e-3;

inline Eigen::Vector3d words3(const std::array<std::int32_t, wire::kToolStateWords>& w,
                              std::size_t first,
                              double scale) {
  return Eigen::Vector3d(w[first], w[first + 1], w[first + 2]) * scale;
}

inline Material matte(const Rgba& color, float specular = 0.3f) {
  Material m;
  m.color = color;
  m.specular = specular;
  return m;
}

inline void point(Scene& s, const Eigen::Vector3d& p_m, double radius_m, const Rgba& color,
                  const std::string& name) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p_m;
  s.shapes.push_back(Shape{Sphere{radius_m}, T, matte(color), name});
}

// A capsule from a to b (nothing when they coincide).
inline void rod(Scene& s, const Eigen::Vector3d& a_m, const Eigen::Vector3d& b_m, double radius_m,
                const Rgba& color, const std::string& name) {
  const Eigen::Vector3d d = b_m - a_m;
  if (d.norm() <= 0.0) return;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  T.translation() = 0.5 * (a_m + b_m);
  s.shapes.push_back(Shape{Capsule{radius_m, d.norm()}, T, matte(color), name});
}

// An arrow from tail along v (nothing below min_length_m, so noise draws no stub).
inline void arrow(Scene& s, const Eigen::Vector3d& tail_m, const Eigen::Vector3d& v_m,
                  double shaft_m, const Rgba& color, const std::string& name,
                  double min_length_m = 1e-3) {
  if (v_m.norm() < min_length_m) return;
  s.shapes.push_back(Shape{Arrow{tail_m, tail_m + v_m, shaft_m}, Eigen::Isometry3d::Identity(),
                           matte(color), name});
}

inline void polyline(Scene& s, std::vector<Eigen::Vector3d> points_m, const Rgba& color,
                     float width_px) {
  if (points_m.size() < 2) return;
  LineStrip line;
  line.points_world_m = std::move(points_m);
  line.color = color;
  line.width_px = width_px;
  s.lines.push_back(std::move(line));
}

inline constexpr float kWorldLabel_px = 14.0f;

inline void label(Scene& s, const Eigen::Vector3d& p_m, const std::string& text,
                  const Rgba& color = {0.08f, 0.08f, 0.10f, 1.0f}) {
  Label l;
  l.text = text;
  l.anchor = LabelAnchor::kWorld;
  l.p_world_m = p_m;
  l.size_px = kWorldLabel_px;
  l.color = color;
  s.labels.push_back(std::move(l));
}

// The 12 edges of an axis-aligned box as 4 line strips.
inline void box_outline(Scene& s, const Eigen::Vector3d& centre_m, const Eigen::Vector3d& half_m,
                        const Rgba& color, float width_px) {
  const auto corner = [&](int sx, int sy, int sz) {
    return Eigen::Vector3d(centre_m + half_m.cwiseProduct(Eigen::Vector3d(sx, sy, sz)));
  };
  for (const int sz : {-1, 1}) {
    polyline(s, {corner(-1, -1, sz), corner(1, -1, sz), corner(1, 1, sz), corner(-1, 1, sz),
                 corner(-1, -1, sz)},
             color, width_px);
  }
  for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    polyline(s, {corner(sx, sy, -1), corner(sx, sy, 1)}, color, width_px);
  }
}

}  // namespace haptos::viz::draw
