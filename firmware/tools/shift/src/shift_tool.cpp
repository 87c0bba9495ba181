// The shift tool: the torus controller with the H pattern's generalized force (shift_tool.hpp).
#include "haptos/tools/shift/shift_tool.hpp"

#include <type_traits>

#include "haptos/robot/robot_data.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::tools::shift {

namespace {

constexpr std::size_t kIndexTorusStiffness = 3;
constexpr std::size_t kIndexTorusDamping = 4;
constexpr std::size_t kIndexPreset = 5;
constexpr std::size_t kIndexLameExponent = 6;
constexpr std::size_t kIndexWallStiffness = 7;
constexpr std::size_t kIndexWallDamping = 8;
constexpr std::size_t kIndexDetentDepth = 9;
constexpr std::size_t kIndexDetentForce = 10;
constexpr std::size_t kIndexAssistPermille = 11;
constexpr std::size_t kIndexAssistMax = 12;
constexpr std::size_t kIndexAssistOn = 13;
constexpr std::size_t kIndexKnobMass = 14;
constexpr std::int32_t kGramsPerKg = 1000;
constexpr QForce kWallForceMax = QForce::from_double(kWallForceMax_N);
constexpr QForce kKnobForceMax = QForce::from_double(kKnobForceMax_N);

// The hand's force on the handle along t1 and along dE/dθ2 / L2 = -t2 (the F/T force in base
// axes, the gravity tool's convention); zero without a healthy sensor.
[[nodiscard]] Vec2Force hand_force_xy(const runtime::ToolInput& in,
                                      const torus::TorusPoint& pt) noexcept {
  if (in.ft_status != wire::FtStatus::kOk || !in.robot->has_ft_sensor) {
    return Vec2Force{};
  }
  const fx::Vec<3, safety::QForceN> f =
      fx::matvec<safety::QForceN>(in.robot_data->T_base_sensor.R, in.state->force_N);
  return Vec2Force{{fx::dot<QForce>(f, pt.t1), -fx::dot<QForce>(f, pt.t2)}};
}

template <fx::QFormat QOut>
[[nodiscard]] QOut milli(std::int32_t v) noexcept {
  return safety::from_wire<QOut>(v, safety::kMilliPerUnit);
}

}  // namespace

bool shift_config(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                  ShiftConfig& out) noexcept {
  ShiftConfig c;
  c.torus = torus::torus_default_params();
  c.torus.compensation = compensation_params(params);
  c.torus.stiffness_N_per_m = torus::QGain::from_int(params[kIndexTorusStiffness]);
  c.torus.damping_N_s_per_m = torus::QGain::from_int(params[kIndexTorusDamping]);
  // The torus's tangential force loop is off here: it would divide every force the pattern
  // renders along the surface (walls, detents) by 1 + G; the pattern's own friction assist
  // (feel.hpp, seed 000 §1.2) helps along the allowed path only.
  c.torus.force_gain = torus::QGain::zero();
  const auto preset = params[kIndexPreset] == static_cast<std::int32_t>(PatternPreset::kNarrow)
                          ? PatternPreset::kNarrow
                          : PatternPreset::kWide;
  c.geometry = pattern_preset(preset, params[kIndexLameExponent]);
  if (!pattern_curves(c.geometry, c.curves)) {
    return false;
  }
  c.wall = WallParams{QGain::from_int(params[kIndexWallStiffness]),
                      QGain::from_int(params[kIndexWallDamping]),
                      kWallForceMax};
  c.detent = DetentParams{safety::from_wire<QLen>(params[kIndexDetentDepth], safety::kMicroPerUnit),
                          milli<QForce>(params[kIndexDetentForce])};
  if (!detent_valid(c.geometry, c.detent)) {
    return false;
  }
  c.assist = AssistParams{milli<QUnit>(params[kIndexAssistPermille]),
                          milli<QForce>(params[kIndexAssistMax]),
                          milli<QForce>(params[kIndexAssistOn])};
  c.knob = KnobParams{fx::div<QMassKg>(fx::Q<0>::from_raw(params[kIndexKnobMass]),
                                       fx::Q<0>::from_raw(kGramsPerKg)),
                      kKnobForceMax};
  c.rho1_m = c.torus.geometry.L1_m + c.torus.geometry.L2_m;
  out = c;
  return true;
}

