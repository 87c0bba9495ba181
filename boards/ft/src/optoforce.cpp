// OptoForce HEX-E General DAQ codec and driver (devices.md §2, seed 002 §5.4).
#include "haptos/boards/ft/optoforce.hpp"

#include "haptos/fx/accum.hpp"
#include "haptos/fx/mat.hpp"

namespace haptos::boards::ft {
namespace {

constexpr unsigned kByteBits = 8;
constexpr std::uint16_t kByteMask = 0xFFU;
constexpr std::size_t kForceAxes = 3;
constexpr std::int64_t kMilliPerMicro = 1000;  // µN·m per mN·m

std::uint16_t sum_bytes(const std::uint8_t* p, std::size_t n) {
  std::uint32_t s = 0;
  for (std::size_t i = 0; i < n && i < kOptoFrame_B; ++i) {
    s += p[i];
  }
  return static_cast<std::uint16_t>(s);
}

std::uint16_t get_be16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>((std::uint16_t{p[0]} << kByteBits) | p[1]);
}

void put_be16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v >> kByteBits);
  p[1] = static_cast<std::uint8_t>(v & kByteMask);
}

template <std::size_t N>
bool header_is(const std::uint8_t* p, const std::array<std::uint8_t, N>& h) {
  for (std::size_t i = 0; i < N; ++i) {
    if (p[i] != h[i]) {
      return false;
    }
  }
  return true;
}

std::int32_t clip32(std::int64_t v) {
  constexpr std::int64_t kMax = 2147483647;
  return static_cast<std::int32_t>(v > kMax ? kMax : (v < -kMax ? -kMax : v));
}

}  // namespace

bool decode_opto_frame(const std::uint8_t* p, std::size_t n, OptoFrame& out) noexcept {
  if (p == nullptr || n != kOptoFrame_B || !header_is(p, kOptoDataHeader) ||
      sum_bytes(p, kOptoChecksumAt_B) != get_be16(p + kOptoChecksumAt_B)) {
    return false;
  }
  OptoFrame f;
  f.counter = get_be16(p + kOptoCounterAt_B);
  f.status = get_be16(p + kOptoStatusAt_B);
  for (std::size_t a = 0; a < kOptoAxes; ++a) {
    f.counts[a] = static_cast<std::int16_t>(get_be16(p + kOptoDataAt_B + 2 * a));
  }
  out = f;
  return true;
}

void encode_opto_frame(const OptoFrame& f, std::array<std::uint8_t, kOptoFrame_B>& out) noexcept {
  for (std::size_t i = 0; i < kOptoDataHeader.size(); ++i) {
    out[i] = kOptoDataHeader[i];
  }
  put_be16(out.data() + kOptoCounterAt_B, f.counter);
  put_be16(out.data() + kOptoStatusAt_B, f.status);
  for (std::size_t a = 0; a < kOptoAxes; ++a) {
    put_be16(out.data() + kOptoDataAt_B + 2 * a, static_cast<std::uint16_t>(f.counts[a]));
  }
  put_be16(out.data() + kOptoChecksumAt_B, sum_bytes(out.data(), kOptoChecksumAt_B));
}

bool decode_opto_config(const std::uint8_t* p, std::size_t n, OptoConfigCommand& out) noexcept {
  constexpr std::size_t kBody = 7;
  if (p == nullptr || n != kOptoConfig_B || !header_is(p, kOptoConfigHeader) ||
      sum_bytes(p, kBody) != get_be16(p + kBody)) {
    return false;
  }
  out = OptoConfigCommand{p[4], p[5], p[6]};
  return true;
}

void encode_opto_config(const OptoConfigCommand& c,
                        std::array<std::uint8_t, kOptoConfig_B>& out) noexcept {
  constexpr std::size_t kBody = 7;
  for (std::size_t i = 0; i < kOptoConfigHeader.size(); ++i) {
    out[i] = kOptoConfigHeader[i];
  }
  out[4] = c.speed;
  out[5] = c.filter;
  out[6] = c.zero;
  put_be16(out.data() + kBody, sum_bytes(out.data(), kBody));
}

void encode_opto_reply(std::uint8_t err, std::array<std::uint8_t, kOptoReply_B>& out) noexcept {
  constexpr std::size_t kBody = 5;
  for (std::size_t i = 0; i < kOptoReplyHeader.size(); ++i) {
    out[i] = kOptoReplyHeader[i];
  }
  out[4] = err;
  put_be16(out.data() + kBody, sum_bytes(out.data(), kBody));
}

bool decode_opto_reply(const std::uint8_t* p, std::size_t n, std::uint8_t& err) noexcept {
  constexpr std::size_t kBody = 5;
  if (p == nullptr || n != kOptoReply_B || !header_is(p, kOptoReplyHeader) ||
      sum_bytes(p, kBody) != get_be16(p + kBody)) {
    return false;
  }
  err = p[4];
  return true;
}

