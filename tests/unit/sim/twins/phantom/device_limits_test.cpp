// The PHANToM 1.0A's own limits in the supervisor (issue 9: "the device's own limits as supervisor
// limits"; faults as in the runtime issue: latched with code and values, torque zero in the same
// cycle): the servo model's force clip and overload limit (servo_config.cpp), the overload fault
// (safety::FaultCode::kDeviceOverload) and the inkwell rule (SafetyLimits::inkwell_idles), on the
// supervisor alone with the limits build_servo_model gives the phantom10a.
#include <gtest/gtest.h>

#include "haptos/app/servo_config.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/tools/phantom/contact_tool.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"

namespace haptos::test::phantom {
namespace {

namespace tp = tools::phantom;
namespace tw = twins::phantom;
using safety::FaultCode;
using safety::SafetyState;

constexpr std::size_t kJoint2 = 1;
// Torques in Q format round to 1e-6 N·m (µN·m on the wire): well under any margin here.
constexpr double kTorqueTol_Nm = 1e-5;

runtime::ServoModel phantom_model() {
  app::AppOptions o;
  o.robot = app::RobotId::kPhantom10a;
  o.tool_id = tp::kPhantomContactToolId;
  runtime::ServoModel m;
  EXPECT_TRUE(app::build_servo_model(o, m));
  return m;
}

// A supervisor driven to active with the dead-man held, stylus out of the well.
struct Sup {
  const safety::SafetyLimits& limits;
  safety::SupervisorData data{};
  safety::SupervisorInput in{};
  wire::CommandFrame cmd{};

