#include "haptos/tools/wall_tool.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/sqrt.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::tools {
namespace {

using robot::QForce;
using robot::QPos;

constexpr std::size_t kAxes = 3;
constexpr std::size_t kStiffnessIndex = 3;
constexpr std::size_t kDampingIndex = 4;
constexpr std::size_t kNormalIndex = 5;  // x, y, z at 5, 6, 7
constexpr std::size_t kOffsetIndex = 8;
constexpr std::size_t kShapeIndex = 9;
constexpr std::size_t kBoxCentreIndex = 10;  // x, y, z at 10, 11, 12
constexpr std::size_t kBoxHalfIndex = 13;    // x, y, z at 13, 14, 15
constexpr std::int32_t kMillimetresPerMetre = 1'000;
// Wall gains: N/m and N·s/m, ±32768, 1.5e-5 (the largest stiffness is 20000 N/m).
using QGain = fx::Q<16>;
// Tool-point velocity, m/s: ±8, 3.7e-9 (the PUMA's tool moves below 2 m/s at its joint limits).
using QSpeed = fx::Q<28>;
// The force law's sum before the cap, N: ±32768, 1.5e-5.
using QForceWide = fx::Q<16>;
constexpr QPos kPenetrationMax = QPos::from_double(kPenetrationMax_m);
constexpr QForceWide kForceMax = QForceWide::from_double(kWallForceMax_N);

// The unit normal from the ‰ parameters (|n| >= 1 ‰ is guaranteed by wall_params_ok).
fx::Vec<3, QPos> unit_normal(const std::array<std::int32_t, runtime::kMaxToolParams>& params) {
  fx::Vec<3, QPos> n;
  for (std::size_t a = 0; a < kAxes; ++a) {
    n[a] = fx::div<QPos>(fx::Q<0>::from_raw(params[kNormalIndex + a]),
                         fx::Q<0>::from_raw(kPermille));
  }
  const QPos length = fx::sqrt(fx::norm_sq<QPos>(n));
  for (std::size_t a = 0; a < kAxes; ++a) {
    n[a] = fx::div<QPos>(n[a], length);
  }
  return n;
}

QPos mm_to_m(std::int32_t mm) {
  return fx::div<QPos>(fx::Q<0>::from_raw(mm), fx::Q<0>::from_raw(kMillimetresPerMetre));
}

// Where the tool point touches the shape: its penetration depth x (> 0 inside) and the unit
// outward normal of the surface it is pushed out through.
struct Contact {
  QPos x_m{};
  fx::Vec<3, QPos> n{};
};

Contact plane_contact(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                      const fx::Vec<3, QPos>& p_m) {
  Contact c;
  c.n = unit_normal(params);
  c.x_m = mm_to_m(params[kOffsetIndex]) - fx::dot<QPos>(c.n, p_m);
  return c;
}

// A solid box: the depth below each face pair is h_a - |p_a - c_a|; inside all three, the tool is
// pushed out through the nearest face (the smallest depth; ties go to the lower axis). The
// nearest face switches where two depths are equal — a box rendered without a proxy is felt from
// its faces, not from deep inside.
Contact box_contact(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                    const fx::Vec<3, QPos>& p_m) {
  Contact c;
  std::size_t nearest = 0;
  QPos nearest_offset{};
  for (std::size_t a = 0; a < kAxes; ++a) {
    const QPos d = p_m[a] - mm_to_m(params[kBoxCentreIndex + a]);
    const QPos depth = mm_to_m(params[kBoxHalfIndex + a]) - fx::abs(d);
    if (a == 0 || depth < c.x_m) {
      c.x_m = depth;
      nearest = a;
      nearest_offset = d;
    }
  }
  c.n[nearest] = nearest_offset.raw < 0 ? -QPos::one() : QPos::one();
  return c;
}

}  // namespace

