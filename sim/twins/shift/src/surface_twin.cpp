// The pattern on the torus (surface_twin.hpp): eq. 3.115 and 3.135 of seed 000 in double.
#include "haptos/twins/shift/surface_twin.hpp"

#include <cmath>

#include "haptos/tools/torus/torus.hpp"

namespace haptos::twins::shift {

namespace {
constexpr double kMetresPerMm = 1e-3;
}  // namespace

TorusGeometry default_torus() {
  namespace t = tools::torus;
  TorusGeometry g;
  g.C_m = Eigen::Vector3d(t::kTorusCentreDefaultX_mm, t::kTorusCentreDefaultY_mm,
                          t::kTorusCentreDefaultZ_mm) *
          kMetresPerMm;
  g.L1_m = t::kTorusL1Default_mm * kMetresPerMm;
  g.L2_m = t::kTorusL2Default_mm * kMetresPerMm;
  return g;
}

double rho1_m(const TorusGeometry& g) { return g.L1_m + g.L2_m; }

Vec2 pattern_coords(const TorusGeometry& g, const Eigen::Vector3d& p_base_m) {
  const Eigen::Vector3d d = p_base_m - g.C_m;
  const double theta1 = std::atan2(d.x(), d.z());
  const double rho = std::hypot(d.x(), d.z());
  const double theta2 = std::atan2(-d.y(), rho - g.L1_m);
  return Vec2(rho1_m(g) * theta1, g.L2_m * theta2);
}

double torus_distance(const TorusGeometry& g, const Eigen::Vector3d& p_base_m) {
  const Eigen::Vector3d d = p_base_m - g.C_m;
  return std::hypot(std::hypot(d.x(), d.z()) - g.L1_m, d.y()) - g.L2_m;
}

Eigen::Vector3d surface_point(const TorusGeometry& g, const Vec2& xy_m, double offset_m) {
  const double theta1 = xy_m.x() / rho1_m(g);
  const double theta2 = xy_m.y() / g.L2_m;
  const double tube = g.L2_m + offset_m;
  const double r = g.L1_m + tube * std::cos(theta2);
  return g.C_m + Eigen::Vector3d(std::sin(theta1) * r, -tube * std::sin(theta2), std::cos(theta1) * r);
}

}  // namespace haptos::twins::shift
