// The torus of the torus and shift tools in double precision, for drawing (seed 000 eq.
// 3.115-3.121, as firmware/tools/torus/torus.hpp states them): E(θ1, θ2) = C + (sθ1 (L1 + L2 cθ2),
// −L2 sθ2, cθ1 (L1 + L2 cθ2)), the symmetry axis the base y axis through C; the virtual arm's
// elbow A = C + L1 (sθ1, 0, cθ1) on the centre circle; the frame t1 = (cθ1, 0, −sθ1),
// t2 = (sθ1 sθ2, cθ2, cθ1 sθ2), n = t1 × t2 outward.
#pragma once

#include <Eigen/Core>

#include <memory>

#include "haptos/viz/scene.hpp"
#include "haptos/viz/tool_params.hpp"

namespace haptos::viz {

struct TorusShape {
  double L1_m = 0.0;
  double L2_m = 0.0;
  Eigen::Vector3d C_m = Eigen::Vector3d::Zero();
};

struct TorusFramePoint {
  Eigen::Vector3d E_m;
  Eigen::Vector3d A_m;  // the virtual arm's elbow on the centre circle
  Eigen::Vector3d t1, t2, n;
};

TorusFramePoint torus_frame_point(const TorusShape& torus, double theta1_rad, double theta2_rad);

// The torus tool's geometry from its parameters (tool 4's values in `params`, else its table's
// defaults); the shift tool always uses the defaults (shift_tool.hpp).
TorusShape torus_shape(const ToolParams& params, std::uint16_t tool_id);
TorusShape torus_default_shape();

// The drawn part of the torus: θ1 within ±kPatchTheta1_rad, θ2 within ±kPatchTheta2_rad — the
// outer top of the tube where the handle works (the tool's reachable patch is θ1 ±40°, θ2 ±60°,
// torus.hpp), with room around it.
inline constexpr double kPatchTheta1_rad = 1.2;
inline constexpr double kPatchTheta2_rad = 1.6;

// The patch as a mesh (cached per geometry: the renderer keeps its upload while the same mesh
// object is drawn, so a sequence uploads it once).
std::shared_ptr<const TriangleMesh> torus_patch_mesh(const TorusShape& torus);

// The translucent patch, the virtual arm C → A → E(θ) with its joints, and the closest point.
// Returns the patch's bounds (the camera preset's focus).
// The direction the torus and shift scenes' iso preset looks from.
extern const Eigen::Vector3d kTorusViewFrom;

Bounds add_torus_body(Scene& scene, const TorusShape& torus, double theta1_rad, double theta2_rad);

}  // namespace haptos::viz
