// The torus tool's compute per servo cycle on the PUMA 560 (issue 5: target <= 3 µs on the host):
// closest point + angle Jacobian + E, R_v, J_E + the null-space filter + the filtered force through
// Jᵀ + the tangential force loop (F/T healthy, a hand force on) + the wrist's orientation PD
// (quaternions, damped 3x3 solve) + gravity and friction compensation, from the state servo_step
// leaves (FK, Jacobians and g(q) already computed: not counted, as in the servo loop). Also the
// kernels alone. Fixed point, the firmware's own code.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/robot/models.hpp"
#include "haptos/tools/torus/torus.hpp"
#include "haptos/tools/torus/torus_tool.hpp"

namespace {

namespace tt = haptos::tools::torus;
namespace rt = haptos::runtime;

constexpr std::uint32_t kRate_Hz = 1000;
// Near the scenarios' start pose (torus-hands-off.toml), moving at a hand's pace.
constexpr double kQ0_rad[6] = {0.55, 0.02, -0.12, -0.48, -1.13, 0.03};
constexpr double kQd_rad_per_s[6] = {0.1, -0.2, 0.15, 0.3, -0.1, 0.2};
constexpr double kHandForce_N[3] = {3.0, -2.0, 1.0};  // sensor axes: the force loop is on

struct Bench {
  rt::EstimatorData est{};
  haptos::robot::RobotData rd{};
  rt::ToolState state{};
  rt::ToolInput in{};

  Bench() {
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
    in.state = &est;
    in.robot = &m;
    in.robot_data = &rd;
    in.rate_Hz = kRate_Hz;
    in.torque_on = true;
    in.ft_status = haptos::wire::FtStatus::kOk;
    for (std::size_t a = 0; a < 3; ++a) {
      est.force_N[a] = haptos::safety::QForceN::from_double(kHandForce_N[a]);
    }
    rt::reset_tool_state(tt::kTorusTool, state);
    rt::JointArray<rt::QTorque> tau{};
    tt::torus_tool_step(in, state, tau);  // selection: the handle offset is captured
  }
};

void BM_TorusToolStep(benchmark::State& s) {
  Bench b;
  rt::JointArray<rt::QTorque> tau{};
  for (auto _ : s) {
    tau = {};
    tt::torus_tool_step(b.in, b.state, tau);
    benchmark::DoNotOptimize(tau);
  }
}
BENCHMARK(BM_TorusToolStep);

void BM_TorusClosestAndJacobian(benchmark::State& s) {
  Bench b;
  const tt::TorusGeometry g = tt::torus_default_params().geometry;
  for (auto _ : s) {
    const tt::TorusClosest c = tt::torus_closest(g, b.rd.T_base_tool.p_m);
    auto J = tt::torus_angle_jacobian(g, b.rd.T_base_tool.p_m, c);
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_TorusClosestAndJacobian);

void BM_TorusNullSpaceFilter(benchmark::State& s) {
  const tt::TorusGeometry g = tt::torus_default_params().geometry;
  const tt::TorusAngles th{tt::QTheta::from_double(0.3), tt::QTheta::from_double(-0.5)};
  for (auto _ : s) {
    auto S = tt::null_space_filter(tt::torus_virtual_jacobian(g, th));
    benchmark::DoNotOptimize(S);
  }
}
BENCHMARK(BM_TorusNullSpaceFilter);

}  // namespace
