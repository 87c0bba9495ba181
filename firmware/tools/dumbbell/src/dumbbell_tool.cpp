// The dumbbell tool's cycle (dumbbell_tool.hpp): admittance → dumbbell_step → computed torque.
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"


#include "haptos/fx/accum.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/robot/rotation_error.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::tools::dumbbell {
namespace {

using robot::QPos;

constexpr std::size_t kAxes = 3;
constexpr std::size_t kWheels = 2;
// Positions of the model's values in the tool's parameter table (dumbbell_tool.hpp).
constexpr std::size_t kShaftMassIndex = 3;
constexpr std::size_t kWheelMassIndex = 4;
constexpr std::size_t kShaftRadiusIndex = 5;
constexpr std::size_t kShaftLengthIndex = 6;
constexpr std::size_t kWheelRadiusIndex = 7;
constexpr std::size_t kGravityIndex = 8;
constexpr std::size_t kSurfaceZIndex = 9;
constexpr std::size_t kWheelsFreeIndex = 10;
constexpr std::size_t kBoxHalfIndex = 11;
constexpr std::size_t kBetaMaxIndex = 12;
constexpr std::size_t kSubstepsIndex = 13;
constexpr std::size_t kTrackingIndex = 14;
constexpr std::size_t kAngleMaxIndex = 15;

constexpr std::int32_t kMilliPerUnit = 1'000;
constexpr QGain kAngleWallStiffness = QGain::from_double(kAngleWallStiffness_Nm_per_rad);
constexpr QGain kAngleWallDamping = QGain::from_double(kAngleWallDamping_Nm_s_per_rad);
constexpr int kHalfAngleToAngle = 1;  // rotation_error gives sin(θ/2) k

// The tool's private memory, all zero when just selected, viewed in place in ToolState::memory
// through runtime::tool_memory<T> (as the torus, shift and coupling tools do). Its default member
// initialisers never run there: `initialized` = 0 is what a freshly selected tool reads, and the
// first cycle writes every field before it is used.
struct DumbbellToolMemory {
  std::int32_t initialized;
  fx::Quat q_centre;  // the angle wall's centre: the handle's unit quaternion at initialisation
  runtime::QFraction alpha;                       // the estimator's velocity low-pass coefficient
  fx::Vec<robot::kCartesianDim, robot::QVel> twist_lp;  // the desired twist through that low-pass
  DumbbellState db;
};

DumbbellToolMemory& dumbbell_memory(runtime::ToolState& state) {
  return runtime::tool_memory<DumbbellToolMemory>(state);
}

constexpr std::uint32_t kNsPerS = 1'000'000'000;

// The handle's measured twist J q̇ (base axes), the start of the desired twist's low-pass.
void start_twist_filter(const robot::RobotData& rd, std::uint32_t rate_Hz,
                        DumbbellToolMemory& mem) {
  mem.alpha = runtime::lowpass_alpha_cutoff(kNsPerS / rate_Hz, kEstimatorVelocityCutoff_mHz);
  for (std::size_t r = 0; r < robot::kCartesianDim; ++r) {
    fx::Accum<robot::QJac::kFracBits + robot::QJointVel::kFracBits> acc;
    for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
      acc.add_product(rd.J_base_tool(r, j), rd.qd[j]);
    }
    mem.twist_lp[r] = fx::round<robot::QVel>(acc);
  }
}

// v_lp += α (v_d - v_lp) for the six components, in place.
void filter_twist(robot::Vec3<robot::QVel>& v, robot::Vec3<robot::QVel>& w,
                  DumbbellToolMemory& mem) {
  for (std::size_t a = 0; a < kAxes; ++a) {
    mem.twist_lp[a] = runtime::lowpass_step(mem.twist_lp[a], v[a], mem.alpha);
    mem.twist_lp[kAxes + a] = runtime::lowpass_step(mem.twist_lp[kAxes + a], w[a], mem.alpha);
    v[a] = mem.twist_lp[a];
    w[a] = mem.twist_lp[kAxes + a];
  }
}

