// The supervisor on its own: the checks that need a caller's geometry (workspace box), the
// command shaping (soft-limit field direction, saturation, rate limit) and the event log's ring.
#include <gtest/gtest.h>

#include "haptos/safety/command_shaping.hpp"
#include "haptos/safety/event_log.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::safety {
namespace {

constexpr std::size_t kJoints = 2;
constexpr std::uint32_t kPeriod_ns = 1'000'000;

SafetyLimits limits() {
  SafetyLimits l;
  l.n_joints = kJoints;
  for (JointLimits& j : l.joints) {
    j.q_soft_min_rad = QJointPos::from_double(-1.0);
    j.q_soft_max_rad = QJointPos::from_double(1.0);
    j.q_hard_min_rad = QJointPos::from_double(-1.5);
    j.q_hard_max_rad = QJointPos::from_double(1.5);
    j.soft_stiffness_Nm_per_rad = QStiffness::from_double(100.0);
    j.soft_damping_Nm_s_per_rad = QDampingGain::from_double(5.0);
    j.qd_max_rad_per_s = QJointVel::from_double(3.0);
    j.tau_max_Nm = QTorque::from_double(10.0);
    j.tau_rate_max_Nm_per_s = QTorqueRate::from_double(500.0);
    j.encoder_step_max_rad = QJointPos::from_double(0.01);
  }
  l.period_ns = kPeriod_ns;
  l.period_jitter_max_ns = kPeriod_ns / 10;
  l.compute_max_ns = kPeriod_ns;
  l.stale_cycles_max = 1;
  l.arm_ramp_ns = 0;
  l.workspace_min_m = {{QPos::from_double(-0.5), QPos::from_double(-0.5), QPos::from_double(0.0)}};
  l.workspace_max_m = {{QPos::from_double(0.5), QPos::from_double(0.5), QPos::from_double(1.0)}};
  return l;
}

SupervisorInput good_input(std::uint64_t cycle) {
  SupervisorInput in;
  in.cycle = cycle;
  in.fresh = true;
  in.period_ns = cycle == 0 ? 0U : kPeriod_ns;
  in.din = wire::kDinDeadmanHeld;
  in.watchdog = wire::BoardWatchdog::kArmed;
  in.n_joints = kJoints;
  in.workspace_checked = true;
  in.p_base_tool_m = {{QPos::from_double(0.1), QPos::zero(), QPos::from_double(0.5)}};
  return in;
}

// Boot, then arm: with no ramp configured the supervisor is active after cycle 1.
void arm_to_active(const SafetyLimits& l, SupervisorData& d, wire::CommandFrame& cmd) {
  const JointArray<QTorque> none{};
  supervisor_step(l, d, good_input(0), none, cmd);
  supervisor_request(d, Request::kArm);
  supervisor_step(l, d, good_input(1), none, cmd);
}

TEST(Supervisor, WorkspaceBoxTripsWhenTheToolLeavesIt) {
  const SafetyLimits l = limits();
  SupervisorData d;
  wire::CommandFrame cmd;
  const JointArray<QTorque> tau{};
  supervisor_step(l, d, good_input(0), tau, cmd);
  supervisor_request(d, Request::kArm);
  supervisor_step(l, d, good_input(1), tau, cmd);
  ASSERT_EQ(d.state, SafetyState::kActive);  // no ramp configured
  SupervisorInput out = good_input(2);
  out.p_base_tool_m[2] = QPos::from_double(-0.01);
  supervisor_step(l, d, out, tau, cmd);
  EXPECT_EQ(d.state, SafetyState::kFault);
  EXPECT_TRUE(d.latched.test(FaultCode::kWorkspace));
  EXPECT_EQ(cmd.mode, wire::CommandMode::kZeroTorque);
  EXPECT_EQ(cmd.amp_enable_mask, 0U);
  EventRecord r;
  bool found = false;
  while (pop_event(d.log, r)) {
    if (r.code == static_cast<std::uint16_t>(FaultCode::kWorkspace)) {
      found = true;
      EXPECT_EQ(r.values[0], 2);          // axis z
      EXPECT_EQ(r.values[1], -10'000);    // µm
      EXPECT_EQ(r.units[1], wire::WireUnit::um);
    }
  }
  EXPECT_TRUE(found);
}

// A servo_step slower than its budget faults where compute time is real time, and not where the
// simulator owns the clock (compute_checked off, as haptos-fw sets it in lockstep).
TEST(Supervisor, ComputeOverrunTripsOnlyWhereItIsChecked) {
  for (const bool checked : {true, false}) {
    SafetyLimits l = limits();
    l.compute_checked = checked;
    SupervisorData d;
    wire::CommandFrame cmd;
    const JointArray<QTorque> tau{};
    supervisor_step(l, d, good_input(0), tau, cmd);
    supervisor_request(d, Request::kArm);
    supervisor_step(l, d, good_input(1), tau, cmd);
    ASSERT_EQ(d.state, SafetyState::kActive);
    SupervisorInput slow = good_input(2);
    slow.compute_ns = l.compute_max_ns + 1U;
    supervisor_step(l, d, slow, tau, cmd);
    EXPECT_EQ(d.latched.test(FaultCode::kCycleOverrun), checked);
    EXPECT_EQ(d.state, checked ? SafetyState::kFault : SafetyState::kActive);
    EXPECT_EQ(cmd.amp_enable_mask == 0U, checked);
  }
}

TEST(CommandShaping, SoftLimitFieldOnlyEverPushesBackIntoTheRange) {
  const JointLimits j = limits().joints[0];
  const QJointVel still{};
  // Above the soft max: negative; below the soft min: positive; between: zero.
  EXPECT_NEAR(soft_limit_torque(j, QJointPos::from_double(1.1), still).to_double(), -10.0, 1e-5);
  EXPECT_NEAR(soft_limit_torque(j, QJointPos::from_double(-1.1), still).to_double(), 10.0, 1e-5);
  EXPECT_EQ(soft_limit_torque(j, QJointPos::from_double(0.9), still), QTorque::zero());
  // Moving further in: the damper adds to the push back.
  EXPECT_LT(soft_limit_torque(j, QJointPos::from_double(1.1), QJointVel::from_double(1.0)).to_double(),
            -10.0);
  // Leaving fast: the damper may weaken the field but never pull toward the limit.
  EXPECT_EQ(soft_limit_torque(j, QJointPos::from_double(1.01), QJointVel::from_double(-2.0)),
            QTorque::zero());
  EXPECT_EQ(soft_limit_torque(j, QJointPos::from_double(-1.01), QJointVel::from_double(2.0)),
            QTorque::zero());
}

TEST(CommandShaping, SaturationThenRateLimit) {
  const SafetyLimits l = limits();
  JointArray<QTorque> last{};
  JointArray<QTorque> want{};
  want[0] = QTorque::from_double(30.0);
  want[1] = QTorque::from_double(-0.2);
  // 500 N·m/s at 1 kHz: 0.5 N·m per cycle.
  const JointArray<QTorque> first = saturate_and_rate_limit(l, want, last);
  EXPECT_NEAR(first[0].to_double(), 0.5, 1e-5);
  EXPECT_NEAR(first[1].to_double(), -0.2, 1e-5);
  last = first;
  for (int k = 0; k < 40; ++k) {
    last = saturate_and_rate_limit(l, want, last);
  }
  EXPECT_NEAR(last[0].to_double(), 10.0, 1e-5);  // saturated at tau_max
}

// The fields servo_step hands to the tool (ToolInput::tau_field_Nm) are exactly what the
// supervisor adds: each joint's soft-limit field plus the singularity fields.
TEST(CommandShaping, FieldTorqueIsTheSoftLimitPlusTheSingularityFields) {
  SafetyLimits l = limits();
  SingularityLimit& wrist = l.singularity[index_of(SingularityMeasureId::kWrist)];
  wrist.soft = QSingularity::from_double(0.2);
  wrist.hard = QSingularity::from_double(0.05);
  wrist.gain_Nm = QSingularityGain::from_double(20.0);
  SupervisorInput in = good_input(1);
  in.q_rad[0] = QJointPos::from_double(1.05);  // 0.05 rad past the soft max
  in.qd_rad_per_s[0] = QJointVel::from_double(0.1);
  SingularityMeasure& m = in.singularity.measures[index_of(SingularityMeasureId::kWrist)];
  m.enabled = true;
  m.value = QSingularity::from_double(0.1);
  m.gradient_per_rad[1] = QSingularity::one();
  const JointArray<QTorque> field = field_torque(l, in);
  // Joint 0: -100 N·m/rad x 0.05 rad - 5 N·m·s/rad x 0.1 rad/s; joint 1: 20 x (0.2 - 0.1) x 1.
  constexpr double kTol_Nm = 1e-5;  // a few Q19 LSBs (1.9e-6 N·m) of the products
  EXPECT_NEAR(field[0].to_double(), -5.5, kTol_Nm);
  EXPECT_NEAR(field[1].to_double(), 2.0, kTol_Nm);
  const JointArray<QTorque> sing = singularity_torque(l, in.singularity);
  for (std::size_t j = 0; j < kJoints; ++j) {
    EXPECT_EQ(field[j], sing[j] + soft_limit_torque(l.joints[j], in.q_rad[j], in.qd_rad_per_s[j]));
  }
}

// Active, no ramp: the command is the tool's torque plus the field, the field added once (a tool
// that knows the field must not add it; the supervisor does).
TEST(Supervisor, CommandIsTheToolTorquePlusTheFieldOnce) {
  const SafetyLimits l = limits();
  SupervisorData d;
  wire::CommandFrame cmd;
  JointArray<QTorque> tau{};
  arm_to_active(l, d, cmd);
  ASSERT_EQ(d.state, SafetyState::kActive);
  SupervisorInput in = good_input(2);
  in.q_rad[0] = QJointPos::from_double(1.002);  // field -0.2 N·m: inside one cycle's rate limit
  tau[0] = QTorque::from_double(0.1);
  supervisor_step(l, d, in, tau, cmd);
  const JointArray<QTorque> field = field_torque(l, in);
  EXPECT_EQ(cmd.tau_uNm[0], to_micro(tau[0] + field[0]));
  EXPECT_NEAR(cmd.tau_uNm[0] * 1e-6, -0.1, 1e-5);
}

// The overload check names the first joint over its limit and counts consecutive cycles.
TEST(Supervisor, OverloadNamesTheFirstJointOver) {
  SafetyLimits l = limits();
  l.overload_cycles_max = 1;
  for (JointLimits& j : l.joints) {
    j.tau_overload_Nm = QTorque::from_double(1.0);
  }
  SupervisorData d;
  wire::CommandFrame cmd;
  JointArray<QTorque> tau{};
  arm_to_active(l, d, cmd);
  ASSERT_EQ(d.state, SafetyState::kActive);
  tau[0] = QTorque::from_double(2.0);
  tau[1] = QTorque::from_double(3.0);
  supervisor_step(l, d, good_input(2), tau, cmd);
  EXPECT_EQ(d.state, SafetyState::kActive);  // one cycle over: not yet
  supervisor_step(l, d, good_input(3), tau, cmd);
  EXPECT_EQ(d.state, SafetyState::kFault);
  EventRecord r;
  bool found = false;
  while (pop_event(d.log, r)) {
    if (r.code == static_cast<std::uint16_t>(FaultCode::kDeviceOverload)) {
      found = true;
      EXPECT_EQ(r.values[0], 0);          // joint 0, the first over
      EXPECT_EQ(r.values[1], 2'000'000);  // µN·m
    }
  }
  EXPECT_TRUE(found);
}

TEST(EventLog, OverwritesTheOldestWhenFullAndCountsTheLoss) {
  EventLog log;
  for (std::size_t i = 0; i < kEventLogCapacity + 3; ++i) {
    EventRecord r;
    r.cycle = i;
    log_event(log, r);
  }
  EXPECT_EQ(log.dropped, 3U);
  EventRecord r;
  ASSERT_TRUE(pop_event(log, r));
  EXPECT_EQ(r.cycle, 3U);
  std::size_t n = 1;
  while (pop_event(log, r)) {
    ++n;
  }
  EXPECT_EQ(n, kEventLogCapacity);
  EXPECT_EQ(r.cycle, kEventLogCapacity + 2);
}

}  // namespace
}  // namespace haptos::safety
