// The F/T driver state machine over RDT records: sequence checks, software bias (tare), counts ->
// mN / uN·m. Firmware-side: integers only (int64 intermediates), no heap.
//
// A record is fresh when its rdt_sequence is ahead of the last one accepted (unsigned difference
// 1..2^31); a gap of d counts d - 1 lost records. A record whose difference is < 1 (a duplicate
// or a reordered old datagram) is dropped, as ATI's reference drivers do (devices.md §3.1), and
// the previous reading is kept; after stale_limit stale cycles in a row the reading is a fault.
#pragma once

#include <array>
#include <cstdint>

#include "haptos/boards/ft/rdt_record.hpp"
#include "haptos/boards/ft/running_tare.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::ft {

// Counts per unit from the sensor's netftapi2.xml (cfgcpf, cfgcpt). The default 1 000 000 counts
// per N and 1 000 000 counts per N·m is the common calibration (devices.md §3.1: "common but not
// universal"); read the sensor's values on a real rig.
inline constexpr std::uint32_t kDefaultCountsPerN = 1000000;
inline constexpr std::uint32_t kDefaultCountsPerNm = 1000000;
inline constexpr std::uint32_t kDefaultStaleLimit_cycles = 10;
// Fresh records averaged into a tare. One record carries one sample of the transducer's white
// noise (σ 1/16 N and 1/1333 N·m per axis for the Delta-class sensor, sim/devices/ati), and a tare
// taken from it subtracts that one sample from every later reading as a constant offset: issue 6's
// dumbbell-roll measured (-123, -64, -9) mN and (0.68, 0.45, -0.52) mN·m at rest, 2.0, 1.0, 0.1 σ
// and 0.9, 0.6, 0.7 σ. The mean of n records leaves σ/√n: 64 records (64 ms at 1 kHz, over before
// a scenario arms at 0.1 s) leave 7.8 mN and 0.09 mN·m.
inline constexpr std::uint32_t kDefaultBiasAverage_records = 64;

struct FtConfig {
  std::uint32_t counts_per_N = kDefaultCountsPerN;    // cfgcpf, with scfgfu = N
  std::uint32_t counts_per_Nm = kDefaultCountsPerNm;  // cfgcpt, with scfgtu = N·m
  std::uint32_t stale_limit_cycles = kDefaultStaleLimit_cycles;
  std::uint32_t bias_average_records = kDefaultBiasAverage_records;  // clamped to 1 .. 65536
};

struct FtDriverState {
  bool have_record = false;
  bool bias_requested = false;  // a tare is being averaged over the next fresh records
  RunningTare<2 * kFtAxes> tare{};  // the fresh records summed so far: Fx Fy Fz Tx Ty Tz
  std::uint32_t last_rdt_sequence = 0;
  std::uint32_t lost_records = 0;   // sum of sequence gaps
  std::uint32_t stale_records = 0;  // duplicates / reordered records dropped
  std::uint32_t stale_run_cycles = 0;
  std::array<std::int32_t, kFtAxes> bias_force_counts{};
  std::array<std::int32_t, kFtAxes> bias_torque_counts{};
  RdtRecord last{};
};

struct FtReading {
  wire::FtStatus status = wire::FtStatus::kAbsent;
  bool fresh = false;  // this call accepted a record it had not seen
  std::array<std::int32_t, kFtAxes> force_sensor_mN{};
  std::array<std::int32_t, kFtAxes> torque_sensor_uNm{};
};

// Forget everything (bias included): the sensor is absent until the next record.
void ft_reset(FtDriverState& s) noexcept;
// Tare: the mean of the next bias_average_records fresh records becomes the zero of every channel
// (rounded to the nearest count). Until the mean is complete the first of them is the zero, so the
// readings start at zero at once and then step by the mean's correction (a few σ/√n).
void ft_request_bias(FtDriverState& s) noexcept;

// One cycle with a record (bytes as received). Bytes that do not form a record give kFault.
FtReading ft_update(const FtConfig& c, FtDriverState& s, const std::uint8_t* rdt,
                    std::size_t n) noexcept;
// One cycle without a sensor sample (no sensor fitted): kAbsent, zero wrench.
FtReading ft_absent(FtDriverState& s) noexcept;

// counts / counts_per_unit scaled to milli- (force) or micro- (torque) units, rounded to nearest,
// saturated to int32; `clipped` is set when the result did not fit.
std::int32_t ft_counts_to_mN(std::int64_t counts, std::uint32_t counts_per_N,
                             bool& clipped) noexcept;
std::int32_t ft_counts_to_uNm(std::int64_t counts, std::uint32_t counts_per_Nm,
                              bool& clipped) noexcept;

}  // namespace haptos::boards::ft