std::int32_t micro(fx::Q<28> x) { return safety::to_micro(x); }

void write_words(const DumbbellState& db,
                 const robot::Pose& T_target, const DumbbellWrench& wrench,
                 const TrackingError& err, runtime::ToolState& state) {
  auto& w = state.words;
  for (std::size_t a = 0; a < kAxes; ++a) {
    w[kWordHandle_um + a] = micro(T_target.p_m[a]);
    w[kWordEuler_urad + a] = micro(db.euler_rad[a]);
    w[kWordForce_mN + a] = safety::to_milli(wrench.f_N[a]);
    w[kWordMoment_uNm + a] = safety::to_micro(wrench.m_Nm[a]);
    w[kWordTrackingError_um + a] = micro(err.e_p_m[a]);
  }
  const bool rolling = db.contact == DumbbellContact::kRolling;
  const bool on[kWheels] = {rolling || db.contact == DumbbellContact::kWheel1,
                            rolling || db.contact == DumbbellContact::kWheel2};
  for (std::size_t i = 0; i < kWheels; ++i) {
    w[kWordWheelAngle_urad + i] = micro(db.wheel_rad[i]);
    w[kWordWheelSpin_urad_per_s + i] = safety::to_micro(db.wheel_spin_rad_per_s[i]);
    w[kWordContact + i] = on[i] ? 1 : 0;
    w[kWordNormalForce_mN + i] = safety::to_milli(db.normal_force_N[i]);
  }
  w[kWordRotationError_urad] = micro(fx::norm(err.e_rot_rad));
}

}  // namespace

DumbbellWire dumbbell_wire(
    const std::array<std::int32_t, runtime::kMaxToolParams>& params) noexcept {
  DumbbellWire w;
  w.shaft_mass_g = params[kShaftMassIndex];
  w.wheel1_mass_g = params[kWheelMassIndex];
  w.wheel2_mass_g = params[kWheelMassIndex];
  w.shaft_radius_mm = params[kShaftRadiusIndex];
  w.shaft_length_mm = params[kShaftLengthIndex];
  w.wheel_radius_mm = params[kWheelRadiusIndex];
  w.gravity_mm_per_s2 = params[kGravityIndex];
  w.surface_z_mm = params[kSurfaceZIndex];
  w.wheels_free = params[kWheelsFreeIndex];
  w.axle_axis = static_cast<std::int32_t>(AxleAxis::kHandleZ);
  w.box_half_mm = params[kBoxHalfIndex];
  w.beta_max_mrad = params[kBetaMaxIndex];
  w.substeps = params[kSubstepsIndex];
  return w;
}

robot::Vec3<QMomentNm> angle_wall_moment_Nm(const robot::Vec3<QPos>& theta_k,
                                            const robot::Vec3<QAngVel>& w_rad_per_s,
                                            QAngle theta_max_rad) noexcept {
  robot::Vec3<QMomentNm> m{};
  const QPos theta = fx::norm(theta_k);
  if (theta <= theta_max_rad) {
    return m;
  }
  robot::Vec3<QPos> k;
  for (std::size_t a = 0; a < kAxes; ++a) {
    k[a] = fx::div<QPos>(theta_k[a], theta);
  }
  // Outward speed ω·k; the damper only resists leaving (a wall never pulls the object in).
  const QAngVel outward = fx::max(fx::dot<QAngVel>(k, w_rad_per_s), QAngVel::zero());
  const QMomentNm push = fx::mul<QMomentNm>(kAngleWallStiffness, theta - theta_max_rad) +
                         fx::mul<QMomentNm>(kAngleWallDamping, outward);
  for (std::size_t a = 0; a < kAxes; ++a) {
    m[a] = -fx::mul<QMomentNm>(push, k[a]);
  }
  return m;
}

