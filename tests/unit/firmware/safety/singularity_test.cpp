// The singularity measures on their own and through the supervisor, time-stepped: each measure
// moves from free space into its soft margin (the repelling field, exactly gain (soft - σ) ∂σ/∂q)
// and below its hard margin (a latched kSingularity naming the measure, zero torque and amps off
// in that same cycle). A 6-joint supervisor at 1 kHz with no ramp and generous torque limits, so
// the command is the field itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "haptos/safety/command_shaping.hpp"
#include "haptos/safety/event_log.hpp"
#include "haptos/safety/singularity.hpp"
#include "haptos/safety/supervisor.hpp"

namespace haptos::safety {
namespace {

constexpr std::size_t kJoints = 6;
constexpr std::uint32_t kPeriod_ns = 1'000'000;
constexpr double kSoft = 0.2;
constexpr double kHard = 0.05;
constexpr double kGain = 20.0;
constexpr double kPi = 3.141592653589793;
// Torque tolerance: the field is two Q roundings (Q19 push, Q19 product) of values below 10 N·m,
// plus the wire's 1 µN·m: 5 µN·m covers it.
constexpr double kTorqueTol_Nm = 5e-6;
// Measures: one Q24 rounding of a Q28 value (6e-8) plus the sqrt's rounding: 1e-7.
constexpr double kMeasureTol = 1e-7;

SafetyLimits limits() {
  SafetyLimits l;
  l.n_joints = kJoints;
  for (JointLimits& j : l.joints) {
    j.q_soft_min_rad = QJointPos::from_double(-7.0);
    j.q_soft_max_rad = QJointPos::from_double(7.0);
    j.q_hard_min_rad = QJointPos::from_double(-7.5);
    j.q_hard_max_rad = QJointPos::from_double(7.5);
    j.qd_max_rad_per_s = QJointVel::from_double(100.0);
    j.tau_max_Nm = QTorque::from_double(1000.0);
    j.tau_rate_max_Nm_per_s = QTorqueRate::from_double(30000.0);
    j.encoder_step_max_rad = QJointPos::from_double(1.0);
  }
  l.period_ns = kPeriod_ns;
  l.period_jitter_max_ns = kPeriod_ns / 10;
  l.compute_max_ns = kPeriod_ns;
  l.stale_cycles_max = 1;
  l.arm_ramp_ns = 0;
  for (SingularityLimit& s : l.singularity) {
    s = {QSingularity::from_double(kSoft), QSingularity::from_double(kHard),
         QSingularityGain::from_double(kGain)};
  }
  return l;
}

SupervisorInput input(std::uint64_t cycle) {
  SupervisorInput in;
  in.cycle = cycle;
  in.fresh = true;
  in.period_ns = cycle == 0 ? 0U : kPeriod_ns;
  in.din = wire::kDinDeadmanHeld;
  in.watchdog = wire::BoardWatchdog::kArmed;
  in.n_joints = kJoints;
  return in;
}

double tau_Nm(const wire::CommandFrame& cmd, std::size_t j) { return cmd.tau_uNm[j] * 1e-6; }

// Steps one measure from σ = 0.3 down by 1 mrad (or mm) per cycle until it faults; checks the
// field every cycle and the fault's cycle. `make` gives the measure at a value.
template <typename MakeMeasure>
void run_scenario(SingularityMeasureId id, std::size_t joint, MakeMeasure make) {
  const SafetyLimits l = limits();
  SupervisorData d;
  wire::CommandFrame cmd;
  const JointArray<QTorque> tau_tool{};
  supervisor_step(l, d, input(0), tau_tool, cmd);
  supervisor_request(d, Request::kArm);
  supervisor_step(l, d, input(1), tau_tool, cmd);
  ASSERT_EQ(d.state, SafetyState::kActive);
  constexpr double kStart = 0.3;
  constexpr double kStep = 1e-3;
  constexpr int kCycles = 400;
  bool faulted = false;
  for (int k = 0; k < kCycles && !faulted; ++k) {
    const double sigma = kStart - k * kStep;
    SupervisorInput in = input(2 + static_cast<std::uint64_t>(k));
    in.singularity.measures[index_of(id)] = make(sigma);
    const double value = in.singularity.measures[index_of(id)].value.to_double();
    ASSERT_NEAR(value, sigma, kMeasureTol) << "k=" << k;
    const double grad = in.singularity.measures[index_of(id)].gradient_per_rad[joint].to_double();
    supervisor_step(l, d, in, tau_tool, cmd);
    if (value < kHard) {
      faulted = true;
      EXPECT_EQ(d.state, SafetyState::kFault);
      EXPECT_TRUE(d.latched.test(FaultCode::kSingularity));
      EXPECT_EQ(cmd.mode, wire::CommandMode::kZeroTorque);
      EXPECT_EQ(cmd.amp_enable_mask, 0U);
      for (std::size_t j = 0; j < kJoints; ++j) {
        EXPECT_EQ(cmd.tau_uNm[j], 0) << "joint " << j;
      }
      break;
    }
    ASSERT_EQ(d.state, SafetyState::kActive) << "sigma " << sigma;
    const double expected = value < kSoft ? kGain * (kSoft - value) * grad : 0.0;
    EXPECT_NEAR(tau_Nm(cmd, joint), expected, kTorqueTol_Nm) << "sigma " << sigma;
  }
  ASSERT_TRUE(faulted);
  // The fault record says which measure, its value and the margin.
  EventRecord r;
  bool found = false;
  while (pop_event(d.log, r)) {
    if (r.code == static_cast<std::uint16_t>(FaultCode::kSingularity)) {
      found = true;
      EXPECT_EQ(r.values[0], static_cast<std::int32_t>(index_of(id)));
      EXPECT_LT(r.values[1], r.values[2]);
      EXPECT_EQ(r.values[2], QSingularity::from_double(kHard).raw);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Singularity, WristFieldThenFault) {
  constexpr std::size_t kJoint = 4;
  run_scenario(SingularityMeasureId::kWrist, kJoint, [](double sigma) {
    JointArray<QJointPos> q{};
    q[kJoint] = QJointPos::from_double(-sigma);  // the negative side: the field pushes q5 down
    const SingularityMeasure m = wrist_singularity(q, kJoint);
    EXPECT_EQ(m.gradient_per_rad[kJoint].to_double(), -1.0);
    return m;
  });
}

TEST(Singularity, ElbowFieldThenFaultOnBothSidesOfTheStretchedArm) {
  constexpr std::size_t kJoint = 2;
  constexpr double kStretched = -1.5238184;
  // Approach from above q3_s, and the folded branch q3_s + π from below (one shift by π).
  for (const double side : {1.0, -1.0}) {
    const double base = side > 0 ? kStretched : kStretched + kPi;
    run_scenario(SingularityMeasureId::kElbow, kJoint, [&](double sigma) {
      JointArray<QJointPos> q{};
      q[kJoint] = QJointPos::from_double(base + side * sigma);
      const SingularityMeasure m =
          elbow_singularity(q, kJoint, QJointPos::from_double(kStretched));
      EXPECT_EQ(m.gradient_per_rad[kJoint].to_double(), side);
      return m;
    });
  }
}

TEST(Singularity, ShoulderFieldThenFault) {
  // A wrist centre at in-plane radius σ beside an offset d = 0.15 m, moving radially with
  // ∂r/∂q2 = 0.5 m/rad: the gradient (x ∂x + y ∂y) / r must come out 0.5.
  constexpr std::size_t kJoint = 1;
  constexpr double kOffset_m = 0.15005;
  constexpr double kDrDq_m_per_rad = 0.5;
  constexpr double kGradTol = 2e-6;  // Q24 division of Q28 products of values below 1
  run_scenario(SingularityMeasureId::kShoulder, kJoint, [&](double sigma) {
    // Point (d, r, z): ρ² = d² + r²; moving along y.
    const fx::Vec<3, QPos> p{{QPos::from_double(kOffset_m), QPos::from_double(sigma),
                              QPos::from_double(0.9)}};
    std::array<fx::Vec<3, QPos>, kMaxJoints> dp{};
    dp[kJoint][1] = QPos::from_double(kDrDq_m_per_rad);
    const SingularityMeasure m =
        shoulder_singularity(p, dp, kJoints, QPos::from_double(kOffset_m));
    EXPECT_NEAR(m.gradient_per_rad[kJoint].to_double(), kDrDq_m_per_rad, kGradTol);
    return m;
  });
}

TEST(Singularity, DisabledMeasuresNeitherPushNorFault) {
  const SafetyLimits l = limits();
  SingularityInput s;
  s.measures[index_of(SingularityMeasureId::kWrist)].value = QSingularity::zero();
  s.measures[index_of(SingularityMeasureId::kWrist)].gradient_per_rad[4] = QSingularity::one();
  const JointArray<QTorque> tau = singularity_torque(l, s);
  for (const QTorque t : tau) {
    EXPECT_EQ(t.raw, 0);
  }
}

TEST(Singularity, FieldsOfSeveralMeasuresAdd) {
  const SafetyLimits l = limits();
  JointArray<QJointPos> q{};
  q[4] = QJointPos::from_double(0.1);
  q[2] = QJointPos::from_double(-1.5238184 + 0.15);
  SingularityInput s;
  s.measures[index_of(SingularityMeasureId::kWrist)] = wrist_singularity(q, 4);
  s.measures[index_of(SingularityMeasureId::kElbow)] =
      elbow_singularity(q, 2, QJointPos::from_double(-1.5238184));
  const JointArray<QTorque> tau = singularity_torque(l, s);
  EXPECT_NEAR(tau[4].to_double(), kGain * (kSoft - 0.1), kTorqueTol_Nm);
  EXPECT_NEAR(tau[2].to_double(), kGain * (kSoft - 0.15), kTorqueTol_Nm);
}

}  // namespace
}  // namespace haptos::safety
