// The teacher's scripted trajectory of seed 003 §6.1: a circle in the plane S_t parallel to the
// seed's X–Z plane, x = h + r cos ωt, y = y0, z = k + r sin ωt, with h = −25 mm, y0 = 20 mm,
// k = 0, ω = 2π/4 rad/s, over t = 5 s. The seeds do not print r; their Fig. 2 ("Tracking in X-Y
// plane workspace") spans x from −50 to 0 mm around h = −25 mm, so r = 25 mm is the default.
//
// Seed frame → URDF base frame (shared/models/phantom10a.urdf): x_s = y, y_s = z + l2, z_s = x −
// l1, so the circle is  p(t) = (l1 + k + r sin ωt,  h + r cos ωt,  y0 − l2)  in the base.
//
// Inverse kinematics (003 eq. 18's arm, l1 = l2 = l): with ρ = √(x² + y²), q1 = atan2(y, x); the
// upper arm l1 (c2, s2) and the lower arm l2 (s3, −c3) sum to (ρ, z) in the arm's plane, so with
// D = |(ρ, z)|, β = atan2(z, ρ), γ = acos(D / 2l):  q2 = β + γ,  q3 = β − γ + π/2 (absolute), the
// elbow-up branch that contains q = 0; URDF joint3 = q3 − q2.
//
// Formats: positions QPos (Q28 m), angles QJointPos (Q28 rad), the circle's phase in turns Q30.
#pragma once

#include "haptos/fx/vec.hpp"
#include "haptos/robot/formats.hpp"

namespace haptos::tools::phantom {

using robot::JointArray;
using robot::QJointPos;
using robot::QPos;

inline constexpr double kCircleH_m = -0.025;
inline constexpr double kCircleY0_m = 0.020;
inline constexpr double kCircleK_m = 0.0;
inline constexpr double kCircleRadius_m = 0.025;
inline constexpr double kCirclePeriod_s = 4.0;
inline constexpr double kCircleDuration_s = 5.0;

// The circle's centre in the base frame: (l1 + k, h, y0 − l2).
[[nodiscard]] fx::Vec<3, QPos> circle_centre_m() noexcept;
// The point at phase ωt / 2π (turns, [0, 1)) on the circle of radius r.
[[nodiscard]] fx::Vec<3, QPos> circle_point_m(QPos radius_m, fx::Q<30> phase_turns) noexcept;
// Joint angles (URDF) of the tip at p; false (q unchanged) when p is out of reach.
[[nodiscard]] bool phantom_ik(const fx::Vec<3, QPos>& p_m, JointArray<QJointPos>& q_rad) noexcept;

}  // namespace haptos::tools::phantom