std::uint8_t opto_speed_code(std::uint32_t rate_Hz) noexcept {
  if (rate_Hz == 0 || rate_Hz > kOptoBaseRate_Hz) {
    return 0;
  }
  return static_cast<std::uint8_t>((kOptoBaseRate_Hz + rate_Hz / 2) / rate_Hz);
}

std::array<std::int32_t, kOptoAxes> opto_counts_to_milli(
    const OptoSensitivity& s, const std::array<std::int16_t, kOptoAxes>& counts) noexcept {
  std::array<std::int32_t, kOptoAxes> out{};
  for (std::size_t a = 0; a < kOptoAxes; ++a) {
    // eq. 5.1: counts / counts_nc * nc, in milli-units.
    out[a] = s.counts_nc[a] > 0
                 ? clip32(fx::detail::div_round(std::int64_t{counts[a]} * s.capacity_milli[a],
                                              s.counts_nc[a]))
                 : 0;
  }
  return out;
}

std::array<std::int32_t, kOptoAxes> opto_gravity_milli(const OptoDriverConfig& c,
                                                       const fx::Rot3& R_base_sensor) noexcept {
  // f = m R_sᵀ g (N, Q16), m = c x f (N·m, Q16).
  const fx::Vec<3, fx::Q<16>> g_s = fx::rotate_inverse(R_base_sensor, c.g_base_m_per_s2);
  const fx::Vec<3, fx::Q<16>> f = fx::scale<fx::Q<16>>(g_s, c.load.mass_kg);
  const fx::Vec<3, fx::Q<16>> m = fx::cross<fx::Q<16>>(c.load.com_sensor_m, f);
  constexpr std::int32_t kMilli = 1000;
  std::array<std::int32_t, kOptoAxes> out{};
  for (std::size_t a = 0; a < kForceAxes; ++a) {
    out[a] = clip32(fx::detail::round_shift(std::int64_t{f[a].raw} * kMilli, fx::Q<16>::kFracBits));
    out[kForceAxes + a] =
        clip32(fx::detail::round_shift(std::int64_t{m[a].raw} * kMilli, fx::Q<16>::kFracBits));
  }
  return out;
}

OptoReading opto_update(const OptoDriverConfig& c, OptoDriverState& s, const std::uint8_t* frame,
                        std::size_t n, const fx::Rot3& R_base_sensor) noexcept {
  OptoReading r;
  OptoFrame f;
  if (!decode_opto_frame(frame, n, f)) {
    ++s.bad_frames;
    r.status = wire::FtStatus::kFault;
    return r;
  }
  if (s.samples > 0) {
    s.lost_samples += static_cast<std::uint16_t>(f.counter - s.last_counter - 1U);
  }
  s.last_counter = f.counter;
  if ((f.status & kOptoStatusErrorMask) != 0U) {
    r.status = wire::FtStatus::kFault;
    return r;
  }
  const std::array<std::int32_t, kOptoAxes> w = opto_counts_to_milli(c.sensitivity, f.counts);
  const std::array<std::int32_t, kOptoAxes> g = opto_gravity_milli(c, R_base_sensor);
  const std::uint32_t n_bias = c.bias_samples == 0 ? 1U : c.bias_samples;
  if (s.samples < n_bias) {
    // §5.4: the first samples (the arm at rest, the hand off the handle) give the offset.
    std::array<std::int32_t, kOptoAxes> sample{};
    for (std::size_t a = 0; a < kOptoAxes; ++a) {
      sample[a] = clip32(std::int64_t{w[a]} - g[a]);
    }
    ++s.samples;
    static_cast<void>(tare_add(s.tare, sample, n_bias, s.offset_milli));
    return r;  // kAbsent until the offset is known
  }
  ++s.samples;
  bool overload = (f.status & kOptoStatusOverloadMask) != 0U;
  for (std::size_t a = 0; a < kOptoAxes; ++a) {
    const std::int32_t mag = f.counts[a] < 0 ? -std::int32_t{f.counts[a]} : f.counts[a];
    overload = overload || mag >= c.sensitivity.counts_nc[a];
  }
  for (std::size_t a = 0; a < kForceAxes; ++a) {
    r.force_mN[a] = clip32(std::int64_t{w[a]} - g[a] - s.offset_milli[a]);
    r.torque_uNm[a] = clip32((std::int64_t{w[kForceAxes + a]} - g[kForceAxes + a] -
                              s.offset_milli[kForceAxes + a]) *
                             kMilliPerMicro);
  }
  r.status = overload ? wire::FtStatus::kSaturated : wire::FtStatus::kOk;
  return r;
}

}  // namespace haptos::boards::ft
