// Test support: the PHANToM 1.0A in closed loop — the double plant (sim/plant, phantom10a drive
// file) behind the emulated interface card (sim/twins/phantom) read and written by the firmware's
// PhantomBoard through MmioPort, and the real servo_step with app::build_servo_model's PHANToM
// servo model — plus the operator models: a hand spring-damper pulling the tip toward a reference,
// and a trainee who tracks the teacher's circle imperfectly with a tunable skill.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "haptos/app/servo_config.hpp"
#include "haptos/boards/phantom/mmio_port.hpp"
#include "haptos/boards/phantom/phantom_board.hpp"
#include "haptos/plant/plant_model.hpp"
#include "haptos/plant/plant_state.hpp"
#include "haptos/runtime/servo.hpp"
#include "haptos/twins/phantom/card_emulator.hpp"

namespace haptos::test::phantom {

struct RigOptions {
  std::uint16_t tool_id = 8;
  std::uint32_t rate_Hz = 1000;
  std::vector<std::pair<std::uint16_t, std::int32_t>> params;  // set after selection
  Eigen::Vector3d q0_rad = Eigen::Vector3d::Zero();
  bool plant_friction = true;  // the drive file's viscous + Coulomb friction in the plant
};

// What one step saw: plant ground truth and the firmware's outputs.
struct RigSample {
  double t_s = 0.0;
  Eigen::Vector3d q_rad;
  Eigen::Vector3d qd_rad_per_s;
  Eigen::Vector3d p_m;
  Eigen::Vector3d v_m_per_s;
  Eigen::Vector3d tau_applied_Nm;  // what the motors applied (plant, after its saturation)
  Eigen::Vector3d f_hand_N;
  std::array<std::int32_t, 24> words{};
  safety::SafetyState safety = safety::SafetyState::kBoot;
  safety::FaultCode last_fault = safety::FaultCode::kNone;
};

// The hand's force on the tip (base axes) from time, tip position and velocity.
using HandFn =
    std::function<Eigen::Vector3d(double, const Eigen::Vector3d&, const Eigen::Vector3d&)>;

class PhantomRig {
 public:
  // Loads the plant, calibrates in the inkwell at q0 and arms (throws std::runtime_error, one line,
  // if the servo model, a parameter or arming is refused).
  explicit PhantomRig(const RigOptions& options);

  // Steps for duration_s with the hand; observe (optional) sees every step.
  void run(double duration_s, const HandFn& hand,
           const std::function<void(const RigSample&)>& observe = {});

  // Operator switches and a card fault, as the next steps see them.
  bool safety_held = true;
  bool inkwell = false;
  void set_amp_fault(bool fault) { card_.set_amp_fault(fault); }

  [[nodiscard]] const runtime::ServoData& servo() const { return *data_; }
  [[nodiscard]] double t_s() const;
  [[nodiscard]] const plant::PlantModel& plant_model() const { return plant_; }
  [[nodiscard]] const boards::phantom::PhantomBoard& board() const { return *board_; }
  [[nodiscard]] const runtime::ServoModel& servo_model() const { return model_; }

 private:
  RigSample step(const HandFn& hand);

  RigOptions options_;
  plant::PlantModel plant_;
  plant::PlantState state_;
  twins::phantom::PhantomCardEmulator card_;
  std::uint64_t t_ns_ = 0;
  boards::phantom::MmioPort port_;
  std::unique_ptr<boards::phantom::PhantomBoard> board_;
  runtime::ServoModel model_{};
  std::unique_ptr<runtime::ServoData> data_;
};

// A hand spring-damper: F = K (p_ref(t) − p) − D v, clipped to max_N.
[[nodiscard]] HandFn spring_hand(std::function<Eigen::Vector3d(double)> p_ref, double K_N_per_m,
                                 double D_N_s_per_m, double max_N);

// The trainee: a hand spring toward his own idea of the teacher's circle, lagging by lag_s and
// off radially by (1 − skill) (e0 + e1 sin 2π f_w t), skill in [0, 1] (1 tracks perfectly).
struct Trainee {
  double skill = 0.3;
  double lag_s = 0.25;
  double radial_error_m = 0.012;
  double wobble_m = 0.006;
  double wobble_Hz = 0.7;
  double K_N_per_m = 150.0;
  double D_N_s_per_m = 2.0;
  [[nodiscard]] Eigen::Vector3d reference(double t_s, double radius_m, double period_s,
                                          double duration_s) const;
};

}  // namespace haptos::test::phantom
