// The OptoForce HEX-E six-axis F/T sensor between the UR5e's flange and the handle (seed 002 §5.4),
// at its "General DAQ" protocol (devices.md §2): the 22-byte 6-axis data frame, the 9-byte
// configuration command and its 7-byte reply, counts -> N and N·m through the sensitivity (counts
// at nominal capacity, eq. 5.1), the offset and drift taken from the first samples, the gravity of
// the sensor's moving part and of the handle removed through the adjoint (eq. 3.48), and overload
// against the nominal capacity. Firmware side: integers and fixed point only, no heap.
//
//   data frame (BE):  0 AA 07 08 10 | 4 u16 sample counter | 6 u16 status | 8.. 6 x i16 Fx Fy Fz
//                     Tx Ty Tz (counts) | 20 u16 checksum = the sum of bytes 0..19
//   config (BE):      AA 00 32 03 speed filter zero csH csL, checksum 0xDF + speed + filter + zero
//                     speed = 1000 / rate (0 stop, 1 -> 1 kHz, 10 -> 100 Hz default); filter 0..6
//                     (0 none, 4 = 15 Hz default); zero 255 tare, 0 remove the tare
//   reply:            AA 00 50 01 err csH csL (err 0 = accepted)
//   status word:      bits 4..9 overload Tz Ty Tx Fz Fy Fx; bits 10..12 sensor error, 13..15 DAQ
//                     error (devices.md §2.4)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/boards/ft/running_tare.hpp"
#include "haptos/fx/q.hpp"
#include "haptos/fx/rotation.hpp"
#include "haptos/fx/vec.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::ft {

inline constexpr std::size_t kOptoAxes = 6;  // Fx Fy Fz Tx Ty Tz
inline constexpr std::size_t kOptoFrame_B = 22;
inline constexpr std::size_t kOptoConfig_B = 9;
inline constexpr std::size_t kOptoReply_B = 7;
inline constexpr std::array<std::uint8_t, 4> kOptoDataHeader = {0xAA, 0x07, 0x08, 0x10};
inline constexpr std::array<std::uint8_t, 4> kOptoConfigHeader = {0xAA, 0x00, 0x32, 0x03};
inline constexpr std::array<std::uint8_t, 4> kOptoReplyHeader = {0xAA, 0x00, 0x50, 0x01};
inline constexpr std::size_t kOptoCounterAt_B = 4;
inline constexpr std::size_t kOptoStatusAt_B = 6;
inline constexpr std::size_t kOptoDataAt_B = 8;
inline constexpr std::size_t kOptoChecksumAt_B = 20;
static_assert(kOptoDataAt_B + 2 * kOptoAxes == kOptoChecksumAt_B);
static_assert(kOptoChecksumAt_B + 2 == kOptoFrame_B);

inline constexpr std::uint16_t kOptoStatusOverloadMask = 0x03F0U;  // bits 4..9
inline constexpr std::uint16_t kOptoStatusErrorMask = 0xFC00U;     // bits 10..15
inline constexpr std::uint16_t kOptoOverloadTzBit = 1U << 4U;      // Tz Ty Tx Fz Fy Fx: bits 4..9

inline constexpr std::uint32_t kOptoBaseRate_Hz = 1000;  // speed code = 1000 / rate
inline constexpr std::uint8_t kOptoSpeedDefault = 10;    // 100 Hz (seed 002 §5.4)
inline constexpr std::uint8_t kOptoFilterDefault = 4;    // 15 Hz
inline constexpr std::uint8_t kOptoFilterMax = 6;
inline constexpr std::uint8_t kOptoZeroTare = 255;
inline constexpr std::uint8_t kOptoZeroRemove = 0;

struct OptoFrame {
  std::uint16_t counter = 0;
  std::uint16_t status = 0;
  std::array<std::int16_t, kOptoAxes> counts{};
  bool operator==(const OptoFrame&) const = default;
};

struct OptoConfigCommand {
  std::uint8_t speed = kOptoSpeedDefault;
  std::uint8_t filter = kOptoFilterDefault;
  std::uint8_t zero = kOptoZeroRemove;
  bool operator==(const OptoConfigCommand&) const = default;
};

// False (out untouched) unless p[0..n) is exactly one frame with its header and checksum.
bool decode_opto_frame(const std::uint8_t* p, std::size_t n, OptoFrame& out) noexcept;
void encode_opto_frame(const OptoFrame& f, std::array<std::uint8_t, kOptoFrame_B>& out) noexcept;
bool decode_opto_config(const std::uint8_t* p, std::size_t n, OptoConfigCommand& out) noexcept;
void encode_opto_config(const OptoConfigCommand& c,
                        std::array<std::uint8_t, kOptoConfig_B>& out) noexcept;