  explicit Sup(const safety::SafetyLimits& l) : limits(l) {
    in.n_joints = l.n_joints;
    in.fresh = true;
    in.din = wire::kDinDeadmanHeld;
    step({});
    safety::supervisor_request(data, safety::Request::kArm);
    for (int k = 0; k < 1000 && data.state != SafetyState::kActive; ++k) {
      step({});
    }
  }
  void step(const safety::JointArray<safety::QTorque>& tau) {
    ++in.cycle;
    safety::supervisor_step(limits, data, in, tau, cmd);
  }
  [[nodiscard]] const safety::EventRecord* last_event(std::uint16_t code) const {
    const safety::EventRecord* found = nullptr;
    for (std::size_t i = 0; i < data.log.count; ++i) {
      const safety::EventRecord& r =
          data.log.records[(data.log.head + i) % safety::kEventLogCapacity];
      if (r.code == code) found = &r;
    }
    return found;
  }
};

safety::JointArray<safety::QTorque> on_joint2(double tau_Nm) {
  safety::JointArray<safety::QTorque> tau{};
  tau[kJoint2] = safety::QTorque::from_double(tau_Nm);
  return tau;
}

TEST(PhantomDeviceLimits, ServoModelCarriesTheForceClipAndTheOverloadLimit) {
  const runtime::ServoModel m = phantom_model();
  for (std::size_t j = 0; j < tp::kPhantomJoints; ++j) {
    const double clip = m.limits.joints[j].tau_max_Nm.to_double();
    // 6 N at the largest moment arm (l1 + l2), or the drive's own limit where it is lower.
    EXPECT_LE(clip, tp::kPhantomMaxForce_N * (tw::kL1_m + tw::kL2_m) + kTorqueTol_Nm) << j;
    EXPECT_NEAR(m.limits.joints[j].tau_overload_Nm.to_double(), 2.0 * clip, kTorqueTol_Nm) << j;
  }
  EXPECT_TRUE(m.limits.inkwell_idles);
  // Held past the limit for the torque's 10 ms rise time: 10 cycles at 1 kHz.
  EXPECT_EQ(m.limits.overload_cycles_max, 10U);
}

TEST(PhantomDeviceLimits, AnOverloadSpikeShorterThanTheRiseTimeIsClippedNotLatched) {
  const runtime::ServoModel m = phantom_model();
  Sup sup(m.limits);
  ASSERT_EQ(sup.data.state, SafetyState::kActive);
  const double limit = m.limits.joints[kJoint2].tau_overload_Nm.to_double();
  for (std::uint32_t k = 0; k < m.limits.overload_cycles_max; ++k) {
    sup.step(on_joint2(2.0 * limit));
  }
  sup.step(on_joint2(0.2));
  EXPECT_EQ(sup.data.state, SafetyState::kActive);
  EXPECT_FALSE(sup.data.latched.any());
}

TEST(PhantomDeviceLimits, ACommandBetweenClipAndOverloadIsClippedNotLatched) {
  const runtime::ServoModel m = phantom_model();
  Sup sup(m.limits);
  ASSERT_EQ(sup.data.state, SafetyState::kActive);
  const double clip = m.limits.joints[kJoint2].tau_max_Nm.to_double();
  // Held for 50 ms: the rate limit lets the output reach the clip (full range in 10 ms).
  for (int k = 0; k < 50; ++k) {
    sup.step(on_joint2(1.5 * clip));
  }
  EXPECT_EQ(sup.data.state, SafetyState::kActive);
  EXPECT_FALSE(sup.data.latched.any());
  EXPECT_NEAR(sup.cmd.tau_uNm[kJoint2] * 1e-6, clip, kTorqueTol_Nm);
}

TEST(PhantomDeviceLimits, OverloadLatchesWithCodeAndValuesAndZeroTorqueInThatCycle) {
  const runtime::ServoModel m = phantom_model();
  Sup sup(m.limits);
  ASSERT_EQ(sup.data.state, SafetyState::kActive);
  const double limit = m.limits.joints[kJoint2].tau_overload_Nm.to_double();
  sup.step(on_joint2(0.5 * limit));
  ASSERT_NE(sup.cmd.tau_uNm[kJoint2], 0);
  const double asked_Nm = limit + 0.01;
  for (std::uint32_t k = 0; k < m.limits.overload_cycles_max; ++k) {
    sup.step(on_joint2(asked_Nm));
    ASSERT_EQ(sup.data.state, SafetyState::kActive) << k;
  }
  sup.step(on_joint2(asked_Nm));
  EXPECT_EQ(sup.data.state, SafetyState::kFault);
  EXPECT_TRUE(sup.data.latched.test(FaultCode::kDeviceOverload));
  EXPECT_EQ(sup.cmd.mode, wire::CommandMode::kZeroTorque);
  EXPECT_EQ(sup.cmd.amp_enable_mask, 0U);
  for (std::size_t j = 0; j < tp::kPhantomJoints; ++j) {
    EXPECT_EQ(sup.cmd.tau_uNm[j], 0) << j;
  }
  const safety::EventRecord* e =
      sup.last_event(static_cast<std::uint16_t>(FaultCode::kDeviceOverload));
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->severity, wire::Severity::kFault);
  ASSERT_EQ(e->n_values, 3U);
  EXPECT_EQ(e->values[0], static_cast<std::int32_t>(kJoint2));
  EXPECT_NEAR(e->values[1] * 1e-6, asked_Nm, kTorqueTol_Nm);
  EXPECT_NEAR(e->values[2] * 1e-6, limit, kTorqueTol_Nm);
  EXPECT_EQ(e->units[1], wire::WireUnit::uNm);
}

TEST(PhantomDeviceLimits, DockingWhileActiveGoesIdleInThatCycleAndBlocksArming) {
  const runtime::ServoModel m = phantom_model();
  Sup sup(m.limits);
  ASSERT_EQ(sup.data.state, SafetyState::kActive);
  sup.step(on_joint2(0.2));
  ASSERT_NE(sup.cmd.tau_uNm[kJoint2], 0);
  sup.in.din = wire::kDinDeadmanHeld | wire::kDinInkwellClosed;
  sup.step(on_joint2(0.2));
  EXPECT_EQ(sup.data.state, SafetyState::kIdle);
  EXPECT_EQ(sup.cmd.mode, wire::CommandMode::kZeroTorque);
  EXPECT_EQ(sup.cmd.tau_uNm[kJoint2], 0);
  EXPECT_FALSE(sup.data.latched.any());
  const safety::EventRecord* e =
      sup.last_event(static_cast<std::uint16_t>(safety::InfoCode::kInkwellDocked));
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->cycle, sup.in.cycle);
  // Docked: an Arm request is ignored; out of the well it arms again.
  safety::supervisor_request(sup.data, safety::Request::kArm);
  sup.step({});
  EXPECT_EQ(sup.data.state, SafetyState::kIdle);
  sup.in.din = wire::kDinDeadmanHeld;
  safety::supervisor_request(sup.data, safety::Request::kArm);
  sup.step({});
  EXPECT_TRUE(safety::torque_enabled(sup.data.state));
}

TEST(PhantomDeviceLimits, TheInkwellRuleIsOffForRobotsWithoutAWell) {
  app::AppOptions o;
  o.robot = app::RobotId::kPuma560;
  runtime::ServoModel m;
  ASSERT_TRUE(app::build_servo_model(o, m));
  EXPECT_FALSE(m.limits.inkwell_idles);
  for (std::size_t j = 0; j < m.limits.n_joints; ++j) {
    EXPECT_EQ(m.limits.joints[j].tau_overload_Nm.raw, 0) << j;
  }
}

}  // namespace
}  // namespace haptos::test::phantom
