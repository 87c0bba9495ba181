// The PUMA 560's card: the TRC004 register emulator over the TRC sim link (board_rig.hpp).
#include <array>

#include "board_rig.hpp"
#include "haptos/sim/devices/trc/sim_link_server.hpp"
#include "haptos/sim/devices/trc/trc004_emulator.hpp"

namespace haptos::simboard {
namespace {

namespace trc = sim::devices::trc;

// The TRC card's hardware watchdog (trc.md §5 does not give its timeout; ASSUMPTION: 10 ms, ten
// missed 1 kHz cycles): with no end-of-cycle write for that long the card forces the DACs to
// zero and drops amplifier power.
constexpr std::uint64_t kCardWatchdog_ns = 10'000'000;

trc::Trc004Config card_config() {
  trc::Trc004Config c;
  c.watchdog_timeout_ns = kCardWatchdog_ns;
  // The card was calibrated before this run (CALIB survives PC restarts, trc.md §2): its counters
  // hold absolute positions, so the driver does not preset them to READY and the arm may start
  // in the scenario's q0.
  c.calibrated_at_power_up = true;
  return c;
}

class TrcRig final : public BoardRig {
 public:
  TrcRig() : card_(card_config()) {}

  std::string board_spec() const override {
    return "trc:sim@127.0.0.1:" + std::to_string(server_.port());
  }
  const char* robot() const override { return scenario::kRobotPuma560; }

  bool accept(const World& world, bool lockstep, std::chrono::nanoseconds timeout) override {
    present_angles(world, 0);
    trc::StepInputs inputs;
    inputs.lockstep = lockstep;
    return trc::accept_firmware(card_, server_, inputs, timeout) == trc::StepResult::kEndOfCycle;
  }

  void inject(const StepInjection& inj) override {
    for (std::size_t j = 0; j < scenario::kPumaJoints; ++j) {
      const std::int32_t delta = inj.glitch_counts[j] - glitch_applied_[j];
      if (delta != 0) {
        card_.glitch_encoder(j, delta);
        glitch_applied_[j] = inj.glitch_counts[j];
      }
    }
    card_.amp_fault(inj.amp_fault);
  }

  void present(const World& world, const HandStep&, std::uint64_t t_ns) override {
    present_angles(world, t_ns);
  }

  bool serve(const LinkInputs& in, std::chrono::nanoseconds timeout) override {
    trc::StepInputs inputs;
    inputs.t_sim_ns = in.t_sim_ns;
    inputs.sim_step = in.sim_step;
    inputs.lockstep = in.lockstep;
    inputs.din = in.hand != nullptr ? in.hand->din : 0U;
    inputs.ft_valid = in.hand != nullptr;
    if (in.hand != nullptr) {
      inputs.ft_rdt = in.hand->rdt;
    }
    inputs.inject = in.dropped ? wire::kInjectDropped : 0U;
    inputs.corrupt = in.corrupt;
    return trc::serve_step(card_, server_, inputs, timeout) == trc::StepResult::kEndOfCycle;
  }

  void idle() override {}

  Joints torques_Nm() const override {
    const trc::JointArray tau = card_.dac_torques_Nm();
    Joints out{};
    for (std::size_t j = 0; j < out.size() && j < tau.size(); ++j) {
      out[j] = tau[j];
    }
    return out;
  }
  bool power_on() const override { return card_.power_on(); }
  bool watchdog_tripped() const override { return card_.watchdog_tripped(); }
  bool holds_plant(double) const override { return false; }
  std::uint64_t rejected_datagrams() const override { return server_.rejected_datagrams(); }

 private:
  void present_angles(const World& world, std::uint64_t t_ns) {
    trc::JointArray q{};
    const Joints angles = joint_angles(world);
    for (std::size_t j = 0; j < q.size(); ++j) {
      q[j] = angles[j];
    }
    card_.set_joint_angles(q);
    card_.set_time_ns(t_ns);
  }

  trc::Trc004Emulator card_;
  trc::SimLinkServer server_;
  std::array<std::int32_t, scenario::kPumaJoints> glitch_applied_{};
};

}  // namespace

std::unique_ptr<BoardRig> make_trc_rig() {
  return std::make_unique<TrcRig>();
}

}  // namespace haptos::simboard
