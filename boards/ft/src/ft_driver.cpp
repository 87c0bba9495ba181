// F/T driver: sequence checks, averaged bias, counts -> mN / uN·m (see ft_driver.hpp).
#include "haptos/boards/ft/ft_driver.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "haptos/fx/q.hpp"

namespace haptos::boards::ft {
namespace {

constexpr std::int64_t kMilli = 1000;              // mN per N
constexpr std::int64_t kMicro = 1000000;           // uN·m per N·m
constexpr std::uint32_t kHalfRange = 0x80000000U;  // sequence differences at or above: behind
// At most 2^16 records in a tare (65 s at 1 kHz): their int64 sums of int32 counts stay far from
// overflow (|sum| < 2^47).
constexpr std::uint32_t kBiasAverageMax_records = 1U << 16U;

// round(counts * scale / den), ties away from zero; saturated to int32.
std::int32_t scaled(std::int64_t counts, std::int64_t scale, std::uint32_t den, bool& clipped) {
  if (den == 0U) {
    clipped = true;
    return 0;
  }
  const std::int64_t num = counts * scale;  // |counts| < 2^33, scale <= 1e6: fits
  const std::int64_t q = fx::detail::div_round(num, static_cast<std::int64_t>(den));
  if (q > std::numeric_limits<std::int32_t>::max()) {
    clipped = true;
    return std::numeric_limits<std::int32_t>::max();
  }
  if (q < std::numeric_limits<std::int32_t>::min()) {
    clipped = true;
    return std::numeric_limits<std::int32_t>::min();
  }
  return static_cast<std::int32_t>(q);
}

// One fresh record into a pending tare (ft_request_bias): the first sets the provisional zero,
// the last of bias_average_records replaces it by the mean.
void bias_add(const FtConfig& c, FtDriverState& s, const RdtRecord& r) {
  if (s.tare.taken == 0U) {
    s.bias_force_counts = r.force_counts;
    s.bias_torque_counts = r.torque_counts;
  }
  std::array<std::int32_t, 2 * kFtAxes> sample{};
  for (std::size_t a = 0; a < kFtAxes; ++a) {
    sample[a] = r.force_counts[a];
    sample[a + kFtAxes] = r.torque_counts[a];
  }
  const std::uint32_t n =
      std::clamp<std::uint32_t>(c.bias_average_records, 1U, kBiasAverageMax_records);
  std::array<std::int32_t, 2 * kFtAxes> mean{};
  if (!tare_add(s.tare, sample, n, mean)) {
    return;
  }
  for (std::size_t a = 0; a < kFtAxes; ++a) {
    s.bias_force_counts[a] = mean[a];
    s.bias_torque_counts[a] = mean[a + kFtAxes];
  }
  s.bias_requested = false;
}

FtReading reading_of(const FtConfig& c, const FtDriverState& s, wire::FtStatus status) {
  FtReading out{};
  out.status = status;
  if (status == wire::FtStatus::kFault || status == wire::FtStatus::kAbsent) {
    return out;  // a faulted wrench must not be used: report zero
  }
  bool clipped = false;
  for (std::size_t a = 0; a < kFtAxes; ++a) {
    const std::int64_t f =
        static_cast<std::int64_t>(s.last.force_counts[a]) - s.bias_force_counts[a];
    const std::int64_t t =
        static_cast<std::int64_t>(s.last.torque_counts[a]) - s.bias_torque_counts[a];
    out.force_sensor_mN[a] = ft_counts_to_mN(f, c.counts_per_N, clipped);
    out.torque_sensor_uNm[a] = ft_counts_to_uNm(t, c.counts_per_Nm, clipped);
  }
  if (clipped && out.status == wire::FtStatus::kOk) {
    out.status = wire::FtStatus::kSaturated;
  }
  return out;
}

}  // namespace

std::int32_t ft_counts_to_mN(std::int64_t counts, std::uint32_t counts_per_N,
                             bool& clipped) noexcept {
  return scaled(counts, kMilli, counts_per_N, clipped);
}

std::int32_t ft_counts_to_uNm(std::int64_t counts, std::uint32_t counts_per_Nm,
                              bool& clipped) noexcept {
  return scaled(counts, kMicro, counts_per_Nm, clipped);
}

void ft_reset(FtDriverState& s) noexcept {
  s = FtDriverState{};
}

void ft_request_bias(FtDriverState& s) noexcept {
  s.bias_requested = true;
  tare_restart(s.tare);
}

FtReading ft_update(const FtConfig& c, FtDriverState& s, const std::uint8_t* rdt,
                    std::size_t n) noexcept {
  RdtRecord r{};
  if (!decode_rdt(rdt, n, r)) {
    return FtReading{wire::FtStatus::kFault, false, {}, {}};
  }
  bool fresh = !s.have_record;
  if (s.have_record) {
    const std::uint32_t diff = r.rdt_sequence - s.last_rdt_sequence;  // mod 2^32
    if (diff == 0U || diff >= kHalfRange) {
      ++s.stale_records;
    } else {
      s.lost_records += diff - 1U;
      fresh = true;
    }
  }
  if (fresh) {
    s.have_record = true;
    s.last_rdt_sequence = r.rdt_sequence;
    s.last = r;
    s.stale_run_cycles = 0;
    if (s.bias_requested) {
      bias_add(c, s, r);
    }
  } else if (s.stale_run_cycles < std::numeric_limits<std::uint32_t>::max()) {
    ++s.stale_run_cycles;
  }
  const wire::FtStatus status = s.stale_run_cycles > c.stale_limit_cycles
                                    ? wire::FtStatus::kFault
                                    : ft_status_of(s.last.status);
  FtReading out = reading_of(c, s, status);
  out.fresh = fresh;
  return out;
}

FtReading ft_absent(FtDriverState& s) noexcept {
  s.have_record = false;
  return FtReading{};
}

}  // namespace haptos::boards::ft
