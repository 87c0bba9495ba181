// Trc004Emulator: the TRC004 (+ TRC006) PUMA card at the register level, for the sim board
// (ref trc.md §8 checklist). Double precision for the plant side; register semantics exactly as
// the driver (boards/trc) and ROBOT.C expect them:
//   - counters: round(θ/encoderScale) + encoderOffset of the plant's encoder angles (§3 inverted:
//     θ2 = q2 + π/2, θ3 = q3 − π/2, θ5 = q5 + c45·q4, θ6 = q6 + c46·q4 + c56·θ5), plus any preset
//     and injected glitch, wrapped to 16 bits;
//   - index pulses once per motor revolution at the PT phases (counts ≡ phase mod cpr); an armed
//     latch (DISCRETE bit 8+j) captures the count and drives its STATUS flag to 0 (active low),
//     held until the enable bit is written 0 (flag back to 1) and 1 again;
//   - A/D: a mux/start write makes STATUS bit 14 busy for adc_busy_polls STATUS reads (or
//     snapshots), then ADC_VALUE holds the joint's pot value (linear pot model, left-justified);
//   - power: STATUS bit 15 = POWER_BIT && power permit (E-stop chain / ARM POWER button) && no
//     amp fault && watchdog not tripped;
//   - optional hardware watchdog: no end-of-cycle PortWrite for watchdog_timeout_ns of sim time ->
//     DACs forced to 0x800 and power dropped until POWER_BIT is written 0 and then 1;
//   - STATUS bit 6 (CALIB) is set by writing DISCRETE bit 6 and then latched until the card powers
//     up again: ROBOT.C's init write (STATUS & 0xC000) >> 8 normally has bit 6 clear, so a plain
//     mirror would wipe the calibration that system_init is meant to trust (trc.md §2, §10).
//     Default: calibrated at power-up (the counters match the plant, as after a calibration run),
//     so a HIL run may start in any pose; false emulates a fresh card, whose init zeroes the
//     counters with the arm assumed in READY.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/trc/puma_tables.hpp"
#include "haptos/boards/trc/registers.hpp"
#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/port_write_frame.hpp"

namespace haptos::sim::devices::trc {

namespace btrc = haptos::boards::trc;
using JointArray = std::array<double, btrc::kTrcJoints>;

// "Magic number" index counts (§3): the PT entries nearest READY, one per joint.
inline constexpr std::array<std::int32_t, btrc::kTrcJoints> kIndexPhase_counts = {70,   -371, 332,
                                                                                  -240, -222, -905};

struct Trc004Config {
  btrc::TrcRevision revision = btrc::TrcRevision::kRevE;
  std::array<std::int32_t, btrc::kTrcJoints> index_phase_counts = kIndexPhase_counts;
  std::uint32_t adc_busy_polls = 3;       // STATUS reads with bit 14 set after an A/D start
  std::uint64_t watchdog_timeout_ns = 0;  // 0: no hardware watchdog (trc.md §5: unknown)
  bool calibrated_at_power_up = true;     // STATUS bit 6 at start (see above)
  // Linear pot model: raw16 = pot_raw_at_zero + pot_raw_per_rad · q (clamped, & 0xFFF0).
  std::array<double, btrc::kTrcJoints> pot_raw_at_zero = {8496, 8496, 8496, 8496, 8496, 5584};
  std::array<double, btrc::kTrcJoints> pot_raw_per_rad = {4000, 4000, 4000, 4000, 4000, 4000};
};

class Trc004Emulator {
 public:
  explicit Trc004Emulator(const Trc004Config& config = {});

  // Plant side.
  void set_joint_angles(const JointArray& q_rad);   // link-side angles, DH/VAL convention
  void set_time_ns(std::uint64_t t_sim_ns);         // advances the watchdog clock
  [[nodiscard]] JointArray dac_torques_Nm() const;  // what the DACs command; 0 without power
  [[nodiscard]] std::array<std::uint16_t, btrc::kTrcJoints> dac_codes() const;  // after protections
  [[nodiscard]] bool power_on() const;
  void set_power_permit(bool permit);  // E-stop chain closed and ARM POWER pressed
  void glitch_encoder(std::size_t joint, std::int32_t counts);  // counter jumps by counts
  void amp_fault(bool faulted);                                 // amplifier drops power
  [[nodiscard]] bool watchdog_tripped() const { return watchdog_tripped_; }

  // Card side (the PC's port accesses).
  void apply(
      const wire::PortWriteFrame& frame);  // writes in order; end_of_cycle feeds the watchdog
  void write16(std::uint8_t offset, std::uint16_t value);
  [[nodiscard]] std::uint16_t read16(std::uint8_t offset);  // a STATUS read counts as an A/D poll
  // The read window (counts as one A/D poll); fills trc_regs only.
  void snapshot(wire::PortSnapshotFrame& out);

  [[nodiscard]] std::uint16_t discrete() const { return discrete_; }
  [[nodiscard]] std::uint16_t counter(std::size_t joint) const;
  [[nodiscard]] std::uint16_t status() const;

 private:
  [[nodiscard]] std::int64_t motor_counts(std::size_t j) const;
  void update_index(std::size_t j, std::int64_t before, std::int64_t after);
  [[nodiscard]] std::uint16_t pot_raw(std::size_t chan) const;
  void poll_adc();

  Trc004Config config_;
  JointArray q_rad_{};
  std::array<std::int64_t, btrc::kTrcJoints> motor_{};        // encoder counts of the plant
  std::array<std::int64_t, btrc::kTrcJoints> count_shift_{};  // preset + glitch: counter − motor
  std::array<std::uint16_t, btrc::kTrcJoints> index_latch_{};
  std::array<bool, btrc::kTrcJoints> index_captured_{};
  std::array<std::uint16_t, btrc::kTrcJoints> dac_{};
  std::uint16_t discrete_ = 0;
  std::uint16_t adc_value_ = 0;
  std::uint32_t adc_busy_left_ = 0;
  std::uint64_t t_ns_ = 0;
  std::uint64_t last_end_of_cycle_ns_ = 0;
  bool permit_ = true;
  bool amp_fault_ = false;
  bool watchdog_tripped_ = false;
  bool calib_status_ = false;
  bool have_angles_ = false;  // the first angles place the motors without crossing any index
};

}  // namespace haptos::sim::devices::trc
