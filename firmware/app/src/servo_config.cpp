#include "haptos/app/servo_config.hpp"

#include <cstddef>

#include "haptos/robot/models.hpp"
#include "haptos/runtime/idle_tool.hpp"
#include "haptos/safety/safety_limits.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"
#include "haptos/tools/gravity_tool.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"
#include "haptos/tools/shift/shift_tool.hpp"
#include "haptos/tools/torus/torus_tool.hpp"
#include "haptos/tools/wall_tool.hpp"

namespace haptos::app {
namespace {

using robot::QJointPos;
using robot::QJointVel;
using robot::QPos;
using robot::QTorque;
using safety::QDampingGain;
using safety::QSingularity;
using safety::QSingularityGain;
using safety::QStiffness;
using safety::QTorqueRate;
using safety::SingularityMeasureId;

constexpr std::uint32_t kNsPerS = 1'000'000'000;

// --- joint limits (every robot) ------------------------------------------------------------------
// Hard limits are the URDF's; the repelling field starts this far inside them (5.7°), and its
// spring reaches half the joint's torque limit at the hard limit.
constexpr double kSoftMargin_rad = 0.1;
constexpr double kSoftFieldTorqueFraction = 0.5;
// The field's damper: its time constant with the spring, s (acts only inside the field).
constexpr double kSoftDampingTime_s = 0.02;
// A command may sweep the joint's full torque range in this time, no faster (100 ms: slower than
// any haptic transient the tools render, fast enough for a wall contact).
constexpr double kTorqueRiseTime_s = 0.1;
// Encoder plausibility: a step between two samples larger than the URDF velocity limit for this
// many periods is a glitch (the factor covers one lost frame and the estimator's lag).
constexpr std::uint32_t kEncoderStepPeriods = 4;

// --- timing ---------------------------------------------------------------------------------------
// Seed 000 §6.4: "the robot power is shut down when the variations [of the sampling time] become
// too large". A quarter period of deviation is tolerated (250 µs at 1 kHz: a SCHED_FIFO Linux
// process's worst wake-up latency stays below it; lockstep has none).
constexpr std::uint32_t kJitterFractionDenominator = 4;
// servo_step may use at most 80 % of the period (the rest is the board's I/O and telemetry).
constexpr std::uint32_t kComputePercent = 80;
constexpr std::uint32_t kPercent = 100;
// Seed 000 §6.4's watchdog: power off when the data flow stops; two missed cycles are tolerated,
// and at most two frames lost between fresh ones.
constexpr std::uint32_t kStaleCyclesMax = 2;
constexpr std::uint32_t kLostFramesMax = 2;
// No extra ramp on arming: the PUMA's brakes release with arm power (trc.md §5), so the first
// powered cycle must already hold the arm's weight. A 0.5 s ramp of the whole command (gravity
// included) let the arm fall 75 mm at the handle before the compensation caught it (HIL
// gravity-hold). The torque still ramps in through the torque-rate limit (full torque in
// kTorqueRiseTime_s): joint 2's 33 N·m of gravity arrive in about 30 ms, 0.4 mm of sag measured.
constexpr std::uint32_t kArmRamp_ns = 0;

// --- estimator ------------------------------------------------------------------------------------
// Velocity: a 20 Hz first-order low-pass after the difference (estimator.hpp), above the 5-10 Hz
// of voluntary hand motion (seed 000 §2: commands to a hand master at 5-10 Hz).
constexpr std::uint32_t kVelocityCutoff_mHz = 20'000;
// F/T: seed 000 §6.3's "first order digital filter" before the tools use the data. The seed gives
// no constant; 5 ms (a 32 Hz corner) keeps the 20-30 Hz the hand needs from force feedback.
constexpr std::uint32_t kFtTau_ns = 5'000'000;

// --- PUMA 560 geometry (ref robot-models.md §1.4, Corke's standard DH; singularity.hpp) -----------
// Shoulder offset d3 (a3 = 0.0203 m, d4 = 0.4318 m enter the elbow value below).
constexpr double kPumaD3_m = 0.15005;
// q3 where d4 cos q3 + a3 sin q3 = 0 in the joint's range [-3.93, 0.79] rad (singularity.hpp):
// -atan2(d4, a3) = -atan2(0.4318, 0.0203), the arm stretched.
constexpr double kPumaElbowStretched_rad = -1.5238184;
constexpr std::size_t kPumaWristJoint = 4;   // q5
constexpr std::size_t kPumaElbowJoint = 2;   // q3
constexpr std::size_t kPumaWristCentreLink = 4;  // link 5's origin: joints 4, 5, 6 axes meet there
// Margins: the wrist's |q5| and the elbow's distance in rad, the shoulder's radius in m. The
// field gains give a push of gain × (soft - hard) at the hard margin: 3 N·m on q5 (of 21 N·m),
// 7.5 N·m on q3 (of 90 N·m), 20 N·m·rad/m × the radius gradient on q2 (of 187 N·m).
constexpr double kWristSoft_rad = 0.2;
constexpr double kWristHard_rad = 0.05;
constexpr double kWristGain_Nm_per_rad = 20.0;
constexpr double kElbowSoft_rad = 0.2;
constexpr double kElbowHard_rad = 0.05;
constexpr double kElbowGain_Nm_per_rad = 50.0;
constexpr double kShoulderSoft_m = 0.15;
constexpr double kShoulderHard_m = 0.05;
constexpr double kShoulderGain_N = 200.0;
// Workspace box of the tool point, base frame (on the mounting surface, z up). The wrist centre
// reaches a2 + d4 = 0.864 m from the shoulder axis, the tool point 0.2125 m beyond it (flange
// 56.25 mm + handle 156.25 mm, puma560.drive.toml): 1.08 m. The box stops the handle 0.13 m short
// of that horizontally (the elbow field acts there anyway), above the pedestal's top plate
// region (z >= 0.2 m) and below 1.6 m.
constexpr double kPumaWorkspaceXYMax_m = 0.95;
constexpr double kPumaWorkspaceZMin_m = 0.2;
constexpr double kPumaWorkspaceZMax_m = 1.6;

// --- UR5e (ref robot-models.md §2; UR's DH: q5 = 0 wrist, q3 = 0 elbow singularities) -----------
constexpr std::size_t kUr5eWristJoint = 4;
constexpr std::size_t kUr5eElbowJoint = 2;
constexpr double kUr5eElbowStretched_rad = 0.0;
// Reach 0.85 m (UR5e data sheet) plus the handle: a 1 m box around the base.
constexpr double kUr5eWorkspaceMax_m = 1.0;

// In id order (tool.hpp's table; the CLI and the scenario parser list them this way).
constexpr runtime::ToolEntry kTools[] = {runtime::kIdleTool,
                                         tools::kGravityTool,
                                         tools::kWallTool,
                                         tools::torus::kTorusTool,
                                         tools::shift::kShiftTool,
                                         tools::dumbbell::kDumbbellTool,
                                         tools::kCouplingTool,
                                         tools::phantom::kPhantomFreeTool,
                                         tools::phantom::kPhantomContactTool,
                                         tools::phantom::kPhantomGuidanceTool};
constexpr runtime::ToolTable kToolTable{kTools, sizeof(kTools) / sizeof(kTools[0])};

const robot::RobotModel& robot_model(RobotId id) {
  switch (id) {
    case RobotId::kUr5e: return robot::models::kUr5e;
    case RobotId::kPhantom10a: return robot::models::kPhantom10a;
    case RobotId::kPuma560: break;
  }
  return robot::models::kPuma560;
}

safety::JointLimits joint_limits(const robot::JointModel& joint, const robot::DriveModel& drive,
                                 std::uint32_t rate_Hz) {
  static constexpr QJointPos kMargin = QJointPos::from_double(kSoftMargin_rad);
  static constexpr fx::Q<30> kFieldFraction = fx::Q<30>::from_double(kSoftFieldTorqueFraction);
  static constexpr fx::Q<30> kDampingTime = fx::Q<30>::from_double(kSoftDampingTime_s);
  static constexpr fx::Q<16> kRiseTime = fx::Q<16>::from_double(kTorqueRiseTime_s);
  safety::JointLimits l;
  l.q_hard_min_rad = joint.q_min;
  l.q_hard_max_rad = joint.q_max;
  l.q_soft_min_rad = joint.q_min + kMargin;
  l.q_soft_max_rad = joint.q_max - kMargin;
  const QTorque field_max = fx::mul<QTorque>(drive.torque_limit_Nm, kFieldFraction);
  l.soft_stiffness_Nm_per_rad = fx::div<QStiffness>(field_max, kMargin);
  l.soft_damping_Nm_s_per_rad = fx::mul<QDampingGain>(l.soft_stiffness_Nm_per_rad, kDampingTime);
  l.qd_max_rad_per_s = joint.qd_max;
  l.tau_max_Nm = drive.torque_limit_Nm;
  l.tau_rate_max_Nm_per_s = fx::div<QTorqueRate>(drive.torque_limit_Nm, kRiseTime);
  // qd_max T first: qd_max times the periods could leave Q24 (the PHANToM's 45.7 rad/s x 4).
  const auto rate = fx::Q<0>::from_raw(static_cast<std::int32_t>(rate_Hz));
  l.encoder_step_max_rad = fx::mul_int(fx::div<QJointPos>(joint.qd_max, rate),
                                       static_cast<std::int32_t>(kEncoderStepPeriods));
  return l;
}

safety::SingularityLimit singularity_limit(double soft, double hard, double gain) {
  return safety::SingularityLimit{QSingularity::from_double(soft), QSingularity::from_double(hard),
                                  QSingularityGain::from_double(gain)};
}

void set_box(safety::SafetyLimits& l, double x_max, double y_max, double z_min, double z_max) {
  l.workspace_checked = true;
  l.workspace_min_m = {{QPos::from_double(-x_max), QPos::from_double(-y_max),
                        QPos::from_double(z_min)}};
  l.workspace_max_m = {{QPos::from_double(x_max), QPos::from_double(y_max),
                        QPos::from_double(z_max)}};
}

void puma_geometry(runtime::ServoModel& m) {
  runtime::SingularityModel& s = m.singularities;
  s.wrist_joint = kPumaWristJoint;
  s.elbow_joint = kPumaElbowJoint;
  s.elbow_stretched_rad = QJointPos::from_double(kPumaElbowStretched_rad);
  s.shoulder = true;
  s.wrist_centre_link = kPumaWristCentreLink;
  s.shoulder_offset_m = QPos::from_double(kPumaD3_m);
  safety::SafetyLimits& l = m.limits;
  l.singularity[safety::index_of(SingularityMeasureId::kWrist)] =
      singularity_limit(kWristSoft_rad, kWristHard_rad, kWristGain_Nm_per_rad);
  l.singularity[safety::index_of(SingularityMeasureId::kElbow)] =
      singularity_limit(kElbowSoft_rad, kElbowHard_rad, kElbowGain_Nm_per_rad);
  l.singularity[safety::index_of(SingularityMeasureId::kShoulder)] =
      singularity_limit(kShoulderSoft_m, kShoulderHard_m, kShoulderGain_N);
  set_box(l, kPumaWorkspaceXYMax_m, kPumaWorkspaceXYMax_m, kPumaWorkspaceZMin_m,
          kPumaWorkspaceZMax_m);
  safety::set_ati_delta_ranges(l);
}

void ur5e_geometry(runtime::ServoModel& m) {
  runtime::SingularityModel& s = m.singularities;
  s.wrist_joint = kUr5eWristJoint;
  s.elbow_joint = kUr5eElbowJoint;
  s.elbow_stretched_rad = QJointPos::from_double(kUr5eElbowStretched_rad);
  safety::SafetyLimits& l = m.limits;
  l.singularity[safety::index_of(SingularityMeasureId::kWrist)] =
      singularity_limit(kWristSoft_rad, kWristHard_rad, kWristGain_Nm_per_rad);
  l.singularity[safety::index_of(SingularityMeasureId::kElbow)] =
      singularity_limit(kElbowSoft_rad, kElbowHard_rad, kElbowGain_Nm_per_rad);
  set_box(m.limits, kUr5eWorkspaceMax_m, kUr5eWorkspaceMax_m, -kUr5eWorkspaceMax_m,
          kUr5eWorkspaceMax_m);
  // The OptoForce HEX-E on the handle (seed 002 Table 5.1, boards/ft OptoSensitivity): its
  // nominal capacity per axis; the driver reports a channel at it as kSaturated (issue 8:
  // "OptoForce overload").
  static constexpr safety::QForceN kOptoForceMax_N = safety::QForceN::from_double(200.0);
  static constexpr safety::QMomentNm kOptoTorqueXYMax_Nm = safety::QMomentNm::from_double(10.0);
  static constexpr safety::QMomentNm kOptoTorqueZMax_Nm = safety::QMomentNm::from_double(6.5);
  l.ft_checked = true;
  l.ft_force_max_N = {{kOptoForceMax_N, kOptoForceMax_N, kOptoForceMax_N}};
  l.ft_torque_max_Nm = {{kOptoTorqueXYMax_Nm, kOptoTorqueXYMax_Nm, kOptoTorqueZMax_Nm}};
}

// The PHANToM 1.0A's own limits (tools/phantom/contact_tool.hpp: 6 N, devices.md §1.3). A tip
// force F gives |τ_j| <= F (l1 + l2) on every joint (the largest moment arm), so each joint's
// torque limit is min(drive, 6 N x 0.2794 m): 1.676 N·m on joint 1, the drives' 1.445 N·m on 2
// and 3. The torque may sweep that range in 10 ms (the PUMA's 100 ms would round a contact's
// onset and a 5-10 kHz texture's edges off; the PHANToM's cable drive has no gearbox to spare).
constexpr double kPhantomReach_m = tools::phantom::kL1_m + tools::phantom::kL2_m;
constexpr double kPhantomTorqueRiseTime_s = 0.01;
// The clip above is the vendor's force clamping (HD_MAX_FORCE_CLAMPING): a hand pressing harder
// than the device pushes back is clipped, not a fault. A tool asking a joint for more than twice
// its clip is an overload (HD_EXCEEDED_MAX_FORCE, devices.md §1.5): no contact the device renders
// at its 1000 N/m needs it held, so it is a runaway command, latched as kDeviceOverload once held
// longer than the torque's rise time (an impact's spike lasts less and is clipped anyway).
constexpr double kPhantomOverloadFactor = 2.0;

void phantom_limits(runtime::ServoModel& m) {
  static constexpr QTorque kForceTorque =
      QTorque::from_double(tools::phantom::kPhantomMaxForce_N * kPhantomReach_m);
  static constexpr fx::Q<16> kRiseTime = fx::Q<16>::from_double(kPhantomTorqueRiseTime_s);
  static constexpr fx::Q<16> kOverload = fx::Q<16>::from_double(kPhantomOverloadFactor);
  for (std::size_t j = 0; j < tools::phantom::kPhantomJoints; ++j) {
    safety::JointLimits& l = m.limits.joints[j];
    l.tau_max_Nm = fx::min(l.tau_max_Nm, kForceTorque);
    l.tau_rate_max_Nm_per_s = fx::div<QTorqueRate>(l.tau_max_Nm, kRiseTime);
    l.tau_overload_Nm = fx::mul<QTorque>(l.tau_max_Nm, kOverload);
  }
  static constexpr std::uint32_t kNsPerRise =
      static_cast<std::uint32_t>(kPhantomTorqueRiseTime_s * kNsPerS);
  m.limits.overload_cycles_max = m.limits.period_ns == 0U ? 0U : kNsPerRise / m.limits.period_ns;
  // Docking the stylus while the torque is on returns to idle (safety_limits.hpp).
  m.limits.inkwell_idles = true;
}

}  // namespace

const runtime::ToolTable& tool_table() noexcept { return kToolTable; }

bool build_servo_model(const AppOptions& options, runtime::ServoModel& model) noexcept {
  if (options.rate_Hz < rate_min_Hz(options.robot) || options.rate_Hz > kRateMax_Hz ||
      options.telemetry_decimation == 0U ||
      runtime::find_tool(kToolTable, options.tool_id) == kToolTable.count) {
    return false;
  }
  const robot::RobotModel& robot = robot_model(options.robot);
  const std::uint32_t period_ns = kNsPerS / options.rate_Hz;
  model = runtime::ServoModel{};
  model.robot = &robot;
  model.tools = kToolTable;
  model.initial_tool_id = options.tool_id;
  model.telemetry_decimation = options.telemetry_decimation;

  // Every board of these robots delivers joint angles (TRC: the wrist coupling is resolved on the
  // board, ref trc.md §3; RTDE: actual_q; PHANToM: its board): the encoder table stays unused.
  runtime::EstimatorModel& e = model.estimator;
  e.n_joints = robot.n_joints;
  e.rate_Hz = options.rate_Hz;
  e.velocity_alpha = runtime::lowpass_alpha_cutoff(period_ns, kVelocityCutoff_mHz);
  e.ft_alpha = runtime::lowpass_alpha_tau(period_ns, kFtTau_ns);

  safety::SafetyLimits& l = model.limits;
  l.n_joints = robot.n_joints;
  for (std::size_t j = 0; j < robot::kMaxJoints; ++j) {
    if (j >= robot.n_joints) {
      break;
    }
    l.joints[j] = joint_limits(robot.joints[j], robot.drives[j], options.rate_Hz);
  }
  l.period_ns = period_ns;
  l.period_jitter_max_ns = period_ns / kJitterFractionDenominator;
  l.compute_max_ns = period_ns / kPercent * kComputePercent;
  l.stale_cycles_max = kStaleCyclesMax;
  l.lost_frames_max = kLostFramesMax;
  l.arm_ramp_ns = kArmRamp_ns;

  switch (options.robot) {
    case RobotId::kPuma560: puma_geometry(model); break;
    case RobotId::kUr5e: ur5e_geometry(model); break;
    // The PHANToM 1.0A: 3 joints, no singularity inside its joint limits' box; joint limits and
    // the device's force and torque-rate limits.
    case RobotId::kPhantom10a: phantom_limits(model); break;
  }
  return true;
}

}  // namespace haptos::app
