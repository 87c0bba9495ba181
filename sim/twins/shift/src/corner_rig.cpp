// The corner-stability rig (corner_rig.hpp): servo_step with the shift tool against sim/plant.
#include "haptos/twins/shift/corner_rig.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "haptos/app/servo_config.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/plant/plant_step.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/twins/shift/pattern_twin.hpp"
#include "haptos/twins/shift/surface_twin.hpp"

namespace haptos::twins::shift {

namespace {

constexpr std::size_t kJoints = 6;
// The torus's handle pose at E(0, 0) (torus.hpp).
constexpr std::array<double, kJoints> kNeutralPose_rad = {0.55, 0.0, -0.1, -0.5, -1.15, 0.0};
constexpr double kArm_s = 0.6;  // the supervisor's 0.5 s torque ramp and some
constexpr double kMicroPerUnit = 1e6;
constexpr double kMilliPerUnit = 1e3;
constexpr double kMetresPerMicro = 1e-6;
constexpr std::uint64_t kBootTime_ns = 1'000'000'000;
constexpr double kNsPerS = 1e9;
constexpr double kInvSqrt2 = 0.70710678118654752;
// The hand's approach: 0.1 m/s along the legs (a deliberate shift), 5 mm short of the corner.
constexpr double kApproachSpeed_m_per_s = 0.1;
constexpr double kMinLeg_s = 0.3;
constexpr double kStandoff_m = 0.005;

// A window of pattern coordinates whose oscillation is judged: half the largest peak-to-peak of
// x and y about their least-squares line in time, so a steady creep along a wall (the arm's
// friction yielding to a steady push) is not mistaken for an oscillation.
struct Window {
  std::vector<double> t;
  std::vector<Vec2> p;
  void add(double t_s, const Vec2& xy) {
    t.push_back(t_s);
    p.push_back(xy);
  }
  [[nodiscard]] double amplitude() const { return detrended_amplitude(t, p); }
};

void send(const runtime::ServoModel& model, runtime::ServoData& data, wire::ControlCommand c,
          std::uint16_t param_id = 0, std::int32_t value = 0) {
  wire::ControlFrame f;
  f.command = c;
  f.param_id = param_id;
  f.param_value = value;
  runtime::handle_control(model, data, f);
}

// Sets parameter `id` of the active tool; true when the firmware took the value.
bool set_param(const runtime::ServoModel& model, runtime::ServoData& data, std::uint16_t id,
               std::int32_t value) {
  send(model, data, wire::ControlCommand::kSetParam, id, value);
  for (std::size_t i = 0; i < tools::shift::kShiftParamCount; ++i) {
    if (tools::shift::kShiftToolParams[i].id == id) {
      return data.tool.params[i] == value;
    }
  }
  return false;
}

// Writes the run's pattern parameters into the active tool's set without the firmware's checks
// (spec.past_guard); ranges still hold, the wall's format takes the table's maximum.
void force_params(runtime::ServoData& data, const CornerRunSpec& spec) {
  const std::pair<std::uint16_t, std::int32_t> values[] = {
      {tools::shift::kParamLameExponent, spec.lame_n},
      {tools::shift::kParamWallDamping_N_s_per_m, spec.wall_damping_N_s_per_m},
      {tools::shift::kParamWallStiffness_N_per_m, spec.wall_stiffness_N_per_m},
      {tools::shift::kParamPreset, spec.preset}};
  for (const auto& [id, value] : values) {
    for (std::size_t i = 0; i < tools::shift::kShiftParamCount; ++i) {
      const runtime::ToolParam& p = tools::shift::kShiftToolParams[i];
      if (p.id == id) {
        data.tool.params[i] = std::clamp(value, p.min_value, p.max_value);
      }
    }
  }
}

// The hand's way to the corner, pattern coordinates: along the region's middle lines to a point
// kStandoff_m from the corner inside the region (a hand moving the knob, not yanking it through a
// wall), then push_depth_m past the corner along its diagonal.
std::vector<Vec2> corner_waypoints(const CornerRunSpec& spec) {
  const PatternGeometry g = pattern_preset(static_cast<PatternPreset>(spec.preset), spec.lame_n);
  if (spec.corner == Corner::kOuter) {
    const Vec2 corner(g.gate_x_m + g.gate_half_width_m, g.gate_length_m);
    const Vec2 push(kInvSqrt2, kInvSqrt2);
    const Vec2 standoff = corner - kStandoff_m * push;
    return {Vec2(g.gate_x_m, 0.0), Vec2(g.gate_x_m, g.gate_length_m - g.gate_half_width_m),
            standoff, standoff, corner + spec.push_depth_m * push};
  }
  const Vec2 corner(g.gate_x_m - g.gate_half_width_m, g.bar_half_width_m);
  const Vec2 push(-kInvSqrt2, kInvSqrt2);
  const Vec2 standoff = corner - kStandoff_m * push;
  return {standoff, standoff, corner + spec.push_depth_m * push};
}

// The reference at time t since the approach began: legs at kApproachSpeed, at least kMinLeg_s
// (a repeated waypoint is a dwell of kMinLeg_s: the knob catches up with the hand).
Vec2 reference_at(const std::vector<Vec2>& legs, const Vec2& start, double t) {
  Vec2 from = start;
  for (const Vec2& to : legs) {
    const double leg_s = std::max(kMinLeg_s, (to - from).norm() / kApproachSpeed_m_per_s);
    if (t < leg_s) {
      return from + (t / leg_s) * (to - from);
    }
    t -= leg_s;
    from = to;
  }
  return from;
}

double approach_duration(const std::vector<Vec2>& legs, const Vec2& start) {
  double total = 0.0;
  Vec2 from = start;
  for (const Vec2& to : legs) {
    total += std::max(kMinLeg_s, (to - from).norm() / kApproachSpeed_m_per_s);
    from = to;
  }
  return total;
}

}  // namespace

double detrended_amplitude(const std::vector<double>& t_s, const std::vector<Vec2>& xy) {
  const std::size_t n = t_s.size();
  if (n < 2) {
    return 0.0;
  }
  double t_mean = 0.0;
  Vec2 p_mean = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    t_mean += t_s[i];
    p_mean += xy[i];
  }
  t_mean /= static_cast<double>(n);
  p_mean /= static_cast<double>(n);
  double stt = 0.0;
  Vec2 stp = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    stt += (t_s[i] - t_mean) * (t_s[i] - t_mean);
    stp += (t_s[i] - t_mean) * (xy[i] - p_mean);
  }
  const Vec2 slope = stt > 0.0 ? Vec2(stp / stt) : Vec2(Vec2::Zero());
  Vec2 lo = Vec2::Constant(1e9);
  Vec2 hi = Vec2::Constant(-1e9);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 r = xy[i] - p_mean - (t_s[i] - t_mean) * slope;
    lo = lo.cwiseMin(r);
    hi = hi.cwiseMax(r);
  }
  return 0.5 * (hi - lo).maxCoeff();
}

