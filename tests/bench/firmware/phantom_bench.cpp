// Compute per servo cycle of the PHANToM tools (issue 9: <= 2 µs on the host): each tool's step
// alone at a state in contact with the seed plane (so the contact tool runs its constrained
// Lagrangian, surface and compensation), the whole servo_step with it, and the board's register
// traffic (read + write through MmioPort into a memory window). The guidance tool runs in each
// of its modes (argument `mode`, guidance_tool.hpp): 0–2 free-motion eq. 15 (+ the path field),
// 3 and 4 on the plane, where the contact pose puts the tip in phase b and every cycle runs the
// force–position control of 003 eq. 16–17 (CRBA, mass factorisation, constrained Lagrangian,
// projector); the counter `phase` is the tool's contact phase after the run.
#include <benchmark/benchmark.h>

#include <array>

#include "haptos/app/servo_config.hpp"
#include "haptos/boards/phantom/mmio_port.hpp"
#include "haptos/boards/phantom/phantom_board.hpp"
#include "haptos/boards/phantom/registers.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/safety/wire_units.hpp"
#include "haptos/tools/phantom/circle_path.hpp"
#include "haptos/tools/phantom/guidance_tool.hpp"

namespace {

using namespace haptos;
namespace tp = tools::phantom;

// A tip 1 mm inside the seed plane (z = y0 − l2 − 1 mm), moving at 0.5 rad/s per joint.
robot::JointArray<robot::QJointPos> contact_pose() {
  const fx::Vec<3, robot::QPos> p{{robot::QPos::from_double(0.14), robot::QPos::from_double(0.01),
                                   robot::QPos::from_double(0.020 - tp::kL2_m - 0.001)}};
  robot::JointArray<robot::QJointPos> q{};
  static_cast<void>(tp::phantom_ik(p, q));
  return q;
}

void tool_step(benchmark::State& state, const runtime::ToolEntry& tool,
               std::initializer_list<std::pair<std::uint16_t, std::int32_t>> params) {
  const robot::RobotModel& robot = robot::models::kPhantom10a;
  robot::RobotData rd{};
  rd.q = contact_pose();
  rd.qd = {robot::QJointVel::from_double(0.5), robot::QJointVel::from_double(-0.5),
           robot::QJointVel::from_double(0.5)};
  runtime::EstimatorData est{};
  est.q_rad = rd.q;
  est.qd_rad_per_s = rd.qd;
  est.fresh = true;
  runtime::ToolInput in;
  in.state = &est;
  in.robot = &robot;
  in.robot_data = &rd;
  in.rate_Hz = 1000;
  in.torque_on = true;
  runtime::ToolState ts;
  runtime::reset_tool_state(tool, ts);
  for (const auto& [id, value] : params) {
    static_cast<void>(runtime::set_tool_param(tool, ts, id, value, in.rate_Hz));
  }
  robot::JointArray<robot::QTorque> tau{};
  for (auto _ : state) {
    // What servo_step computes before every tool: FK, Jacobians, g(q).
    robot::forward_kinematics(robot, rd);
    robot::jacobians(robot, rd);
    robot::gravity_torque(robot, rd);
    tau = {};
    tool.step(in, ts, tau);
    benchmark::DoNotOptimize(tau);
  }
  // The guidance tool's contact phase at the end (word 12: 0 free, 1 collision, 2 deformation):
  // shows that modes 3, 4 measured the eq. 16–17 branch.
  if (&tool == &tp::kPhantomGuidanceTool) {
    state.counters["phase"] = ts.words[tp::kGuidancePhase];
  }
}

void BM_PhantomContactStatic(benchmark::State& s) {
  tool_step(s, tp::kPhantomContactTool, {});
}
void BM_PhantomContactDynamicTexture(benchmark::State& s) {
  tool_step(
      s, tp::kPhantomContactTool,
      {{tp::kParamObject, 1}, {tp::kParamStiffness_N_per_m, 128}, {tp::kParamSurfacePreset, 3}});
}
void BM_PhantomGuidance(benchmark::State& s) {
  tool_step(s, tp::kPhantomGuidanceTool,
            {{tp::kParamMode, static_cast<std::int32_t>(s.range(0))}});
}
void BM_PhantomFree(benchmark::State& s) {
  tool_step(s, tp::kPhantomFreeTool, {});
}

void BM_PhantomServoStepContact(benchmark::State& state) {
  app::AppOptions o;
  o.robot = app::RobotId::kPhantom10a;
  o.tool_id = tp::kPhantomContactToolId;
  runtime::ServoModel model;
  static_cast<void>(app::build_servo_model(o, model));
  static runtime::ServoData data;
  runtime::servo_init(model, data);
  wire::SensorFrame sensor;
  sensor.n_joints = 3;
  sensor.valid = wire::kSensorValidPosition;
  const auto q = contact_pose();
  for (std::size_t j = 0; j < 3; ++j) {
    sensor.q_urad[j] = safety::to_micro(q[j]);
  }
  wire::CommandFrame cmd;
  for (auto _ : state) {
    ++sensor.seq;
    sensor.t_ns += 1'000'000;
    runtime::servo_step(model, data, sensor, cmd);
    benchmark::DoNotOptimize(cmd);
  }
}

void BM_PhantomBoardCycle(benchmark::State& state) {
  std::array<std::uint16_t, boards::phantom::kRegisters> window{};
  window[boards::phantom::offset(boards::phantom::Reg::kId) / 2] = boards::phantom::kCardId;
  window[boards::phantom::offset(boards::phantom::Reg::kStatus) / 2] =
      boards::phantom::kStatusInkwell | boards::phantom::kStatusSafety;
  std::uint64_t t_ns = 0;
  boards::phantom::MmioPort port(
      window.data(), [](void* t) noexcept { return *static_cast<std::uint64_t*>(t); }, &t_ns);
  boards::phantom::PhantomBoard board(port, boards::phantom::PhantomBoardConfig{});
  static_cast<void>(board.open());
  wire::SensorFrame s;
  wire::CommandFrame c;
  c.mode = wire::CommandMode::kTorque;
  c.n_joints = 3;
  c.amp_enable_mask = 0b111;
  c.tau_uNm = {100'000, -200'000, 50'000};
  for (auto _ : state) {
    static_cast<void>(board.read(s));
    static_cast<void>(board.write(c));
    benchmark::DoNotOptimize(s);
  }
}

BENCHMARK(BM_PhantomFree);
BENCHMARK(BM_PhantomContactStatic);
BENCHMARK(BM_PhantomContactDynamicTexture);
BENCHMARK(BM_PhantomGuidance)
    ->ArgName("mode")
    ->DenseRange(tp::kGuidanceModePid, tp::kGuidanceModeStroke);
BENCHMARK(BM_PhantomServoStepContact);
BENCHMARK(BM_PhantomBoardCycle);

}  // namespace
