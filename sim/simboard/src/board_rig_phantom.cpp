// The PHANToM 1.0A's card (board_rig.hpp): the emulated interface card of boards/phantom's
// register map over the port-level sim link. The stylus starts docked in its inkwell at
// boards/phantom's kSimInkwellJoint_rad — the inkwell switch closed, the plant held at rest —
// and leaves it at [plant] undock_s; brought back into the well later, the switch closes again
// (phantom_checks::InkwellSwitch). The safety (stylus) switch is the operator's dead-man.
// The warm-motor scenarios set the firmware's thermal estimate through the board spec
// (",warm=‰", ",limiting=0", sim_link_port.hpp) from their [expect.tool] inputs motor_theta0 and
// thermal_limiting (checks_phantom_contact.cpp).
#include <cmath>

#include "board_rig.hpp"
#include "checks_phantom.hpp"
#include "haptos/boards/phantom/sim_link_port.hpp"
#include "haptos/sim/devices/phantom/phantom_link.hpp"
#include "haptos/twins/phantom/card_emulator.hpp"

namespace haptos::simboard {
namespace {

namespace link = sim::devices::phantom;

class PhantomRig final : public BoardRig {
 public:
  explicit PhantomRig(const scenario::Scenario& s)
      : undock_s_(s.plant.undock_s),
        theta0_(scenario::tool_expect(s, "motor_theta0")),
        limiting_(scenario::tool_expect(s, "thermal_limiting")) {}

  std::string board_spec() const override {
    std::string spec = "phantom:sim@127.0.0.1:" + std::to_string(server_.port());
    if (theta0_) {
      spec += ",warm=" + std::to_string(static_cast<int>(std::lround(*theta0_ * kPermille)));
    }
    if (limiting_) {
      spec += *limiting_ != 0.0 ? ",limiting=1" : ",limiting=0";
    }
    return spec;
  }
  const char* robot() const override { return scenario::kRobotPhantom10a; }

  bool accept(const World& world, bool lockstep, std::chrono::nanoseconds timeout) override {
    present_angles(world);
    card_.set_switches(false, true);
    link::StepInputs inputs;
    inputs.lockstep = lockstep;
    return link::accept_firmware(card_, server_, inputs, timeout) == link::StepResult::kEndOfCycle;
  }

  void inject(const StepInjection& inj) override { card_.set_amp_fault(inj.amp_fault); }

  void present(const World& world, const HandStep& hand, std::uint64_t t_ns) override {
    present_angles(world);
    const double t_s = static_cast<double>(t_ns) * kSPerNs;
    card_.set_switches(hand.deadman_held, inkwell_.update(joint_angles(world), holds_plant(t_s)));
  }

  bool serve(const LinkInputs& in, std::chrono::nanoseconds timeout) override {
    link::StepInputs inputs;
    inputs.t_sim_ns = in.t_sim_ns;
    inputs.sim_step = in.sim_step;
    inputs.lockstep = in.lockstep;
    inputs.inject = in.dropped ? wire::kInjectDropped : 0U;
    inputs.corrupt = in.corrupt;
    return link::serve_step(card_, server_, inputs, timeout) == link::StepResult::kEndOfCycle;
  }

  void idle() override { card_.step(); }

  Joints torques_Nm() const override {
    const Eigen::Vector3d tau = card_.joint_torques_Nm();
    Joints out{};
    for (std::size_t j = 0; j < scenario::kPhantomJoints; ++j) {
      out[j] = tau[static_cast<Eigen::Index>(j)];
    }
    return out;
  }
  bool power_on() const override { return card_.amps_on(); }
  bool watchdog_tripped() const override { return card_.watchdog_expired(); }
  bool holds_plant(double t_s) const override { return t_s < undock_s_; }
  std::uint64_t rejected_datagrams() const override { return server_.rejected_datagrams(); }

 private:
  static constexpr double kSPerNs = 1e-9;
  static constexpr double kPermille = 1000.0;

  void present_angles(const World& world) {
    const Joints q = joint_angles(world);
    card_.set_joint_angles(Eigen::Vector3d(q[0], q[1], q[2]));
  }

  double undock_s_;
  std::optional<double> theta0_;
  std::optional<double> limiting_;
  phantom_checks::InkwellSwitch inkwell_;
  twins::phantom::PhantomCardEmulator card_;
  link::SimLinkServer server_;
};

// The checkers' copy of the inkwell pose is the board's.
constexpr bool same_inkwell() {
  for (std::size_t j = 0; j < scenario::kPhantomJoints; ++j) {
    if (phantom_checks::kInkwellJoint_rad[j] != boards::phantom::kSimInkwellJoint_rad[j]) {
      return false;
    }
  }
  return true;
}
static_assert(same_inkwell(), "checks_phantom.hpp's inkwell must be boards/phantom's");

}  // namespace

std::unique_ptr<BoardRig> make_trc_rig();  // board_rig_trc.cpp

std::unique_ptr<BoardRig> make_board_rig(const scenario::Scenario& s) {
  // The scenario parser refused the faults this card cannot take (encoder glitches, F/T faults).
  if (s.run.robot != scenario::kRobotPhantom10a) {
    return make_trc_rig();
  }
  return std::make_unique<PhantomRig>(s);
}

}  // namespace haptos::simboard
