// ATI Net F/T RDT record: the 36-byte big-endian datagram the sensor streams over UDP 49152
// (ref devices.md §3.1), its decode/encode, and the status word's meaning. Firmware-side: plain
// integers, no heap. The encoder is for the sim board's sensor model (sim/devices/ati).
//
//   offset  0  u32 rdt_sequence   +1 per datagram (loss and reordering)
//   offset  4  u32 ft_sequence    the sensor's internal sample number
//   offset  8  u32 status         system status code (ft_status_of)
//   offset 12  i32 Fx, Fy, Fz     force counts  (divide by counts per force unit, cfgcpf)
//   offset 24  i32 Tx, Ty, Tz     torque counts (divide by counts per torque unit, cfgcpt)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/wire/port_snapshot_frame.hpp"
#include "haptos/wire/sensor_frame.hpp"

namespace haptos::boards::ft {

inline constexpr std::size_t kRdtRecord_B = 36;
static_assert(kRdtRecord_B == wire::kFtRdtRecord_B);
inline constexpr std::size_t kFtAxes = 3;

inline constexpr std::size_t kRdtSequenceAt_B = 0;
inline constexpr std::size_t kFtSequenceAt_B = 4;
inline constexpr std::size_t kStatusAt_B = 8;
inline constexpr std::size_t kForceAt_B = 12;
inline constexpr std::size_t kTorqueAt_B = 24;
inline constexpr std::size_t kRdtWord_B = 4;
static_assert(kTorqueAt_B + kFtAxes * kRdtWord_B == kRdtRecord_B);

// Status word bits that matter to the driver (devices.md §3.1 status table).
inline constexpr std::uint32_t kRdtStatusErrorSummary = 0x80000000U;    // bit 31
inline constexpr std::uint32_t kRdtStatusSaturation = 0x00020000U;      // bit 17: saturation / A/D
inline constexpr std::uint32_t kRdtStatusMonitorLatched = 0x00010000U;  // bit 16
// Summary + monitor condition only: a warning, the data is good.
inline constexpr std::uint32_t kRdtStatusWarningOnly =
    kRdtStatusErrorSummary | kRdtStatusMonitorLatched;

struct RdtRecord {
  std::uint32_t rdt_sequence = 0;
  std::uint32_t ft_sequence = 0;
  std::uint32_t status = 0;
  std::array<std::int32_t, kFtAxes> force_counts{};   // Fx, Fy, Fz
  std::array<std::int32_t, kFtAxes> torque_counts{};  // Tx, Ty, Tz

  bool operator==(const RdtRecord&) const = default;
};

// Decodes one record from p[0..n); false (out untouched) unless n == kRdtRecord_B.
bool decode_rdt(const std::uint8_t* p, std::size_t n, RdtRecord& out) noexcept;
// Writes r as kRdtRecord_B big-endian bytes.
void encode_rdt(const RdtRecord& r, std::array<std::uint8_t, kRdtRecord_B>& out) noexcept;

// Status word -> FtStatus: 0 ok; saturation bit (17) set -> kSaturated (unless another error bit
// is set too); exactly summary + monitor latched (0x80010000) -> ok (a warning); anything else
// non-zero -> kFault.
wire::FtStatus ft_status_of(std::uint32_t status) noexcept;

}  // namespace haptos::boards::ft
