#include "operator_setup.hpp"

#include <algorithm>
#include <stdexcept>

#include "fault_injector.hpp"
#include "haptos/boards/phantom/sim_link_port.hpp"
#include "haptos/plant/plant_step.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::simboard {
namespace {

// Two waypoints of the operator's path may not share a time; a pull segment that starts where
// the previous one ended gets its first waypoint this much later (far below one servo period).
constexpr double kWaypointNudge_s = 1.0e-6;

Eigen::Vector3d vec(const scenario::Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 arr(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

hand::OperatorScript make_script(const scenario::Scenario& s, const model::PoseD& T_start) {
  hand::OperatorScript script;
  script.interpolation = hand::Interpolation::kLinear;
  script.impedance.stiffness_N_per_m = s.op.stiffness_N_per_m;
  script.impedance.damping_N_s_per_m = s.op.damping_N_s_per_m;
  script.default_mode = hand::HandMode::kOff;
  for (const scenario::OperatorSegment& seg : s.op.segments) {
    hand::HandSegment h;
    h.t_begin_s = seg.t0_s;
    h.t_end_s = seg.t1_s;
    switch (seg.kind) {
      case scenario::SegmentKind::kOff:
        h.mode = hand::HandMode::kOff;
        break;
      case scenario::SegmentKind::kPull: {
        h.mode = hand::HandMode::kSpring;
        double t0 = seg.t0_s;
        if (!script.path.empty() && script.path.back().t_s >= t0) {
          t0 = script.path.back().t_s + kWaypointNudge_s;
        }
        script.path.push_back({t0, T_start.p + vec(seg.from_offset_m), T_start.R});
        script.path.push_back({seg.t1_s, T_start.p + vec(seg.offset_m), T_start.R});
        break;
      }
      case scenario::SegmentKind::kForce:
        h.mode = hand::HandMode::kForce;
        h.wrench_begin.head<3>() = vec(seg.force_N);
        h.wrench_begin.tail<3>() = vec(seg.torque_Nm);
        h.wrench_end = h.wrench_begin;
        break;
      case scenario::SegmentKind::kPath: {
        h.wrench_begin.head<3>() = vec(seg.force_N);
        h.wrench_begin.tail<3>() = vec(seg.torque_Nm);
        h.wrench_end = h.wrench_begin;
        h.mode = h.wrench_begin.isZero() ? hand::HandMode::kSpring
                                         : hand::HandMode::kSpringAndForce;
        for (const scenario::PathPoint& point : seg.points) {
          double t = point.t_s;
          if (!script.path.empty() && script.path.back().t_s >= t) {
            t = script.path.back().t_s + kWaypointNudge_s;
          }
          script.path.push_back({t, vec(point.p_base_m), T_start.R});
        }
        break;
      }
    }
    script.segments.push_back(h);
  }
  for (const scenario::Interval& held : s.deadman) {
    script.deadman_held.push_back({held.t0_s, held.t1_s});
  }
  return script;
}

devices::ati::AtiSensorOptions make_ati_options(const scenario::Scenario& s) {
  devices::ati::AtiSensorOptions o;
  o.seed = s.run.seed;
  if (!s.sensor.noise) {
    o.noise_sigma.setZero();
    o.drift_sigma_per_sqrt_s.setZero();
  }
  if (s.sensor.noise_force_N) o.noise_sigma.head<3>().setConstant(*s.sensor.noise_force_N);
  if (s.sensor.noise_torque_Nm) o.noise_sigma.tail<3>().setConstant(*s.sensor.noise_torque_Nm);
  if (s.sensor.drift_force_N_per_sqrt_s) {
    o.drift_sigma_per_sqrt_s.head<3>().setConstant(*s.sensor.drift_force_N_per_sqrt_s);
  }
  if (s.sensor.drift_torque_Nm_per_sqrt_s) {
    o.drift_sigma_per_sqrt_s.tail<3>().setConstant(*s.sensor.drift_torque_Nm_per_sqrt_s);
  }
  o.bias.head<3>() = vec(s.sensor.bias_N);
  o.bias.tail<3>() = vec(s.sensor.bias_Nm);
  const double period_s = 1.0 / s.run.rate_Hz;
  for (const ScheduledFault& f : make_fault_schedule(s).faults) {
    if (f.event.kind != scenario::FaultKind::kFtSpike &&
        f.event.kind != scenario::FaultKind::kFtOverload) {
      continue;
    }
    devices::ati::AtiInjection inj;
    inj.t_begin_s = static_cast<double>(f.first_step) * period_s;
    inj.t_end_s = static_cast<double>(f.first_step + f.steps) * period_s;
    inj.wrench_sensor.head<3>() = vec(f.event.force_N);
    o.injections.push_back(inj);
  }
  return o;
}

}  // namespace

World make_world(const scenario::Scenario& s, const std::filesystem::path& models_dir) {
  const std::filesystem::path drive = models_dir / (s.run.robot + ".drive.toml");
  plant::PlantModel loaded = plant::load_plant(drive);
  plant::PlantOptions options = loaded.options;
  options.substeps = static_cast<int>(s.plant.substeps);
  plant::PlantModel model = plant::make_plant_model(loaded.robot, options);
  const bool phantom = s.run.robot == scenario::kRobotPhantom10a;
  const std::size_t n = phantom ? scenario::kPhantomJoints : scenario::kPumaJoints;
  plant::JointVector q0(static_cast<Eigen::Index>(n));
  plant::JointVector qd0 = plant::JointVector::Zero(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    q0[static_cast<Eigen::Index>(j)] =
        phantom ? boards::phantom::kSimInkwellJoint_rad[j] : s.plant.q0_rad[j];
    if (!phantom) {
      qd0[static_cast<Eigen::Index>(j)] = s.plant.qd0_rad_per_s[j];
    }
  }
  plant::PlantState state = plant::make_plant_state(model, q0, qd0);
  hand::OperatorModel hand = hand::make_operator_model(make_script(s, plant::handle_pose(state)));
  World world{std::move(model), std::move(state), std::move(hand), !phantom, {}, {}};
  if (world.has_ati) {
    world.ati = devices::ati::make_ati_sensor(world.plant.robot, make_ati_options(s));
    world.ati_state = devices::ati::make_ati_state(world.ati);
  }
  return world;
}

Joints joint_angles(const World& world) {
  Joints q{};
  for (Eigen::Index j = 0; j < world.state.q_rad.size() && j < static_cast<Eigen::Index>(q.size());
       ++j) {
    q[static_cast<std::size_t>(j)] = world.state.q_rad[j];
  }
  return q;
}

HandStep hand_step(World& world, double t_s, double dt_s, bool forced_release) {
  HandStep h;
  h.wrench_base = hand::operator_wrench(world.hand, t_s, plant::handle_pose(world.state),
                                        plant::handle_twist(world.state));
  h.deadman_held = hand::deadman_held(world.hand, t_s) && !forced_release;
  h.din = h.deadman_held ? wire::kDinDeadmanHeld : 0U;
  if (world.has_ati) {
    const bool first = t_s == 0.0;
    const devices::ati::AtiReading reading = devices::ati::ati_sample(
        world.ati, world.ati_state, t_s, first ? 0.0 : dt_s, h.wrench_base,
        plant::handle_pose(world.state), plant::sensor_pose(world.state));
    h.rdt = reading.rdt;
  }
  return h;
}

StepSample sample_of(World& world, std::uint64_t step, double t_s, const HandStep& hand) {
  StepSample s;
  s.step = step;
  s.t_s = t_s;
  const auto n = std::min(world.state.q_rad.size(), static_cast<Eigen::Index>(s.q_rad.size()));
  for (Eigen::Index j = 0; j < n; ++j) {
    s.q_rad[static_cast<std::size_t>(j)] = world.state.q_rad[j];
    s.qd_rad_per_s[static_cast<std::size_t>(j)] = world.state.qd_rad_per_s[j];
  }
  s.p_handle_m = arr(plant::handle_position_m(world.state));
  const Eigen::Matrix3d& R = plant::handle_pose(world.state).R;
  for (int i = 0; i < 3; ++i) {
    s.R_handle[static_cast<std::size_t>(i)] = arr(R.row(i).transpose());
  }
  s.v_handle_m_per_s = arr(plant::handle_twist(world.state).head<3>());
  s.w_handle_rad_per_s = arr(plant::handle_twist(world.state).tail<3>());
  s.f_hand_N = arr(hand.wrench_base.head<3>());
  s.m_hand_Nm = arr(hand.wrench_base.tail<3>());
  s.kinetic_energy_J = plant::kinetic_energy_J(world.plant, world.state);
  s.deadman_held = hand.deadman_held;
  return s;
}

void step_plant(World& world, const Joints& tau_Nm, bool power_on, bool held,
                const HandStep& hand, double dt_s) {
  if (held) {
    world.state.qd_rad_per_s.setZero();
    world.state.t_s += dt_s;
    return;
  }
  const Eigen::Index n = world.state.q_rad.size();
  plant::PlantInput in;
  in.tau_motor_Nm = plant::JointVector::Zero(n);
  for (Eigen::Index j = 0; j < n && j < static_cast<Eigen::Index>(tau_Nm.size()); ++j) {
    in.tau_motor_Nm[j] = tau_Nm[static_cast<std::size_t>(j)];
  }
  // trc.md §5: the PUMA's brakes are released with arm power and engage without it.
  in.brake_engaged = power_on ? 0U : world.plant.brake_mask;
  in.F_ext = hand.wrench_base;
  in.wrench_frame = plant::WrenchFrame::kBase;
  static_cast<void>(plant::plant_step(world.plant, world.state, in, dt_s));
}

}  // namespace haptos::simboard
