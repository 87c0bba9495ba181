// The shift pattern's place on the torus in double precision: the torus tool's default geometry
// (firmware/tools/torus torus.hpp: C, L1, L2) and the map between base-frame points and the
// pattern's surface coordinates x = ρ1 θ1, y = L2 θ2 (shift_tool.hpp), with θ the closest point
// of seed 000 eq. 3.135 (θ1 = atan2(x - x_c, z - z_c), θ2 = atan2(y_c - y, ρ - L1)).
#pragma once

#include <Eigen/Core>

#include "haptos/twins/shift/pattern_twin.hpp"

namespace haptos::twins::shift {

struct TorusGeometry {
  Eigen::Vector3d C_m = Eigen::Vector3d::Zero();
  double L1_m = 0.0;
  double L2_m = 0.0;
};

// The torus tool's defaults (the geometry the shift tool uses).
[[nodiscard]] TorusGeometry default_torus();

// ρ1 = L1 + L2: metres of x per rad of θ1.
[[nodiscard]] double rho1_m(const TorusGeometry& g);

// The pattern coordinates of the closest torus point to p (base frame).
[[nodiscard]] Vec2 pattern_coords(const TorusGeometry& g, const Eigen::Vector3d& p_base_m);
// The signed distance of p from the torus surface (> 0 outside the tube).
[[nodiscard]] double torus_distance(const TorusGeometry& g, const Eigen::Vector3d& p_base_m);
// The base-frame point at pattern coordinates (x, y), `offset_m` off the surface along its normal.
[[nodiscard]] Eigen::Vector3d surface_point(const TorusGeometry& g, const Vec2& xy_m,
                                            double offset_m = 0.0);

}  // namespace haptos::twins::shift