bool shift_params_ok(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                     std::uint32_t rate_Hz) noexcept {
  // Both impedances must cover the zero-order hold's energy, D > K T / 2 (wall_tool.hpp).
  const auto passive = [rate_Hz](std::int64_t k, std::int64_t d) {
    return k == 0 || 2 * d * std::int64_t{rate_Hz} > k;
  };
  ShiftConfig c;
  return passive(params[kIndexTorusStiffness], params[kIndexTorusDamping]) &&
         passive(params[kIndexWallStiffness], params[kIndexWallDamping]) && shift_config(params, c);
}

void shift_control(const ShiftConfig& cfg, const runtime::ToolInput& in, ShiftMemory& memory,
                   ShiftOut& out, runtime::JointArray<runtime::QTorque>& tau_Nm) noexcept {
  out = ShiftOut{};
  if (in.robot == nullptr || in.robot_data == nullptr) {
    return;
  }
  const torus::TorusGeometry& geom = cfg.torus.geometry;
  // θ and θ̇ of this cycle: the controller's own query, made once and handed to it below.
  const torus::TorusObservation obs = torus::torus_observe(cfg.torus, in, memory.torus);
  const torus::TorusClosest& closest = obs.closest;
  const fx::Vec<2, torus::QThetaRate>& theta_rate = obs.theta_rate_rad_per_s;
  out.p_m = Vec2Len{{fx::mul<QLen>(cfg.rho1_m, closest.theta.theta1_rad),
                     fx::mul<QLen>(geom.L2_m, closest.theta.theta2_rad)}};
  const Vec2Vel v{{fx::mul<QVel>(cfg.rho1_m, theta_rate[0]), fx::mul<QVel>(geom.L2_m, theta_rate[1])}};

  out.walls = pattern_walls(cfg.curves, cfg.wall, out.p_m, v);
  out.detent = detent_force(cfg.geometry, cfg.detent, out.p_m);
  out.assist_N = assist_force(cfg.assist, out.walls,
                              hand_force_xy(in, obs.at_closest));
  out.knob_N = knob_force(cfg.knob, memory.knob, v, in.rate_Hz);
  out.gear = pattern_gear(cfg.geometry, cfg.detent, out.p_m);
  out.inside = pattern_inside(cfg.curves, out.p_m);

  const Vec2Force f = out.walls.force_N + out.detent.force_N + out.assist_N + out.knob_N;
  torus::TorusBias bias;
  bias.Q_theta_Nm_per_rad = fx::Vec<2, QForce>{{fx::mul<QForce>(f.e[0], cfg.rho1_m),
                                                fx::mul<QForce>(f.e[1], geom.L2_m)}};
  torus::torus_control(cfg.torus, in, memory.torus, obs, bias, out.torus, tau_Nm);
}

void shift_tool_step(const runtime::ToolInput& in, runtime::ToolState& state,
                     runtime::JointArray<runtime::QTorque>& tau_Nm) noexcept {
  state.words = {};
  ShiftMemory& memory = runtime::tool_memory<ShiftMemory>(state);
  if (memory.config_valid == 0U || memory.config_params != state.params) {
    memory.config_valid = 0U;
    if (!shift_config(state.params, memory.config)) {
      return;  // params_ok admits only valid sets; the defaults are one
    }
    memory.config_params = state.params;
    memory.config_valid = 1U;
  }
  ShiftOut out;
  shift_control(memory.config, in, memory, out, tau_Nm);
  auto& w = state.words;
  w[kShiftStateTheta1_urad] = safety::to_micro(out.torus.closest.theta.theta1_rad);
  w[kShiftStateTheta2_urad] = safety::to_micro(out.torus.closest.theta.theta2_rad);
  w[kShiftStateGear] = out.gear;
  w[kShiftStatePenetration_um] = safety::to_micro(out.walls.penetration_m);
  w[kShiftStateWallForce_mN] = safety::to_milli(fx::norm(out.walls.force_N));
  w[kShiftStateDetentForce_mN] = safety::to_milli(out.detent.toward_neutral_N);
  w[kShiftStateAssistForce_mN] = safety::to_milli(fx::norm(out.assist_N));
  w[kShiftStateX_um] = safety::to_micro(out.p_m.e[0]);
  w[kShiftStateY_um] = safety::to_micro(out.p_m.e[1]);
  w[kShiftStateKnobForce_mN] = safety::to_milli(fx::norm(out.knob_N));
  w[kShiftStateTorusDistance_um] = safety::to_micro(out.torus.closest.distance_m);
  w[kShiftStateNormalForce_mN] = safety::to_milli(out.torus.force_normal_N);
  w[kShiftStateTangentialForce_mN] = safety::to_milli(out.torus.force_tangential_N);
  w[kShiftStateInside] = out.inside ? 1 : 0;
}

}  // namespace haptos::tools::shift
