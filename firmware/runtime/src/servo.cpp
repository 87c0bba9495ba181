#include "haptos/runtime/servo.hpp"

#include <memory>
#include <type_traits>

#include "haptos/fx/status.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/inverse_dynamics.hpp"
#include "haptos/robot/jacobian.hpp"
#include "haptos/safety/command_shaping.hpp"
#include "haptos/safety/wire_units.hpp"

namespace haptos::runtime {
namespace {

using safety::QPos;
using safety::SingularityMeasureId;

// Each joint's ∂p/∂q_j of a point p fixed to the last link, from the tool point's Jacobian:
// v_p = v_tool + ω × (p - p_tool), so column j is J_lin,j + J_ang,j × (p - p_tool) (base axes).
std::array<fx::Vec<3, QPos>, kMaxJoints> point_jacobian(const robot::RobotData& rd,
                                                        const fx::Vec<3, QPos>& p_base_m,
                                                        std::size_t n_joints) {
  constexpr std::size_t kAngularRow = 3;
  constexpr std::size_t kAxes = 3;
  const fx::Vec<3, QPos> arm_m = p_base_m - rd.T_base_tool.p_m;
  std::array<fx::Vec<3, QPos>, kMaxJoints> dp{};
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    if (j >= n_joints) {
      break;
    }
    fx::Vec<3, QPos> lin;
    fx::Vec<3, QPos> ang;
    for (std::size_t a = 0; a < kAxes; ++a) {
      lin[a] = rd.J_base_tool(a, j);
      ang[a] = rd.J_base_tool(kAngularRow + a, j);
    }
    dp[j] = lin + fx::cross<QPos>(ang, arm_m);
  }
  return dp;
}

// FK, Jacobians and g(q) at the estimate: once per cycle, for the tool and the supervisor.
void robot_kinematics(const robot::RobotModel& robot, ServoData& data) {
  robot::RobotData& rd = data.robot;
  for (std::size_t j = 0; j < kMaxJoints; ++j) {
    rd.q[j] = j < robot.n_joints ? data.estimator.q_rad[j] : QJointPos::zero();
    rd.qd[j] = j < robot.n_joints ? data.estimator.qd_rad_per_s[j] : QJointVel::zero();
    rd.qdd[j] = robot::QJointAcc::zero();
  }
  robot::forward_kinematics(robot, rd);
  robot::jacobians(robot, rd);
  robot::gravity_torque(robot, rd);
}

safety::SingularityInput singularities(const ServoModel& model, const ServoData& data) {
  const SingularityModel& sm = model.singularities;
  const JointArray<QJointPos>& q = data.estimator.q_rad;
  safety::SingularityInput s;
  if (sm.wrist_joint < kMaxJoints) {
    s.measures[safety::index_of(SingularityMeasureId::kWrist)] =
        safety::wrist_singularity(q, sm.wrist_joint);
  }
  if (sm.elbow_joint < kMaxJoints) {
    s.measures[safety::index_of(SingularityMeasureId::kElbow)] =
        safety::elbow_singularity(q, sm.elbow_joint, sm.elbow_stretched_rad);
  }
  if (sm.shoulder && model.robot != nullptr && sm.wrist_centre_link < model.robot->n_joints) {
    const fx::Vec<3, QPos>& p_wrist_m = data.robot.T_base_link[sm.wrist_centre_link].p_m;
    s.measures[safety::index_of(SingularityMeasureId::kShoulder)] = safety::shoulder_singularity(
        p_wrist_m, point_jacobian(data.robot, p_wrist_m, model.robot->n_joints),
        model.robot->n_joints, sm.shoulder_offset_m);
  }
  return s;
}

safety::SupervisorInput supervisor_input(const ServoModel& model, const ServoData& data,
                                         const wire::SensorFrame& sensor) {
  const EstimatorData& est = data.estimator;
  safety::SupervisorInput in;
  in.cycle = data.cycle;
  in.fresh = est.fresh;
  in.lost_frames = est.lost_frames;
  in.period_ns = est.fresh ? est.period_ns : 0U;
  in.compute_ns = data.compute_ns_last;
  in.din = sensor.din;
  in.board_status = sensor.board_status;
  in.watchdog = sensor.watchdog;
  in.ft_status = sensor.ft_status;
  in.n_joints = sensor.n_joints;
  in.q_rad = est.q_rad;
  in.qd_rad_per_s = est.qd_rad_per_s;
  in.q_step_rad = est.q_step_rad;
  in.force_sensor_N = est.force_raw_N;
  in.torque_sensor_Nm = est.torque_raw_Nm;
  in.singularity = singularities(model, data);
  in.workspace_checked = model.limits.workspace_checked && model.robot != nullptr;
  if (in.workspace_checked) {
    in.p_base_tool_m = data.robot.T_base_tool.p_m;
  }
  return in;
}

}  // namespace

