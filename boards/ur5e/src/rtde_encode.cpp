// RTDE framing, the package writer and the encoders (rtde_codec.hpp).
#include <cstring>

#include "haptos/boards/ur5e/rtde_codec.hpp"
#include "wire_sizes.hpp"

namespace haptos::boards::ur5e {
namespace {

using detail::kSeparator;
using detail::kU16_B;
using detail::kU32_B;
using detail::kU64_B;

constexpr std::uint32_t kByteBits = 8;
constexpr std::uint32_t kByteMask = 0xFFU;
constexpr std::size_t kTypeOffset = 2;  // header: size (2 bytes) then type

void put_be(PackageWriter& w, std::uint64_t v, std::size_t n) {
  if (w.overflow || w.size_B + n > w.capacity_B) {
    w.overflow = true;
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t shift = (n - 1U - i) * kByteBits;
    w.data[w.size_B + i] = static_cast<std::uint8_t>((v >> shift) & kByteMask);
  }
  w.size_B += n;
}

std::size_t encode_names(PackageWriter& w, const NameList& names) {
  for (std::size_t i = 0; i < names.count && i < kMaxRecipeVariables; ++i) {
    if (i > 0) {
      put_u8(w, static_cast<std::uint8_t>(kSeparator));
    }
    const char* name = names.names[i].data();
    put_bytes(w, name, std::strlen(name));
  }
  return finish_package(w);
}

std::size_t empty_package(PackageBuffer& b, PackageType type) {
  PackageWriter w = begin_package(b, type);
  return finish_package(w);
}

}  // namespace

const char* rtde_error_text(RtdeError error) noexcept {
  switch (error) {
    case RtdeError::kOk: return "ok";
    case RtdeError::kNeedMore: return "package incomplete: more bytes needed";
    case RtdeError::kSizeBelowHeader: return "package size is below the 3-byte header";
    case RtdeError::kSizeAboveLimit: return "package size exceeds the 4096-byte limit";
    case RtdeError::kUnknownType: return "package type is not an RTDE type";
    case RtdeError::kWrongType: return "package has another type than the one expected";
    case RtdeError::kPayloadLength: return "payload length does not match the package type";
    case RtdeError::kNameListTooLong: return "variable name list exceeds 2048 bytes";
    case RtdeError::kNameTooLong: return "variable name exceeds 48 characters";
    case RtdeError::kBadNameCharacter: return "variable name list holds a non-printable byte";
    case RtdeError::kTooManyVariables: return "recipe has more than 32 variables";
    case RtdeError::kEmptyList: return "recipe names no variable";
    case RtdeError::kBadTypeName: return "setup reply holds an unknown type name";
    case RtdeError::kBadLevel: return "text message level is above 3";
    case RtdeError::kUnknownRecipe: return "data package recipe id is not set up";
    case RtdeError::kRecipeFieldType: return "recipe field has another type than the one read";
    case RtdeError::kBufferFull: return "package does not fit the buffer";
    case RtdeError::kNotFinite: return "a double field is NaN or infinite";
  }
  return "unknown RTDE error";
}

std::uint16_t load_u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>((std::uint32_t{p[0]} << kByteBits) | p[1]);
}

std::uint32_t load_u32(const std::uint8_t* p) noexcept {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < kU32_B; ++i) {
    v = (v << kByteBits) | p[i];
  }
  return v;
}

std::uint64_t load_u64(const std::uint8_t* p) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < kU64_B; ++i) {
    v = (v << kByteBits) | p[i];
  }
  return v;
}

RtdeError frame_package(const std::uint8_t* data, std::size_t size_B, PackageView& out) noexcept {
  if (size_B < kHeader_B) {
    return RtdeError::kNeedMore;
  }
  const std::size_t total = load_u16(data);
  if (total < kHeader_B) {
    return RtdeError::kSizeBelowHeader;
  }
  if (total > kMaxPackage_B) {
    return RtdeError::kSizeAboveLimit;
  }
  if (size_B < total) {
    return RtdeError::kNeedMore;
  }
  out.type = data[kTypeOffset];
  out.payload = data + kHeader_B;
  out.payload_B = total - kHeader_B;
  out.total_B = total;
  return RtdeError::kOk;
}

PackageWriter begin_package(PackageBuffer& buffer, PackageType type) noexcept {
  PackageWriter w{buffer.data(), buffer.size(), kHeader_B, false};
  buffer[kTypeOffset] = static_cast<std::uint8_t>(type);
  return w;
}

void put_u8(PackageWriter& w, std::uint8_t v) noexcept { put_be(w, v, 1); }
void put_u16(PackageWriter& w, std::uint16_t v) noexcept { put_be(w, v, kU16_B); }
void put_u32(PackageWriter& w, std::uint32_t v) noexcept { put_be(w, v, kU32_B); }
void put_u64(PackageWriter& w, std::uint64_t v) noexcept { put_be(w, v, kU64_B); }
void put_i32(PackageWriter& w, std::int32_t v) noexcept {
  put_be(w, static_cast<std::uint32_t>(v), kU32_B);
}