// The reply with error code err; decode gives the error code through `err`.
void encode_opto_reply(std::uint8_t err, std::array<std::uint8_t, kOptoReply_B>& out) noexcept;
bool decode_opto_reply(const std::uint8_t* p, std::size_t n, std::uint8_t& err) noexcept;
// The speed code of a sample rate: 1000 / rate, rounded; 0 for a rate outside 1..1000 Hz.
[[nodiscard]] std::uint8_t opto_speed_code(std::uint32_t rate_Hz) noexcept;

// The sensitivity report (seed 002 Table 5.2, Appendix C): counts at nominal capacity and the
// nominal capacity, per axis. F[N] = counts / counts_nc * nc (eq. 5.1). HEX-E v1: 200 N on every
// force axis at 2000 counts, 10 N·m (x, y) at 10000 counts, 6.5 N·m (z) at 6500 counts.
struct OptoSensitivity {
  std::array<std::int32_t, kOptoAxes> counts_nc = {2000, 2000, 2000, 10000, 10000, 6500};
  std::array<std::int32_t, kOptoAxes> capacity_milli = {200000, 200000, 200000, 10000, 10000, 6500};
};

// The load the sensor carries beyond the hand: its own moving part and the handle, mass and
// centre of mass in the sensing frame. ASSUMPTION (no source gives them): OptoForce quotes
// 0.35 kg for a HEX-E, about half of it on the tool side; the 3D-printed handle of seed 002
// Fig. 5.2 about 0.15 kg, 60 mm out along the sensor's z.
struct OptoLoad {
  fx::Q<16> mass_kg = fx::Q<16>::from_double(0.325);  // sensor tool side 0.175 + handle 0.15
  fx::Vec<3, fx::Q<16>> com_sensor_m{{fx::Q<16>::zero(), fx::Q<16>::zero(),
                                      fx::Q<16>::from_double(0.035)}};
};

// Seed 002 §5.4: the first 100 samples give the offset (and with it the drift since the last
// calibration), the sensor held still.
inline constexpr std::uint32_t kOptoBiasSamples = 100;

struct OptoDriverConfig {
  OptoSensitivity sensitivity{};
  OptoLoad load{};
  fx::Vec<3, fx::Q<16>> g_base_m_per_s2{{fx::Q<16>::zero(), fx::Q<16>::zero(),
                                         fx::Q<16>::from_double(-9.81)}};
  std::uint32_t bias_samples = kOptoBiasSamples;
};

struct OptoDriverState {
  std::uint32_t samples = 0;    // frames accepted so far
  std::uint32_t bad_frames = 0;  // checksum or header failures
  std::uint16_t last_counter = 0;
  std::uint32_t lost_samples = 0;  // counter gaps
  RunningTare<kOptoAxes> tare{};  // Σ (reading - gravity), mN and mN·m, of the first samples
  std::array<std::int32_t, kOptoAxes> offset_milli{};    // the mean, once `samples` reaches N
};

// One compensated reading: the hand's wrench at the sensing origin, sensor axes, mN and µN·m
// (the SensorFrame's units); status kOk, kSaturated (an axis at or beyond its nominal capacity, or
// the sensor's own overload bits) or kFault (a bad frame or an error bit). kAbsent while the bias
// is still being taken.
struct OptoReading {
  wire::FtStatus status = wire::FtStatus::kAbsent;
  std::array<std::int32_t, 3> force_mN{};
  std::array<std::int32_t, 3> torque_uNm{};
};

// The wrench of the counts in mN and mN·m (eq. 5.1), rounded.
[[nodiscard]] std::array<std::int32_t, kOptoAxes> opto_counts_to_milli(
    const OptoSensitivity& s, const std::array<std::int16_t, kOptoAxes>& counts) noexcept;

// The weight of the load in the sensing frame, [f mN; m mN·m] about the sensing origin: f = m R_sᵀ g,
// m = c x f (the adjoint of eq. 3.48 moving the load's weight to the sensor).
[[nodiscard]] std::array<std::int32_t, kOptoAxes> opto_gravity_milli(
    const OptoDriverConfig& c, const fx::Rot3& R_base_sensor) noexcept;

// One frame (bytes as received) at the sensor orientation R_base_sensor (the robot's FK).
OptoReading opto_update(const OptoDriverConfig& c, OptoDriverState& s, const std::uint8_t* frame,
                        std::size_t n, const fx::Rot3& R_base_sensor) noexcept;

}  // namespace haptos::boards::ft
