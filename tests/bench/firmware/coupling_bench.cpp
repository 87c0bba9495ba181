// The coupling tool's cycle on the host (issue 8: <= 10 µs per 500 Hz cycle): the whole tool step
// (both arms' B, J̇ q̇, C q̇, the virtual arm's two 1 ms ZOH steps, Γ and its damped solve), with
// FK, J and g of the real arm as servo_step computes them before the tool, and the law's parts:
//   coupling/tool_step        coupling_tool_step (what servo_step calls: B2, C2 q̇2 held over
//                             the two 1 ms substeps)
//   coupling/tool_step_renewed  the same with B2, C2 q̇2 renewed at the second substep (session 4's
//                             cycle: the before of the hold's saving)
//   coupling/tool_step_fk     the same plus the real arm's FK, Jacobians and g(q)
//   coupling/arm_terms        one arm's B⁻¹ Jᵀ, Γ_i, A_i (after its dynamics)
//   coupling/solve            Γ̂ condition estimate (LDLᵀ) + the damped pseudo-inverse (eq. 3.32)
//   coupling/virtual_prepare  one virtual-arm substep's kinematics and scaled dynamics
// States are drawn once (fixed seed) around the UR5e's working pose and cycled.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>

#include "haptos/robot/crba.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/jacobian_dot.hpp"
#include "haptos/robot/mass_inverse.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/coupling/coupling_tool.hpp"

