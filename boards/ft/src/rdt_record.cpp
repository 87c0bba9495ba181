// ATI Net F/T RDT record codec and status mapping (ref devices.md §3.1).
#include "haptos/boards/ft/rdt_record.hpp"

namespace haptos::boards::ft {
namespace {

constexpr unsigned kByte_bits = 8;

std::uint32_t get_be32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < kRdtWord_B; ++i) {
    v = (v << kByte_bits) | p[i];
  }
  return v;
}

void put_be32(std::uint8_t* p, std::uint32_t v) {
  for (std::size_t i = 0; i < kRdtWord_B; ++i) {
    p[kRdtWord_B - 1 - i] = static_cast<std::uint8_t>(v >> (kByte_bits * i));
  }
}

}  // namespace

bool decode_rdt(const std::uint8_t* p, std::size_t n, RdtRecord& out) noexcept {
  if (p == nullptr || n != kRdtRecord_B) {
    return false;
  }
  RdtRecord r{};
  r.rdt_sequence = get_be32(p + kRdtSequenceAt_B);
  r.ft_sequence = get_be32(p + kFtSequenceAt_B);
  r.status = get_be32(p + kStatusAt_B);
  for (std::size_t a = 0; a < kFtAxes; ++a) {
    r.force_counts[a] = static_cast<std::int32_t>(get_be32(p + kForceAt_B + kRdtWord_B * a));
    r.torque_counts[a] = static_cast<std::int32_t>(get_be32(p + kTorqueAt_B + kRdtWord_B * a));
  }
  out = r;
  return true;
}

void encode_rdt(const RdtRecord& r, std::array<std::uint8_t, kRdtRecord_B>& out) noexcept {
  put_be32(out.data() + kRdtSequenceAt_B, r.rdt_sequence);
  put_be32(out.data() + kFtSequenceAt_B, r.ft_sequence);
  put_be32(out.data() + kStatusAt_B, r.status);
  for (std::size_t a = 0; a < kFtAxes; ++a) {
    put_be32(out.data() + kForceAt_B + kRdtWord_B * a,
             static_cast<std::uint32_t>(r.force_counts[a]));
    put_be32(out.data() + kTorqueAt_B + kRdtWord_B * a,
             static_cast<std::uint32_t>(r.torque_counts[a]));
  }
}

wire::FtStatus ft_status_of(std::uint32_t status) noexcept {
  if (status == 0U || status == kRdtStatusWarningOnly) {
    return wire::FtStatus::kOk;
  }
  // Saturation with at most the summary and monitor bits beside it: the data is clipped, not bad.
  if ((status & kRdtStatusSaturation) != 0U &&
      (status & ~(kRdtStatusSaturation | kRdtStatusWarningOnly)) == 0U) {
    return wire::FtStatus::kSaturated;
  }
  return wire::FtStatus::kFault;
}

}  // namespace haptos::boards::ft
