#include "phantom_rig.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "haptos/boards/phantom/conversions.hpp"
#include "haptos/plant/plant_step.hpp"
#include "haptos/runtime/tool.hpp"
#include "haptos/safety/supervisor.hpp"
#include "haptos/twins/phantom/contact_twin.hpp"

namespace haptos::test::phantom {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000;
constexpr int kCalibrationCycles = 5;
constexpr int kArmCyclesMax = 100;
constexpr double kTwoPi = 6.283185307179586;

plant::PlantModel make_plant(bool friction) {
  const plant::PlantModel loaded =
      plant::load_plant(std::filesystem::path(HAPTOS_MODELS_DIR) / "phantom10a.drive.toml");
  plant::PlantOptions options = loaded.options;
  options.friction = friction;
  return plant::make_plant_model(loaded.robot, options);
}

std::uint64_t clock_of(void* t_ns) noexcept {
  return *static_cast<std::uint64_t*>(t_ns);
}

}  // namespace

PhantomRig::PhantomRig(const RigOptions& options)
    : options_(options),
      plant_(make_plant(options.plant_friction)),
      state_(plant::make_plant_state(plant_, options.q0_rad)),
      port_(card_.window(), &clock_of, &t_ns_),
      data_(std::make_unique<runtime::ServoData>()) {
  boards::phantom::PhantomBoardConfig config;
  config.rate_Hz = options.rate_Hz;
  const Eigen::Vector3d& q = options.q0_rad;
  config.inkwell_actuator_rad = {boards::phantom::QJointPos::from_double(q[0]),
                                 boards::phantom::QJointPos::from_double(q[1]),
                                 boards::phantom::QJointPos::from_double(q[2] + q[1])};
  board_ = std::make_unique<boards::phantom::PhantomBoard>(port_, config);
  if (board_->open() != boards::IoResult::kOk) {
    throw std::runtime_error(std::string("phantom rig: board open failed: ") +
                             board_->last_error());
  }
  app::AppOptions app_options;
  app_options.robot = app::RobotId::kPhantom10a;
  app_options.rate_Hz = options.rate_Hz;
  app_options.tool_id = options.tool_id;
  if (!app::build_servo_model(app_options, model_)) {
    throw std::runtime_error("phantom rig: build_servo_model refused the options");
  }
  model_.limits.compute_checked = false;  // lockstep: wall-clock compute time moves no deadline
  runtime::servo_init(model_, *data_);
  const runtime::ToolEntry* tool = runtime::active_tool(model_, *data_);
  for (const auto& [id, value] : options.params) {
    if (!runtime::set_tool_param(*tool, data_->tool, id, value, options.rate_Hz)) {
      throw std::runtime_error("phantom rig: parameter " + std::to_string(id) + " = " +
                               std::to_string(value) + " refused");
    }
  }
  const HandFn none = [](double, const Eigen::Vector3d&, const Eigen::Vector3d&) {
    return Eigen::Vector3d::Zero();
  };
  inkwell = true;  // the stylus starts docked: the board calibrates its counters at q0
  for (int k = 0; k < kCalibrationCycles; ++k) {
    static_cast<void>(step(none));
  }
  inkwell = false;
  // Held in place while arming: the plant does not move before the supervisor is active.
  const plant::PlantState held = state_;
  safety::supervisor_request(data_->supervisor, safety::Request::kArm);
  for (int k = 0; k < kArmCyclesMax && data_->supervisor.state != safety::SafetyState::kActive;
       ++k) {
    static_cast<void>(step(none));
    const double t = state_.t_s;
    state_ = held;
    state_.t_s = t;
  }
  if (data_->supervisor.state != safety::SafetyState::kActive) {
    throw std::runtime_error("phantom rig: the supervisor did not arm");
  }
}

double PhantomRig::t_s() const {
  return state_.t_s;
}

RigSample PhantomRig::step(const HandFn& hand) {
  const double dt = 1.0 / options_.rate_Hz;
  card_.set_joint_angles(state_.q_rad.head<3>());
  card_.set_switches(safety_held, inkwell);
  wire::SensorFrame sensor;
  if (board_->read(sensor) != boards::IoResult::kOk) {
    throw std::runtime_error("phantom rig: board read failed");
  }
  wire::CommandFrame cmd;
  runtime::servo_step(model_, *data_, sensor, cmd);
  if (board_->write(cmd) != boards::IoResult::kOk) {
    throw std::runtime_error("phantom rig: board write failed");
  }
  card_.step();
  RigSample s;
  s.t_s = state_.t_s;
  s.q_rad = state_.q_rad.head<3>();
  s.qd_rad_per_s = state_.qd_rad_per_s.head<3>();
  s.p_m = plant::handle_position_m(state_);
  s.v_m_per_s = plant::handle_twist(state_).head<3>();
  s.f_hand_N = hand(s.t_s, s.p_m, s.v_m_per_s);
  s.words = data_->tool.words;
  s.safety = data_->supervisor.state;
  s.last_fault = data_->supervisor.last_fault;
  plant::PlantInput in;
  in.tau_motor_Nm = card_.joint_torques_Nm();
  in.F_ext.head<3>() = s.f_hand_N;
  plant::plant_step(plant_, state_, in, dt);
  s.tau_applied_Nm = state_.tau_motor_applied_Nm.head<3>();
  t_ns_ += kNsPerS / options_.rate_Hz;
  return s;
}

void PhantomRig::run(double duration_s, const HandFn& hand,
                     const std::function<void(const RigSample&)>& observe) {
  const auto steps = static_cast<long>(std::lround(duration_s * options_.rate_Hz));
  for (long k = 0; k < steps; ++k) {
    const RigSample s = step(hand);
    if (observe) {
      observe(s);
    }
  }
}

HandFn spring_hand(std::function<Eigen::Vector3d(double)> p_ref, double K_N_per_m,
                   double D_N_s_per_m, double max_N) {
  return [=](double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    Eigen::Vector3d f = K_N_per_m * (p_ref(t) - p) - D_N_s_per_m * v;
    const double n = f.norm();
    if (n > max_N) {
      f *= max_N / n;
    }
    return f;
  };
}

Eigen::Vector3d Trainee::reference(double t_s, double radius_m, double period_s,
                                   double duration_s) const {
  const double t = std::clamp(t_s - lag_s, 0.0, duration_s);
  const double miss = 1.0 - skill;
  const double r =
      radius_m + miss * (radial_error_m + wobble_m * std::sin(kTwoPi * wobble_Hz * t_s));
  const Eigen::Vector3d c = twins::phantom::circle_centre_m();
  const double angle = kTwoPi * t / period_s;
  return c + Eigen::Vector3d(r * std::sin(angle), r * std::cos(angle), 0.0);
}

}  // namespace haptos::test::phantom
