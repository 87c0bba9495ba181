// The dumbbell tool's whole cycle on the PUMA 560 (issue 6: target <= 5 µs per servo cycle on
// the host), per contact mode: admittance (dumbbell_step) + the angle wall + J̇ q̇ + the damped
// J⁺ solve + one RNEA pass + gravity and friction compensation, from the state servo_step leaves
// (FK, Jacobians and g(q) already computed: not counted, as in the servo loop). Also the
// computed-torque law alone. Fixed point, the firmware's own code.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/dumbbell/dumbbell_tool.hpp"

namespace {

namespace tdb = haptos::tools::dumbbell;
namespace rt = haptos::runtime;

constexpr std::uint32_t kRate_Hz = 1000;
// The scenarios' start pose (dumbbell-free.toml): the axle along the base's x axis.
constexpr double kQ0_rad[6] = {0.266, 0.906, -3.447, 0.320, 0.994, 0.0};
constexpr double kQd_rad_per_s[6] = {0.1, -0.2, 0.15, 0.3, -0.1, 0.2};
// The plane 2 mm below the wheels at the start pose (handle z 0.644 m - R 0.1 m - 2 mm), so a
// downward push brings both wheels on it within the warm-up.
constexpr std::int32_t kPlaneBelowWheels_mm = 542;
constexpr std::int32_t kPlaneFarBelow_mm = -1000;
constexpr int kWarmupCycles = 300;

struct Bench {
  rt::EstimatorData est{};
  haptos::robot::RobotData rd{};
  rt::ToolState state{};
  rt::ToolInput in{};

  Bench(std::int32_t surface_mm, std::int32_t wheels_free, double push_z_N) {
    const haptos::robot::RobotModel& m = haptos::robot::models::kPuma560;
    for (std::size_t j = 0; j < 6; ++j) {
      est.q_rad[j] = haptos::robot::QJointPos::from_double(kQ0_rad[j]);
      est.qd_rad_per_s[j] = haptos::robot::QJointVel::from_double(kQd_rad_per_s[j]);
      rd.q[j] = est.q_rad[j];
      rd.qd[j] = est.qd_rad_per_s[j];
    }
    haptos::robot::forward_kinematics(m, rd);
    haptos::robot::jacobians(m, rd);
    haptos::robot::gravity_torque(m, rd);
    // A push along base z in sensor axes: f_s = R_base_sensorᵀ (0, 0, F), row 2 of R.
    for (std::size_t a = 0; a < 3; ++a) {
      est.force_N[a] =
          haptos::safety::QForceN::from_double(rd.T_base_sensor.R(2, a).to_double() * push_z_N);
    }
    in.state = &est;
    in.ft_status = haptos::wire::FtStatus::kOk;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = true;
    rt::reset_tool_state(tdb::kDumbbellTool, state);
    static_cast<void>(rt::set_tool_param(tdb::kDumbbellTool, state, tdb::kParamSurfaceZ_mm,
                                         surface_mm, kRate_Hz));
    static_cast<void>(rt::set_tool_param(tdb::kDumbbellTool, state, tdb::kParamWheelsFree,
                                         wheels_free, kRate_Hz));
    rt::JointArray<rt::QTorque> tau{};
    for (int k = 0; k < kWarmupCycles; ++k) {
      tdb::dumbbell_tool_step(in, state, tau);
    }
  }
};

void run_cycles(benchmark::State& s, Bench& b, std::int32_t expect_contact_words) {
  rt::JointArray<rt::QTorque> tau{};
  for (auto _ : s) {
    tdb::dumbbell_tool_step(b.in, b.state, tau);
    benchmark::DoNotOptimize(tau);
  }
  const std::int32_t contacts =
      b.state.words[tdb::kWordContact] + b.state.words[tdb::kWordContact + 1];
  if (contacts != expect_contact_words) {
    s.SkipWithError("the dumbbell is not in the mode this benchmark names");
  }
}

void BM_DumbbellToolCycle_Free6Dof(benchmark::State& s) {
  Bench b(kPlaneFarBelow_mm, 0, 0.0);
  run_cycles(s, b, 0);
}
BENCHMARK(BM_DumbbellToolCycle_Free6Dof);

void BM_DumbbellToolCycle_Free8Dof(benchmark::State& s) {
  Bench b(kPlaneFarBelow_mm, 1, 0.0);
  run_cycles(s, b, 0);
}
BENCHMARK(BM_DumbbellToolCycle_Free8Dof);

void BM_DumbbellToolCycle_Rolling(benchmark::State& s) {
  constexpr double kPush_N = -20.0;
  Bench b(kPlaneBelowWheels_mm, 1, kPush_N);
  run_cycles(s, b, 2);
}
BENCHMARK(BM_DumbbellToolCycle_Rolling);

void BM_DumbbellComputedTorqueOnly(benchmark::State& s) {
  Bench b(kPlaneFarBelow_mm, 1, 0.0);
  tdb::HandleTarget target;
  target.T_base_handle = b.rd.T_base_tool;
  const tdb::TrackingGains g = tdb::tracking_gains(tdb::kTrackingDefault_mHz);
  const haptos::tools::Compensation c;
  const tdb::HandWrench hand = tdb::hand_wrench_base(b.in);
  rt::JointArray<rt::QTorque> tau{};
  for (auto _ : s) {
    tau = {};
    benchmark::DoNotOptimize(tdb::computed_torque(b.in, g, c, target, hand, tau));
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_DumbbellComputedTorqueOnly);

}  // namespace
