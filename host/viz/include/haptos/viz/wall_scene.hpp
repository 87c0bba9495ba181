// The wall tool's scene (tool id 3, firmware/tools wall_tool.hpp): the half space n·p < d as a
// translucent slab with its outline, or the solid box, in the robot's base frame. The wall's
// parameters are not in the telemetry (only penetration, force and the contact flag are, in
// tool_state words 0..2), so the viewer takes them from the command line (--wall) and, without
// it, draws the tool's defaults: the floor n = (0, 0, 1), d = 0.4 m.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

#include "haptos/viz/scene.hpp"
#include "haptos/wire/event_frame.hpp"

namespace haptos::viz {

struct WallPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // out of the wall into free space, unit
  double offset_m = 0.4;                              // d: the wall is n·p < d
};

struct WallBox {
  Eigen::Vector3d centre_m{0.6, 0.0, 0.6};
  Eigen::Vector3d half_m{0.1, 0.1, 0.1};
};

struct WallGeometry {
  bool is_box = false;
  WallPlane plane;
  WallBox box;
};

// The wall tool's state words (wall_tool.hpp "State words").
inline constexpr std::size_t kWallPenetrationWord_um = 0;
inline constexpr std::size_t kWallForceWord_mN = 1;
inline constexpr std::size_t kWallContactWord = 2;

// Side of the square drawn for a plane, centred on the plane's point nearest `p_near_m`.
inline constexpr double kWallPlaneSide_m = 1.2;
inline constexpr double kWallSlabThickness_m = 0.004;

// Adds the wall; in contact (the tool's contact flag) it is drawn in a warmer, denser colour.
void add_wall(Scene& scene, const WallGeometry& wall, const Eigen::Vector3d& p_near_m,
              bool in_contact);

// The wall the firmware was told to render: applies, in order, every "parameter set" event
// (runtime kParamSet: values = param id, value) of the wall's parameters 6..16 (wall_tool.hpp:
// normal in permille, offset and box in mm, shape 0 plane / 1 box) to `wall`. Returns how many
// applied. (A recording of a wall session carries them; telemetry itself does not.)
int apply_wall_param_events(WallGeometry& wall, const std::vector<wire::EventFrame>& events);

// Parses --wall: "plane:nx,ny,nz,d_m" (n need not be unit, not zero) or
// "box:cx,cy,cz,hx,hy,hz" (m, half sizes > 0). Throws std::invalid_argument naming the flag.
WallGeometry parse_wall(const std::string& text);

}  // namespace haptos::viz
