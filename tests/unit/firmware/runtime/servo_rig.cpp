#include "servo_rig.hpp"

namespace haptos::runtime::testing {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

void constant_tool_step(const ToolInput& in, ToolState& state,
                        JointArray<QTorque>& tau_Nm) noexcept {
  // Its private memory counts the cycles since selection; the words report that count and what
  // the tool was told about the supervisor.
  ConstantToolMemory& memory = tool_memory<ConstantToolMemory>(state);
  ++memory.cycles_since_selected;
  state.words[kWordCycles] = static_cast<std::int32_t>(memory.cycles_since_selected);
  state.words[kWordTorqueOn] = in.torque_on ? 1 : 0;
  state.words[kWordWristField] = safety::to_micro(in.tau_field_Nm[kWristJoint]);
  QTorque tau = safety::from_wire<QTorque>(state.params[0], safety::kMicroPerUnit);
  if (state.params[1] != 0) {
    tau = QTorque::max() + QTorque::max();
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    tau_Nm[j] = tau;
  }
}

ServoModel make_model() {
  ServoModel m;
  m.estimator.n_joints = kJoints;
  m.estimator.rate_Hz = kRate_Hz;
  for (std::size_t j = 0; j < kJoints; ++j) {
    m.estimator.encoders[j] = encoder_calibration(kCountsPerMotorRev[j], kGear[j], 0.0);
  }
  m.estimator.velocity_alpha = lowpass_alpha_cutoff(kPeriod_ns, kVelocityCutoff_mHz);
  m.estimator.ft_alpha = lowpass_alpha_tau(kPeriod_ns, kFtTau_ns);

  safety::SafetyLimits& l = m.limits;
  l.n_joints = kJoints;
  for (std::size_t j = 0; j < kJoints; ++j) {
    safety::JointLimits& jl = l.joints[j];
    jl.q_soft_min_rad = QJointPos::from_double(-kSoftLimit_rad);
    jl.q_soft_max_rad = QJointPos::from_double(kSoftLimit_rad);
    jl.q_hard_min_rad = QJointPos::from_double(-kHardLimit_rad);
    jl.q_hard_max_rad = QJointPos::from_double(kHardLimit_rad);
    jl.soft_stiffness_Nm_per_rad = safety::QStiffness::from_double(kSoftStiffness_Nm_per_rad);
    jl.soft_damping_Nm_s_per_rad = safety::QDampingGain::from_double(kSoftDamping_Nm_s_per_rad);
    jl.qd_max_rad_per_s = QJointVel::from_double(kSpeedMax_rad_per_s);
    jl.tau_max_Nm = QTorque::from_double(kTorqueMax_Nm);
    jl.tau_rate_max_Nm_per_s = safety::QTorqueRate::from_double(kTorqueRateMax_Nm_per_s);
    jl.encoder_step_max_rad = QJointPos::from_double(kEncoderStepMax_rad);
  }
  l.period_ns = kPeriod_ns;
  l.period_jitter_max_ns = kJitterMax_ns;
  l.compute_max_ns = kComputeMax_ns;
  l.stale_cycles_max = kStaleMax;
  l.lost_frames_max = kLostMax;
  l.arm_ramp_ns = kArmRamp_ns;
  safety::set_ati_delta_ranges(l);
  l.singularity[safety::index_of(safety::SingularityMeasureId::kWrist)] = {
      safety::QSingularity::from_double(kSingularitySoft_rad),
      safety::QSingularity::from_double(kSingularityHard_rad),
      safety::QSingularityGain::from_double(kSingularityGain_Nm_per_rad)};

  m.tools = ToolTable{kTestTools, 2};
  m.initial_tool_id = kIdleToolId;
  m.singularities.wrist_joint = kWristJoint;
  m.telemetry_decimation = 1;
  return m;
}

double count_rad(std::size_t j) {
  return kTwoPi / (kCountsPerMotorRev[j] * std::fabs(kGear[j]));
}

Rig::Rig() {
  // Start away from the wrist singularity, inside every soft limit.
  q_rad[kWristJoint] = 1.0;
  servo_init(model, data);
}

void Rig::make_frame() {
  frame = wire::SensorFrame{};
  frame.seq = ++seq;
  t_ns += kPeriod_ns;
  frame.t_ns = t_ns;
  frame.n_joints = kJoints;
  frame.valid = wire::kSensorValidEncoder;
  frame.din = deadman ? wire::kDinDeadmanHeld : 0U;
  frame.ft_status = wire::FtStatus::kOk;
  frame.watchdog = wire::BoardWatchdog::kArmed;
  for (std::size_t j = 0; j < kJoints; ++j) {
    const double sign = kGear[j] < 0.0 ? -1.0 : 1.0;
    frame.enc_counts[j] = static_cast<std::int32_t>(std::lround(sign * q_rad[j] / count_rad(j)));
  }
}

const wire::CommandFrame& Rig::step() {
  make_frame();
  return step_frame();
}

const wire::CommandFrame& Rig::step_frame() {
  servo_step(model, data, frame, cmd);
  ++cycle;
  return cmd;
}

void Rig::control(wire::ControlCommand command, std::uint32_t fault_mask) {
  wire::ControlFrame c;
  c.command = command;
  c.fault_mask = fault_mask;
  handle_control(model, data, c);
}

void Rig::select_tool(std::uint16_t id) {
  wire::ControlFrame c;
  c.command = wire::ControlCommand::kSelectTool;
  c.tool_id = id;
  handle_control(model, data, c);
}

void Rig::set_param(std::uint16_t id, std::int32_t value) {
  wire::ControlFrame c;
  c.command = wire::ControlCommand::kSetParam;
  c.param_id = id;
  c.param_value = value;
  handle_control(model, data, c);
}

void Rig::arm_to_active() {
  step();  // boot -> idle
  control(wire::ControlCommand::kArm);
  for (std::uint32_t i = 0; i < kArmRampCycles; ++i) {
    step();
  }
}

std::vector<wire::EventFrame> Rig::events() {
  std::vector<wire::EventFrame> out;
  wire::EventFrame e;
  while (drain_event(data, e)) {
    out.push_back(e);
  }
  return out;
}

bool torque_off(const wire::CommandFrame& cmd) {
  bool zero = true;
  for (const std::int32_t tau : cmd.tau_uNm) {
    zero = zero && tau == 0;
  }
  return zero && cmd.mode == wire::CommandMode::kZeroTorque && cmd.amp_enable_mask == 0U &&
         cmd.brake_release_mask == 0U;
}

}  // namespace haptos::runtime::testing