bool CornerRunResult::stable() const {
  return (params_accepted || forced) && !faulted && hold_amplitude_m <= kOscillationLimit_m &&
         release_amplitude_m <= kOscillationLimit_m && energy_gain_J <= kEnergyGainLimit_J;
}

CornerRunResult run_corner(const CornerRunSpec& spec, const std::filesystem::path& models_dir) {
  CornerRunResult r;
  const std::filesystem::path drive = models_dir / "puma560.drive.toml";
  if (!std::filesystem::exists(drive)) {
    throw std::runtime_error("run_corner: no " + drive.string());
  }
  const plant::PlantModel pm = plant::load_plant(drive);
  model::JointVector q0(static_cast<Eigen::Index>(kJoints));
  for (std::size_t j = 0; j < kJoints; ++j) {
    q0[static_cast<Eigen::Index>(j)] = kNeutralPose_rad[j];
  }
  plant::PlantState ps = plant::make_plant_state(pm, q0);

  runtime::ServoModel model{};
  auto data = std::make_unique<runtime::ServoData>();
  const app::AppOptions options{app::RobotId::kPuma560, spec.rate_Hz, 1, tools::shift::kShiftToolId};
  if (!app::build_servo_model(options, model)) {
    throw std::runtime_error("run_corner: no servo model at this rate");
  }
  runtime::servo_init(model, *data);

  const double dt_s = 1.0 / spec.rate_Hz;
  const auto period_ns = static_cast<std::uint64_t>(std::llround(kNsPerS * dt_s));
  const TorusGeometry torus = default_torus();
  const PatternCurves curves =
      pattern_curves(pattern_preset(static_cast<PatternPreset>(spec.preset), spec.lame_n));
  const Vec2 start = pattern_coords(torus, plant::handle_position_m(ps));
  const std::vector<Vec2> legs = corner_waypoints(spec);

  const double t_approach = kArm_s;
  const double t_hold = t_approach + approach_duration(legs, start);
  const double t_release = t_hold + spec.hold_s;
  const double t_end = t_release + spec.release_s;
  Window hold;
  Window release;
  double work_J = 0.0;  // the hand's work since the approach began
  double ke0_J = 0.0;   // the kinetic energy then
  wire::CommandFrame cmd{};
  std::uint32_t seq = 0;
  const auto n_steps = static_cast<std::uint64_t>(std::llround(t_end * spec.rate_Hz));
  for (std::uint64_t k = 0; k < n_steps; ++k) {
    const double t = static_cast<double>(k) * dt_s;
    // The hand: a spring-damper toward the reference on the surface while t in [approach, release).
    Eigen::Vector3d f_hand = Eigen::Vector3d::Zero();
    if (t >= t_approach && t < t_release) {
      const Eigen::Vector3d ref = surface_point(torus, reference_at(legs, start, t - t_approach));
      const Eigen::Vector3d v = ps.V_base_tool.head<3>();
      f_hand = spec.hand_stiffness_N_per_m * (ref - plant::handle_position_m(ps)) -
               spec.hand_damping_N_s_per_m * v;
    }
    wire::SensorFrame f;
    f.seq = ++seq;
    f.t_ns = kBootTime_ns + k * period_ns;
    f.n_joints = kJoints;
    f.valid = wire::kSensorValidPosition;
    f.din = wire::kDinDeadmanHeld;
    f.watchdog = wire::BoardWatchdog::kArmed;
    f.ft_status = wire::FtStatus::kOk;
    for (std::size_t j = 0; j < kJoints; ++j) {
      f.q_urad[j] = static_cast<std::int32_t>(std::lround(ps.q_rad[static_cast<Eigen::Index>(j)] * kMicroPerUnit));
    }
    const Eigen::Vector3d f_sensor = plant::sensor_pose(ps).R.transpose() * f_hand;
    for (std::size_t a = 0; a < 3; ++a) {
      f.force_sensor_mN[a] = static_cast<std::int32_t>(std::lround(f_sensor[static_cast<Eigen::Index>(a)] * kMilliPerUnit));
    }
    runtime::servo_step(model, *data, f, cmd);
    if (k == 0) {
      // Parameters after boot (the tool is selected with its defaults), then arm. Damping before
      // stiffness: every intermediate set must stay passive on its own (D > K T / 2).
      r.params_accepted =
          set_param(model, *data, tools::shift::kParamLameExponent, spec.lame_n) &&
          set_param(model, *data, tools::shift::kParamWallDamping_N_s_per_m,
                    spec.wall_damping_N_s_per_m) &&
          set_param(model, *data, tools::shift::kParamWallStiffness_N_per_m,
                    spec.wall_stiffness_N_per_m) &&
          set_param(model, *data, tools::shift::kParamPreset, spec.preset);
      if (!r.params_accepted && spec.past_guard) {
        force_params(*data, spec);
        r.forced = true;
      }
      send(model, *data, wire::ControlCommand::kArm);
    }
    r.faulted = r.faulted || data->supervisor.state == safety::SafetyState::kFault;
    r.max_penetration_m = std::max(
        r.max_penetration_m,
        data->tool.words[tools::shift::kShiftStatePenetration_um] * kMetresPerMicro);

    plant::PlantInput in;
    in.tau_motor_Nm = model::JointVector::Zero(static_cast<Eigen::Index>(kJoints));
    for (std::size_t j = 0; j < kJoints; ++j) {
      in.tau_motor_Nm[static_cast<Eigen::Index>(j)] = cmd.tau_uNm[j] / kMicroPerUnit;
    }
    in.F_ext.head<3>() = f_hand;
    in.wrench_frame = plant::WrenchFrame::kBase;
    const Eigen::Vector3d p_before = plant::handle_position_m(ps);
    plant::plant_step(pm, ps, in, dt_s);
    work_J += f_hand.dot(plant::handle_position_m(ps) - p_before);
    const double ke_J = plant::kinetic_energy_J(pm, ps);
    if (k + 1 == static_cast<std::uint64_t>(std::llround(t_approach * spec.rate_Hz))) {
      ke0_J = ke_J;
      work_J = 0.0;
    }

    const double t_next = t + dt_s;
    const Vec2 xy = pattern_coords(torus, plant::handle_position_m(ps));
    if (t_next >= t_hold + kSettle_s && t_next < t_release) {
      hold.add(t_next, xy);
    }
    if (t_next >= t_release + 0.5 * spec.release_s) {
      release.add(t_next, xy);
    }
    if (t_next >= t_approach) {
      r.energy_gain_J = std::max(r.energy_gain_J, ke_J - ke0_J - work_J);
      r.max_outside_m = std::max(r.max_outside_m, distance_outside(curves, xy));
    }
  }
  r.hold_amplitude_m = hold.amplitude();
  r.release_amplitude_m = release.amplitude();
  return r;
}

}  // namespace haptos::twins::shift