QForce wall_force_N(std::int32_t stiffness_N_per_m, std::int32_t damping_N_s_per_m, QPos x_m,
                    QPos xdot_m_per_s) noexcept {
  if (x_m.raw <= 0) {
    return QForce::zero();
  }
  // In QForceWide: k x <= 20000 N/m x 0.1 m and b ẋ <= 500 N·s/m x 8 m/s stay inside ±32768 N.
  const QPos depth_m = fx::min(x_m, kPenetrationMax);
  const QForceWide spring = fx::mul<QForceWide>(QGain::from_int(stiffness_N_per_m), depth_m);
  const QForceWide damper = fx::mul<QForceWide>(QGain::from_int(damping_N_s_per_m), xdot_m_per_s);
  const QForceWide f = fx::clamp(spring + damper, QForceWide::zero(), kForceMax);
  return fx::convert<QForce>(f);
}

bool wall_params_ok(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                    std::uint32_t rate_Hz) noexcept {
  const std::int64_t k = params[kStiffnessIndex];
  const std::int64_t b = params[kDampingIndex];
  // B > K T / 2  ⇔  2 B rate > K (integers: no rounding in the decision).
  const bool passive = k == 0 || 2 * b * std::int64_t{rate_Hz} > k;
  bool normal = false;
  for (std::size_t a = 0; a < kAxes; ++a) {
    normal = normal || params[kNormalIndex + a] != 0;
  }
  // The box's half sizes are >= 1 mm by their ranges; the plane needs a direction.
  return passive && (params[kShapeIndex] == kWallShapeBox || normal);
}

void wall_tool_step(const ToolInput& in, ToolState& state, JointArray<QTorque>& tau_Nm) noexcept {
  state.words[kWallStatePenetration_um] = 0;
  state.words[kWallStateForce_mN] = 0;
  state.words[kWallStateContact] = 0;
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  const robot::RobotData& rd = *in.robot_data;
  const std::size_t n_joints = in.robot->n_joints;
  const Contact contact = state.params[kShapeIndex] == kWallShapeBox
                              ? box_contact(state.params, rd.T_base_tool.p_m)
                              : plane_contact(state.params, rd.T_base_tool.p_m);
  const QPos x_m = contact.x_m;
  const fx::Vec<3, QPos>& n = contact.n;

  if (x_m.raw > 0) {
    fx::Vec<3, QSpeed> v_m_per_s{};
    for (std::size_t a = 0; a < kAxes; ++a) {
      fx::Accum<robot::QJac::kFracBits + runtime::QJointVel::kFracBits> acc;
      for (std::size_t j = 0; j < runtime::kMaxJoints; ++j) {
        if (j >= n_joints) {
          break;
        }
        acc.add_product(rd.J_base_tool(a, j), in.state->qd_rad_per_s[j]);
      }
      v_m_per_s[a] = fx::round<QSpeed>(acc);
    }
    const QPos xdot_m_per_s = -fx::dot<QPos>(n, v_m_per_s);
    const QForce f_N = wall_force_N(state.params[kStiffnessIndex], state.params[kDampingIndex],
                                    x_m, xdot_m_per_s);
    // τ_j = J_lin,jᵀ (f n): the wrench the handle must exert on the operator's hand.
    for (std::size_t j = 0; j < runtime::kMaxJoints; ++j) {
      if (j >= n_joints) {
        break;
      }
      fx::Vec<3, QPos> column;
      for (std::size_t a = 0; a < kAxes; ++a) {
        column[a] = rd.J_base_tool(a, j);
      }
      tau_Nm[j] = fx::mul<QTorque>(f_N, fx::dot<QPos>(n, column));
    }
    state.words[kWallStatePenetration_um] = safety::to_micro(x_m);
    state.words[kWallStateForce_mN] = safety::to_milli(f_N);
    state.words[kWallStateContact] = 1;
  }
  add_gravity_compensation(in, compensation_params(state.params), tau_Nm);
}

}  // namespace haptos::tools