void put_bytes(PackageWriter& w, const char* text, std::size_t n) noexcept {
  if (w.overflow || w.size_B + n > w.capacity_B) {
    w.overflow = true;
    return;
  }
  std::memcpy(w.data + w.size_B, text, n);
  w.size_B += n;
}

std::size_t finish_package(PackageWriter& w) noexcept {
  if (w.overflow || w.size_B > kMaxPackage_B) {
    return 0;
  }
  w.data[0] = static_cast<std::uint8_t>((w.size_B >> kByteBits) & kByteMask);
  w.data[1] = static_cast<std::uint8_t>(w.size_B & kByteMask);
  return w.size_B;
}

bool add_name(NameList& list, const char* name) noexcept {
  const std::size_t n = std::strlen(name);
  if (list.count >= kMaxRecipeVariables || n == 0 || n > kMaxName_B) {
    return false;
  }
  std::memcpy(list.names[list.count].data(), name, n);
  list.names[list.count][n] = '\0';
  ++list.count;
  return true;
}

std::size_t encode_request_protocol_version(PackageBuffer& b, std::uint16_t version) noexcept {
  PackageWriter w = begin_package(b, PackageType::kRequestProtocolVersion);
  put_u16(w, version);
  return finish_package(w);
}

std::size_t encode_accepted_reply(PackageBuffer& b, PackageType type, bool accepted) noexcept {
  PackageWriter w = begin_package(b, type);
  put_u8(w, accepted ? 1U : 0U);
  return finish_package(w);
}

std::size_t encode_get_controller_version(PackageBuffer& b) noexcept {
  return empty_package(b, PackageType::kGetUrcontrolVersion);
}

std::size_t encode_controller_version(PackageBuffer& b, const ControllerVersion& v) noexcept {
  PackageWriter w = begin_package(b, PackageType::kGetUrcontrolVersion);
  put_u32(w, v.major);
  put_u32(w, v.minor);
  put_u32(w, v.bugfix);
  put_u32(w, v.build);
  return finish_package(w);
}

std::size_t encode_text_message(PackageBuffer& b, const char* message, const char* source,
                                MessageLevel level) noexcept {
  const std::size_t n = std::strlen(message);
  const std::size_t m = std::strlen(source);
  const std::size_t n_sent = n > kMaxText_B ? kMaxText_B : n;
  const std::size_t m_sent = m > kMaxText_B ? kMaxText_B : m;
  PackageWriter w = begin_package(b, PackageType::kTextMessage);
  put_u8(w, static_cast<std::uint8_t>(n_sent));
  put_bytes(w, message, n_sent);
  put_u8(w, static_cast<std::uint8_t>(m_sent));
  put_bytes(w, source, m_sent);
  put_u8(w, static_cast<std::uint8_t>(level));
  return finish_package(w);
}

std::size_t encode_setup_outputs(PackageBuffer& b, std::uint64_t frequency_bits,
                                 const NameList& names) noexcept {
  PackageWriter w = begin_package(b, PackageType::kSetupOutputs);
  put_u64(w, frequency_bits);
  return encode_names(w, names);
}

std::size_t encode_setup_inputs(PackageBuffer& b, const NameList& names) noexcept {
  PackageWriter w = begin_package(b, PackageType::kSetupInputs);
  return encode_names(w, names);
}

std::size_t encode_start(PackageBuffer& b) noexcept {
  return empty_package(b, PackageType::kStart);
}

std::size_t encode_pause(PackageBuffer& b) noexcept {
  return empty_package(b, PackageType::kPause);
}

std::size_t encode_setup_reply(PackageBuffer& b, PackageType type, const Recipe& recipe) noexcept {
  PackageWriter w = begin_package(b, type);
  put_u8(w, recipe.id);
  for (std::size_t i = 0; i < recipe.count && i < kMaxRecipeVariables; ++i) {
    if (i > 0) {
      put_u8(w, static_cast<std::uint8_t>(kSeparator));
    }
    const char* name = var_type_name(recipe.types[i]);
    put_bytes(w, name, std::strlen(name));
  }
  return finish_package(w);
}

std::size_t recipe_payload_B(const Recipe& recipe) noexcept {
  std::size_t n = 1;  // the recipe id
  for (std::size_t i = 0; i < recipe.count && i < kMaxRecipeVariables; ++i) {
    if (!var_type_is_data(recipe.types[i])) {
      return 0;
    }
    n += var_type_size_B(recipe.types[i]);
  }
  return n;
}

bool recipe_valid(const Recipe& recipe) noexcept {
  return recipe.count > 0 && recipe.count <= kMaxRecipeVariables && recipe_payload_B(recipe) > 0;
}

PackageWriter begin_data_package(PackageBuffer& b, std::uint8_t recipe_id) noexcept {
  PackageWriter w = begin_package(b, PackageType::kDataPackage);
  put_u8(w, recipe_id);
  return w;
}

}  // namespace haptos::boards::ur5e
