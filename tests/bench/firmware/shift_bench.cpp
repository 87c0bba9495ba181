// The shift tool's compute per servo cycle on the PUMA 560 (issue 5: target <= 3 µs on the host):
// the torus controller (closest point, null-space filter, wrist PD, compensation) plus the pattern
// (the controller's closest point and θ rate, shared through torus_observe, three Lamé
// projections for the walls, detent, assist from the F/T force, knob filter, gear and region
// tests; the configuration is converted once, not per cycle), from the state servo_step leaves
// (FK, Jacobians and g(q) already computed: not counted, as in the servo loop). Also the pattern's
// kernels alone: one Lamé projection at the default n = 12 and at n = 40, and the walls of the
// three curves. Fixed point, the firmware's own code.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/shift/lame.hpp"
#include "haptos/tools/shift/pattern.hpp"
#include "haptos/tools/shift/shift_tool.hpp"

namespace {

namespace ts = haptos::tools::shift;
namespace rt = haptos::runtime;

constexpr std::uint32_t kRate_Hz = 1000;
constexpr std::size_t kJoints = 6;
// Near the torus's neutral pose (the shift scenarios' start), moving at a hand's pace.
constexpr double kQ0_rad[kJoints] = {0.55, 0.02, -0.12, -0.48, -1.13, 0.03};
constexpr double kQd_rad_per_s[kJoints] = {0.1, -0.2, 0.15, 0.3, -0.1, 0.2};
constexpr double kHandForce_N[3] = {3.0, -2.0, 1.0};  // sensor axes: the assist is on

struct Bench {
  rt::EstimatorData est{};
  haptos::robot::RobotData rd{};
  rt::ToolState state{};
  rt::ToolInput in{};

  Bench() {
    const haptos::robot::RobotModel& m = haptos::robot::models::kPuma560;
    for (std::size_t j = 0; j < kJoints; ++j) {
      est.q_rad[j] = haptos::robot::QJointPos::from_double(kQ0_rad[j]);
      est.qd_rad_per_s[j] = haptos::robot::QJointVel::from_double(kQd_rad_per_s[j]);
      rd.q[j] = est.q_rad[j];
      rd.qd[j] = est.qd_rad_per_s[j];
    }
    for (std::size_t a = 0; a < 3; ++a) {
      est.force_N[a] = haptos::safety::QForceN::from_double(kHandForce_N[a]);
    }
    haptos::robot::forward_kinematics(m, rd);
    haptos::robot::jacobians(m, rd);
    haptos::robot::gravity_torque(m, rd);
    in.state = &est;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = true;
    in.ft_status = haptos::wire::FtStatus::kOk;
    rt::reset_tool_state(ts::kShiftTool, state);
    rt::JointArray<rt::QTorque> tau{};
    ts::shift_tool_step(in, state, tau);  // selection: the torus's handle offset is captured
  }
};

void BM_ShiftToolStep(benchmark::State& s) {
  Bench b;
  rt::JointArray<rt::QTorque> tau{};
  for (auto _ : s) {
    tau = {};
    ts::shift_tool_step(b.in, b.state, tau);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_ShiftToolStep);

void BM_LameProject(benchmark::State& s) {
  const ts::LameCurve c{ts::QLen::zero(), ts::QLen::from_double(0.075), ts::QLen::from_double(0.03),
                        ts::QLen::from_double(0.06), static_cast<std::int32_t>(s.range(0))};
  const ts::QLen x = ts::QLen::from_double(0.027);
  const ts::QLen y = ts::QLen::from_double(0.0162);
  for (auto _ : s) {
    benchmark::DoNotOptimize(ts::lame_project(c, x, y));
  }
}
BENCHMARK(BM_LameProject)->Arg(ts::kLameExponentDefault)->Arg(ts::kLameExponentMax);

void BM_PatternWalls(benchmark::State& s) {
  ts::PatternCurves curves;
  if (!ts::pattern_curves(ts::pattern_preset(ts::PatternPreset::kWide), curves)) {
    s.SkipWithError("no pattern");
    return;
  }
  const ts::WallParams wall{ts::QGain::from_int(ts::kWallStiffnessDefault_N_per_m),
                            ts::QGain::from_int(ts::kWallDampingDefault_N_s_per_m),
                            ts::QForce::from_double(ts::kWallForceMax_N)};
  const ts::Vec2Len p{{ts::QLen::from_double(0.027), ts::QLen::from_double(0.0162)}};
  const ts::Vec2Vel v{{ts::QVel::from_double(0.05), ts::QVel::from_double(0.02)}};
  for (auto _ : s) {
    benchmark::DoNotOptimize(ts::pattern_walls(curves, wall, p, v));
  }
}
BENCHMARK(BM_PatternWalls);

}  // namespace
