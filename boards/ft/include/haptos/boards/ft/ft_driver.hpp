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
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::ft {

// Counts per unit from the sensor's netftapi2.xml (cfgcpf, cfgcpt). The default 1 000 000 counts
// per N and 1 000 000 counts per N·m is the common calibration (devices.md §3.1: "common but not
// universal"); read the sensor's values on a real rig.
inline constexpr std::uint32_t kDefaultCountsPerN = 1000000;
inline constexpr std::uint32_t kDefaultCountsPerNm = 1000000;
inline constexpr std::uint32_t kDefaultStaleLimit_cycles = 10;

struct FtConfig {
  std::uint32_t counts_per_N = kDefaultCountsPerN;    // cfgcpf, with scfgfu = N
  std::uint32_t counts_per_Nm = kDefaultCountsPerNm;  // cfgcpt, with scfgtu = N·m
  std::uint32_t stale_limit_cycles = kDefaultStaleLimit_cycles;
};

struct FtDriverState {
  bool have_record = false;
  bool bias_requested = false;  // the next fresh record becomes the bias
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
// Tare: the next fresh record is taken as the zero of every channel.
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