const ToolEntry* active_tool(const ServoModel& model, const ServoData& data) noexcept {
  return data.tool_index < model.tools.count ? &model.tools.entries[data.tool_index] : nullptr;
}

void servo_init(const ServoModel& model, ServoData& data) noexcept {
  // Built in place: `data = ServoData{}` may make the whole block (tool memory included) a
  // temporary on the stack first, more than an MCU image's main stack holds.
  static_assert(std::is_trivially_destructible_v<ServoData>);
  std::construct_at(&data);
  data.tool_index = find_tool(model.tools, model.initial_tool_id);
  if (const ToolEntry* tool = active_tool(model, data); tool != nullptr) {
    reset_tool_state(*tool, data.tool);
  }
}

void servo_step(const ServoModel& model, ServoData& data, const wire::SensorFrame& sensor,
                wire::CommandFrame& cmd) noexcept {
  // The sticky word covers exactly this cycle's command path: estimate, tool, supervisor.
  fx::clear_sticky();
  estimate(model.estimator, data.estimator, sensor);

  if (model.robot != nullptr) {
    robot_kinematics(*model.robot, data);
  }
  // The supervisor's geometry (singularity measures, tool point) is taken before the tool runs:
  // a tool may use the robot data as scratch, and the checks must not depend on what it did.
  const safety::SupervisorInput checked = supervisor_input(model, data, sensor);

  data.tau_tool_Nm = JointArray<QTorque>{};
  if (const ToolEntry* tool = active_tool(model, data); tool != nullptr) {
    const ToolInput in{data.cycle,
                       &data.estimator,
                       sensor.ft_status,
                       model.robot,
                       model.robot != nullptr ? &data.robot : nullptr,
                       model.estimator.rate_Hz,
                       safety::torque_enabled(data.supervisor.state),
                       safety::field_torque(model.limits, checked)};
    tool->step(in, data.tool, data.tau_tool_Nm);
  }

  cmd = wire::CommandFrame{};
  safety::supervisor_step(model.limits, data.supervisor, checked, data.tau_tool_Nm, cmd);
  cmd.seq = ++data.command_seq;
  cmd.t_ns = sensor.t_ns;
  cmd.sensor_seq = sensor.seq;
  cmd.wdog_kick = ++data.wdog_kick;
  data.t_last_ns = sensor.t_ns;

  if (data.telemetry_countdown == 0U) {
    data.telemetry_countdown = model.telemetry_decimation > 0U ? model.telemetry_decimation : 1U;
    wire::TelemetryFrame& t = data.telemetry;
    t = wire::TelemetryFrame{};
    t.seq = ++data.telemetry_seq;
    t.t_ns = sensor.t_ns;
    t.cycle = data.cycle;
    t.fault_latched = data.supervisor.latched.bits;
    t.compute_ns = data.compute_ns_last;
    t.fx_sticky = static_cast<std::uint32_t>(fx::sticky());
    t.last_fault_code = static_cast<std::uint16_t>(data.supervisor.last_fault);
    const ToolEntry* tool = active_tool(model, data);
    t.tool_id = tool != nullptr ? tool->id : std::uint16_t{0};
    t.n_joints = cmd.n_joints;
    t.safety_state = static_cast<std::uint8_t>(data.supervisor.state);
    t.ft_status = sensor.ft_status;
    for (std::size_t j = 0; j < kMaxJoints; ++j) {
      if (j >= cmd.n_joints) {
        break;
      }
      t.q_urad[j] = safety::to_micro(data.estimator.q_rad[j]);
      t.qd_urad_per_s[j] = safety::to_micro(data.estimator.qd_rad_per_s[j]);
      t.tau_cmd_uNm[j] = cmd.tau_uNm[j];
    }
    constexpr std::size_t kAxes = 3;
    for (std::size_t a = 0; a < kAxes; ++a) {
      t.force_sensor_mN[a] = safety::to_milli(data.estimator.force_N[a]);
      t.torque_sensor_uNm[a] = safety::to_micro(data.estimator.torque_Nm[a]);
    }
    t.tool_state = data.tool.words;
    data.telemetry_ready = true;
  }
  --data.telemetry_countdown;
  ++data.cycle;
}

void record_compute_time(ServoData& data, std::uint32_t compute_ns) noexcept {
  data.compute_ns_last = compute_ns;
}

bool take_telemetry(ServoData& data, wire::TelemetryFrame& out) noexcept {
  if (!data.telemetry_ready) {
    return false;
  }
  out = data.telemetry;
  data.telemetry_ready = false;
  return true;
}

}  // namespace haptos::runtime
