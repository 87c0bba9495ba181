// The card between the simulated world and haptos-fw, one per robot: what the shared step loop of
// run.cpp needs from it, and nothing more (brief: one loop, a small per-board rig).
//   puma560     the TRC004 register emulator (sim/devices/trc) over the TRC sim link; the ATI
//               record rides in every snapshot (board_rig_trc.cpp)
//   phantom10a  the PHANToM interface card (sim/twins/phantom's emulator, sim/devices/phantom's
//               link) over the same port-level frames; the stylus starts docked in its inkwell
//               and the plant is held there until [plant] undock_s (board_rig_phantom.cpp)
// Per step the loop calls: inject() with the step's injections, present() with the plant's state
// (the card's counters, switches, clock), then serve() (one lockstep exchange: snapshot, the
// firmware's writes, end of cycle) or idle() when the firmware is stalled; then it reads the
// card's torques and power for the plant.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "fault_injector.hpp"
#include "haptos/scenario/scenario.hpp"
#include "operator_setup.hpp"
#include "trace.hpp"

namespace haptos::simboard {

// What a step's snapshot carries besides the card's registers.
struct LinkInputs {
  std::uint64_t t_sim_ns = 0;  // the plant's time (+ an injected lateness)
  std::uint32_t sim_step = 0;
  bool lockstep = true;
  const HandStep* hand = nullptr;  // switches and the F/T record
  bool dropped = false;            // kInjectDropped
  bool corrupt = false;            // a broken CRC
};

class BoardRig {
 public:
  BoardRig() = default;
  BoardRig(const BoardRig&) = delete;
  BoardRig& operator=(const BoardRig&) = delete;
  virtual ~BoardRig() = default;

  // haptos-fw's --board and --robot for this card's link.
  [[nodiscard]] virtual std::string board_spec() const = 0;
  [[nodiscard]] virtual const char* robot() const = 0;
  // Serves the firmware's open(); false when it did not finish within timeout per wait.
  [[nodiscard]] virtual bool accept(const World& world, bool lockstep, std::chrono::nanoseconds timeout) = 0;
  // The step's injected card faults (encoder glitches, amplifier fault).
  virtual void inject(const StepInjection& inj) = 0;
  // The plant side at time t: counters from the joint angles, switches, the card's clock.
  virtual void present(const World& world, const HandStep& hand, std::uint64_t t_ns) = 0;
  // One lockstep exchange; true when the firmware ended its cycle within timeout.
  [[nodiscard]] virtual bool serve(const LinkInputs& in, std::chrono::nanoseconds timeout) = 0;
  // A step without an exchange (firmware stall): the card's own cycle only.
  virtual void idle() = 0;
  // After the step's writes: what the motors apply (joint side, first n joints), power, watchdog.
  [[nodiscard]] virtual Joints torques_Nm() const = 0;
  [[nodiscard]] virtual bool power_on() const = 0;
  [[nodiscard]] virtual bool watchdog_tripped() const = 0;
  // The plant is held at rest this step (the PHANToM in its inkwell).
  [[nodiscard]] virtual bool holds_plant(double t_s) const = 0;
  [[nodiscard]] virtual std::uint64_t rejected_datagrams() const = 0;
};

// The rig of the scenario's robot. Throws std::runtime_error (one line) when its socket fails.
[[nodiscard]] std::unique_ptr<BoardRig> make_board_rig(const scenario::Scenario& s);

}  // namespace haptos::simboard