namespace {

namespace robot = haptos::robot;
namespace runtime = haptos::runtime;
namespace tools = haptos::tools;
namespace coupling = haptos::tools::coupling;

constexpr std::size_t kStates = 256;  // a power of two: the index wraps with a mask
constexpr std::uint64_t kSeed = 20261213;
constexpr std::uint32_t kRate_Hz = 500;
constexpr double kSpread_rad = 0.3;
constexpr double kSpeed_rad_per_s = 0.5;
constexpr double kForce_N = 20.0;
constexpr std::array<double, 6> kPose_rad = {0.0, -1.9, 1.4, -1.07, -0.785, 0.0};

const robot::RobotModel& ur5e() { return robot::models::kUr5e; }

struct Input {
  runtime::EstimatorData est{};
  robot::RobotData rd{};
};

std::array<Input, kStates>& inputs() {
  static const auto states = [] {
    auto s = std::make_unique<std::array<Input, kStates>>();
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (Input& in : *s) {
      for (std::size_t j = 0; j < 6; ++j) {
        in.est.q_rad[j] = robot::QJointPos::from_double(kPose_rad[j] + kSpread_rad * unit(rng));
        in.est.qd_rad_per_s[j] = robot::QJointVel::from_double(kSpeed_rad_per_s * unit(rng));
        in.rd.q[j] = in.est.q_rad[j];
        in.rd.qd[j] = in.est.qd_rad_per_s[j];
      }
      for (std::size_t a = 0; a < 3; ++a) {
        in.est.force_N[a] = runtime::QForceN::from_double(kForce_N * unit(rng));
      }
      robot::forward_kinematics(ur5e(), in.rd);
      robot::jacobians(ur5e(), in.rd);
      robot::gravity_torque(ur5e(), in.rd);
    }
    return s;
  }();
  return *states;
}

runtime::ToolInput tool_input(Input& in, bool torque_on) {
  runtime::ToolInput t;
  t.state = &in.est;
  t.ft_status = haptos::wire::FtStatus::kOk;
  t.robot = &ur5e();
  t.robot_data = &in.rd;
  t.rate_Hz = kRate_Hz;
  t.torque_on = torque_on;
  return t;
}

std::unique_ptr<runtime::ToolState> selected_tool() {
  auto state = std::make_unique<runtime::ToolState>();
  runtime::reset_tool_state(tools::kCouplingTool, *state);
  runtime::JointArray<runtime::QTorque> tau{};
  tools::coupling_tool_step(tool_input(inputs()[0], false), *state, tau);  // anchors
  return state;
}

template <tools::SubstepDynamics kSubsteps>
void BM_ToolCycle(benchmark::State& st) {
  auto tool = selected_tool();
  std::size_t k = 0;
  for (auto _ : st) {
    Input& in = inputs()[k++ & (kStates - 1)];
    runtime::JointArray<runtime::QTorque> tau{};
    tools::coupling_tool_cycle(tool_input(in, true), *tool, tau, kSubsteps);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_ToolCycle<tools::SubstepDynamics::kHeld>)->Name("coupling/tool_step");
BENCHMARK(BM_ToolCycle<tools::SubstepDynamics::kRenewed>)->Name("coupling/tool_step_renewed");

void BM_ToolStepWithFk(benchmark::State& st) {
  auto tool = selected_tool();
  std::size_t k = 0;
  for (auto _ : st) {
    Input& in = inputs()[k++ & (kStates - 1)];
    robot::forward_kinematics(ur5e(), in.rd);
    robot::jacobians(ur5e(), in.rd);
    robot::gravity_torque(ur5e(), in.rd);
    runtime::JointArray<runtime::QTorque> tau{};
    tools::coupling_tool_step(tool_input(in, true), *tool, tau);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_ToolStepWithFk)->Name("coupling/tool_step_fk");

void BM_ArmTerms(benchmark::State& st) {
  for (Input& in : inputs()) {
    robot::crba(ur5e(), in.rd);
    static_cast<void>(robot::mass_factor(ur5e(), in.rd));
    robot::velocity_torque(ur5e(), in.rd);
    robot::jacobian_dot_qd(ur5e(), in.rd);
  }
  std::size_t k = 0;
  const runtime::JointArray<robot::QTorque> tau_ext{};
  const runtime::JointArray<robot::QDamping> mu{};
  for (auto _ : st) {
    const Input& in = inputs()[k++ & (kStates - 1)];
    coupling::ArmTerms t;
    coupling::arm_terms(ur5e(), in.rd, tau_ext, coupling::QScale::one(), mu, t);
    benchmark::DoNotOptimize(t);
  }
}
BENCHMARK(BM_ArmTerms)->Name("coupling/arm_terms");

void BM_Solve(benchmark::State& st) {
  std::array<coupling::ArmTerms, kStates> terms{};
  const runtime::JointArray<robot::QTorque> tau_ext{};
  const runtime::JointArray<robot::QDamping> mu{};
  for (std::size_t i = 0; i < kStates; ++i) {
    Input& in = inputs()[i];
    robot::crba(ur5e(), in.rd);
    static_cast<void>(robot::mass_factor(ur5e(), in.rd));
    robot::velocity_torque(ur5e(), in.rd);
    robot::jacobian_dot_qd(ur5e(), in.rd);
    coupling::arm_terms(ur5e(), in.rd, tau_ext, coupling::QScale::one(), mu, terms[i]);
  }
  const haptos::fx::Vec<6, coupling::QError> e{};
  const haptos::fx::Vec<6, robot::QVel> ydot{};
  const coupling::CouplingGains g = coupling::default_gains();
  std::size_t k = 0;
  for (auto _ : st) {
    const std::size_t i = k++ & (kStates - 1);
    const coupling::CouplingSolution s =
        coupling::solve_coupling(terms[i], terms[(i + 1) & (kStates - 1)], e, ydot, g);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_Solve)->Name("coupling/solve");

void BM_VirtualPrepare(benchmark::State& st) {
  const coupling::VirtualArmConfig cfg = tools::coupling_virtual_config(
      [] {
        runtime::ToolState s;
        runtime::reset_tool_state(tools::kCouplingTool, s);
        return s.params;
      }(),
      kRate_Hz);
  auto arm = std::make_unique<robot::RobotData>();
  std::size_t k = 0;
  for (auto _ : st) {
    const Input& in = inputs()[k++ & (kStates - 1)];
    arm->q = in.rd.q;
    arm->qd = in.rd.qd;
    coupling::VirtualContact c;
    coupling::virtual_arm_prepare(ur5e(), cfg, *arm, false, c);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_VirtualPrepare)->Name("coupling/virtual_prepare");

}  // namespace