bool dumbbell_params_ok(const std::array<std::int32_t, runtime::kMaxToolParams>& params,
                        std::uint32_t rate_Hz) noexcept {
  static_cast<void>(rate_Hz);
  return dumbbell_wire_ok(dumbbell_wire(params));
}

void dumbbell_tool_step(const ToolInput& in, ToolState& state,
                        JointArray<QTorque>& tau_Nm) noexcept {
  if (in.robot == nullptr || in.robot_data == nullptr || in.rate_Hz == 0) {
    return;
  }
  DumbbellToolMemory& mem = dumbbell_memory(state);
  DumbbellState& db = mem.db;
  const DumbbellParams params = dumbbell_params(dumbbell_wire(state.params));
  const robot::RobotData& rd = *in.robot_data;
  const HandWrench hand = hand_wrench_base(in);

  static constexpr QForceN kForceDeadband = QForceN::from_double(kForceDeadband_N);
  static constexpr QMomentNm kMomentDeadband = QMomentNm::from_double(kMomentDeadband_Nm);
  DumbbellWrench wrench;
  wrench.f_N = deadband(fx::convert<QForceN>(hand.f_N), kForceDeadband);
  wrench.m_Nm = deadband(fx::convert<QMomentNm>(hand.m_Nm), kMomentDeadband);
  if (mem.initialized == 0 || !in.torque_on) {
    // Nobody feels the dumbbell: it rests on the measured handle (dumbbell_tool.hpp).
    dumbbell_init(params, rd.T_base_tool, db);
    mem.q_centre = fx::to_quaternion(dumbbell_handle_pose(params, db).R);
    start_twist_filter(rd, in.rate_Hz, mem);
    mem.initialized = 1;
  } else {
    const robot::Pose T_now = dumbbell_handle_pose(params, db);
    const fx::Vec3_Q30 e_half = robot::rotation_error(fx::to_quaternion(T_now.R), mem.q_centre);
    robot::Vec3<QPos> theta_k;
    for (std::size_t a = 0; a < kAxes; ++a) {
      theta_k[a] = fx::ldexp(fx::convert<QPos>(e_half[a]), kHalfAngleToAngle);
    }
    const DumbbellTwist twist = dumbbell_handle_twist(params, db);
    const QAngle theta_max = safety::from_wire<QAngle>(state.params[kAngleMaxIndex], kMilliPerUnit);
    wrench.m_Nm += angle_wall_moment_Nm(theta_k, twist.w_rad_per_s, theta_max);
    const QSeconds dt = fx::div<QSeconds>(fx::Q<0>::one(),
                                          fx::Q<0>::from_raw(static_cast<std::int32_t>(in.rate_Hz)));
    dumbbell_step(params, wrench, dt, db);
  }

  HandleTarget target;
  target.T_base_handle = dumbbell_handle_pose(params, db);
  const DumbbellTwist twist = dumbbell_handle_twist(params, db);
  const DumbbellAccel accel = dumbbell_handle_accel(params, db);
  target.v_m_per_s = fx::convert<robot::QVel>(twist.v_m_per_s);
  target.w_rad_per_s = fx::convert<robot::QVel>(twist.w_rad_per_s);
  target.v_ff_m_per_s = target.v_m_per_s;
  target.w_ff_rad_per_s = target.w_rad_per_s;
  filter_twist(target.v_m_per_s, target.w_rad_per_s, mem);
  target.a_m_per_s2 = accel.a_m_per_s2;
  target.alpha_rad_per_s2 = accel.alpha_rad_per_s2;

  const TrackingError err = computed_torque(in, tracking_gains(state.params[kTrackingIndex]),
                                            compensation_params(state.params), target, hand,
                                            tau_Nm);
  write_words(db, target.T_base_handle, wrench, err, state);
}

}  // namespace haptos::tools::dumbbell
