// The emulator's register semantics, item by item of trc.md §8.
#include "haptos/sim/devices/trc/trc004_emulator.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "haptos/boards/trc/access.hpp"
#include "haptos/boards/trc/conversions.hpp"

namespace haptos::sim::devices::trc {
namespace {

using namespace haptos::boards::trc;

const JointArray kReady = {0.0, -std::numbers::pi / 2, std::numbers::pi / 2, 0.0, 0.0, 0.0};

TEST(Trc004Emulator, ReadyReadsTheOffsets) {
  Trc004Emulator em;
  em.set_joint_angles(kReady);
  for (std::size_t j = 0; j < kTrcJoints; ++j) {
    EXPECT_EQ(em.read16(enc_count_offset(j)), static_cast<std::uint16_t>(kEncOffset_counts[j]));
  }
}

TEST(Trc004Emulator, PresetAndGlitchShiftTheCounter) {
  Trc004Emulator em;
  em.set_joint_angles(kReady);
  em.write16(enc_load_offset(0), 1234);
  EXPECT_EQ(em.counter(0), 1234);
  JointArray q = kReady;
  q[0] = 1000 * 1.0035e-4;  // +1000 counts
  em.set_joint_angles(q);
  EXPECT_EQ(em.counter(0), 2234);
  em.glitch_encoder(0, -3);
  EXPECT_EQ(em.counter(0), 2231);
  em.write16(enc_load_offset(1), 0xFFFF);  // presets wrap like the 16-bit counter
  EXPECT_EQ(static_cast<std::int16_t>(em.counter(1)), -1);
}

// Index pulses at counter values ≡ phase (mod cpr); an armed latch captures the count at the pulse
// and its STATUS flag reads 0 until the enable bit is cleared.
TEST(Trc004Emulator, IndexLatchesAtThePhaseAndIsActiveLow) {
  Trc004Config fresh{};
  fresh.calibrated_at_power_up = false;  // DISCRETE writes below carry no CALIB bit either way
  Trc004Emulator em(fresh);
  em.set_joint_angles(kReady);
  EXPECT_NE(em.status() & status_index_flag(0), 0U) << "no capture yet: flag 1";
  em.write16(kDiscreteReg, kDiscreteIndexEnableAll);
  JointArray q = kReady;
  q[0] = 150 * 1.0035e-4;  // J1 from 0 to +150 counts: crosses its index at 70
  em.set_joint_angles(q);
  EXPECT_EQ(em.status() & status_index_flag(0), 0U) << "captured: flag 0";
  EXPECT_EQ(em.read16(enc_index_offset(0)), 70);
  q[0] = 1150 * 1.0035e-4;  // crosses 1070 too, but the latch holds
  em.set_joint_angles(q);
  EXPECT_EQ(em.read16(enc_index_offset(0)), 70);
  em.write16(kDiscreteReg,
             static_cast<std::uint16_t>(kDiscreteIndexEnableAll & ~discrete_index_enable(0)));
  EXPECT_NE(em.status() & status_index_flag(0), 0U) << "clearing the enable clears the flag";
  em.write16(kDiscreteReg, kDiscreteIndexEnableAll);
  q[0] = 2100 * 1.0035e-4;
  em.set_joint_angles(q);
  EXPECT_EQ(em.read16(enc_index_offset(0)), 2070);
  // J6 (rev E: 500 counts per motor rev) has its index at −905 ≡ 95 (mod 500).
  q = kReady;
  q[5] = 120 * -1.6377e-4;  // encoder counts 0 -> 120 (θ6 = q6 at q4 = q5 = 0)
  em.set_joint_angles(q);
  EXPECT_EQ(em.status() & status_index_flag(5), 0U);
  EXPECT_EQ(em.read16(enc_index_offset(5)), 95);
}

TEST(Trc004Emulator, AdcIsBusyForTheConfiguredPollsThenReadsThePot) {
  Trc004Config c{};
  c.adc_busy_polls = 4;
  Trc004Emulator em(c);
  JointArray q = kReady;
  q[2] = 0.5;
  em.set_joint_angles(q);
  em.write16(kAdcMuxSelect, adc_mux_word(2));
  int busy = 0;
  while ((em.read16(kStatusReg) & kStatusAdcBusy) != 0U && busy < 100) {
    ++busy;
  }
  EXPECT_EQ(busy, 4);
  const double expected = c.pot_raw_at_zero[2] + c.pot_raw_per_rad[2] * 0.5;
  const std::uint16_t raw = em.read16(kAdcValue);
  EXPECT_EQ(raw & 0x000F, 0) << "left-justified 12 bits";
  EXPECT_NEAR(raw, expected, 16.0) << "one 12-bit LSB";
}

TEST(Trc004Emulator, PowerFollowsThePowerBitAndItsGates) {
  Trc004Emulator em;
  EXPECT_FALSE(em.power_on());
  em.write16(kDiscreteReg, kDiscretePower);
  EXPECT_TRUE(em.power_on());
  EXPECT_NE(em.status() & kStatusPowerOn, 0U);
  em.set_power_permit(false);  // E-stop chain open
  EXPECT_FALSE(em.power_on());
  em.set_power_permit(true);
  em.amp_fault(true);
  EXPECT_FALSE(em.power_on());
  EXPECT_EQ(em.dac_torques_Nm(), JointArray{}) << "no torque without power";
  em.amp_fault(false);
  em.write16(dac_offset(0), 0x800 + 200);
  EXPECT_NEAR(em.dac_torques_Nm()[0], 200 / 19.99, 1e-12);
  em.write16(dac_offset(3), 0x800 + 200);
  EXPECT_NEAR(em.dac_torques_Nm()[3], 200 / -84.80, 1e-12);
}

// No end-of-cycle write for longer than the timeout: DACs to 0x800 and power off until POWER_BIT
// goes 0 then 1.
TEST(Trc004Emulator, HardwareWatchdogTripsAndNeedsPowerReRequest) {
  Trc004Config c{};
  c.watchdog_timeout_ns = 5000000;  // 5 ms
  Trc004Emulator em(c);
  wire::PortWriteFrame w{};
  w.flags = wire::kPortWriteEndOfCycle;
  ASSERT_TRUE(wire::port_write_push(w, kDiscreteReg, kDiscretePower));
  ASSERT_TRUE(wire::port_write_push(w, dac_offset(1), 0x900));
  for (std::uint64_t t = 1000000; t <= 5000000; t += 1000000) {
    em.set_time_ns(t);
    em.apply(w);
  }
  EXPECT_TRUE(em.power_on());
  em.set_time_ns(10000000);  // exactly 5 ms after the last end-of-cycle: not yet
  EXPECT_FALSE(em.watchdog_tripped());
  em.set_time_ns(10000001);
  EXPECT_TRUE(em.watchdog_tripped());
  EXPECT_FALSE(em.power_on());
  EXPECT_EQ(em.dac_codes()[1], kDacZeroCode);
  em.apply(w);  // the firmware comes back, still requesting power
  EXPECT_FALSE(em.power_on()) << "power stays off until POWER_BIT is cleared and set again";
  em.write16(kDiscreteReg, 0);
  em.write16(kDiscreteReg, kDiscretePower);
  EXPECT_TRUE(em.power_on());
}

TEST(Trc004Emulator, CalibLatchesAndSurvivesTheOddInitWrite) {
  Trc004Config fresh{};
  fresh.calibrated_at_power_up = false;
  Trc004Emulator em(fresh);
  EXPECT_EQ(em.status() & kStatusCalib, 0U);
  em.write16(kDiscreteReg, kDiscreteCalib);
  EXPECT_NE(em.status() & kStatusCalib, 0U);
  // ROBOT.C's init write with the arm unpowered: (STATUS & 0xC000) >> 8 = 0.
  em.write16(kDiscreteReg,
             static_cast<std::uint16_t>((em.status() & kInitStatusKeepMask) >> kInitStatusShift));
  EXPECT_NE(em.status() & kStatusCalib, 0U) << "the calibration survives the init sequence";
  em.write16(kDiscreteReg, static_cast<std::uint16_t>(kStatusPowerOn >> kInitStatusShift));
  EXPECT_EQ(em.discrete(), kDiscreteJt6Overflow) << "the odd write is accepted as written";
  EXPECT_NE(Trc004Emulator().status() & kStatusCalib, 0U) << "default: calibrated at power-up";
}

TEST(Trc004Emulator, SnapshotIsTheReadWindow) {
  Trc004Emulator em;
  em.write16(enc_load_offset(4), 4321);
  wire::PortSnapshotFrame s{};
  em.snapshot(s);
  EXPECT_EQ(wire::snapshot_reg(s, enc_count_offset(4)), 4321);
  EXPECT_EQ(wire::snapshot_reg(s, kStatusReg), em.status());
  EXPECT_EQ(wire::snapshot_reg(s, kDacBase), 0) << "write-only words read 0";
}

}  // namespace
}  // namespace haptos::sim::devices::trc
