// RTDE decoders and data-package field access (rtde_codec.hpp). Each decoder checks the package
// type and the exact payload length first; nothing reads beyond payload + payload_B.
#include <cstring>

#include "haptos/boards/ur5e/ieee754.hpp"
#include "haptos/boards/ur5e/rtde_codec.hpp"
#include "wire_sizes.hpp"

namespace haptos::boards::ur5e {
namespace {

using detail::kSeparator;
using detail::kU16_B;
using detail::kU32_B;
using detail::kU64_B;

constexpr std::size_t kVersionReply_B = 4 * kU32_B;
constexpr std::uint8_t kFirstPrintable = 0x20;
constexpr std::uint8_t kLastPrintable = 0x7E;

bool is_type(const PackageView& p, PackageType type) {
  return p.type == static_cast<std::uint8_t>(type);
}

bool is_blank(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Calls on_token(begin, length) for each comma-separated, trimmed, non-empty token of
// text[0..n); stops at the first error the callback or the scan reports.
template <class F>
RtdeError for_each_token(const std::uint8_t* text, std::size_t n, F&& on_token) {
  std::size_t start = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    if (i < n && text[i] != kSeparator) {
      const bool printable = text[i] >= kFirstPrintable && text[i] <= kLastPrintable;
      if (!printable && !is_blank(text[i])) {
        return RtdeError::kBadNameCharacter;
      }
      continue;
    }
    std::size_t b = start;
    std::size_t e = i;
    while (b < e && is_blank(text[b])) {
      ++b;
    }
    while (e > b && is_blank(text[e - 1U])) {
      --e;
    }
    if (e > b) {
      const RtdeError error = on_token(text + b, e - b);
      if (error != RtdeError::kOk) {
        return error;
      }
    }
    start = i + 1U;
  }
  return RtdeError::kOk;
}

RtdeError parse_names(const std::uint8_t* text, std::size_t n, NameList& names) {
  names.count = 0;
  if (n > kMaxNameList_B) {
    return RtdeError::kNameListTooLong;
  }
  const RtdeError error = for_each_token(text, n, [&names](const std::uint8_t* t, std::size_t len) {
    if (names.count >= kMaxRecipeVariables) {
      return RtdeError::kTooManyVariables;
    }
    if (len > kMaxName_B) {
      return RtdeError::kNameTooLong;
    }
    std::memcpy(names.names[names.count].data(), t, len);
    names.names[names.count][len] = '\0';
    ++names.count;
    return RtdeError::kOk;
  });
  if (error != RtdeError::kOk) {
    return error;
  }
  return names.count == 0 ? RtdeError::kEmptyList : RtdeError::kOk;
}

// Offset of field `field` inside the payload (after the id byte), or 0 when out of range.
std::size_t field_offset(const Recipe& recipe, std::size_t field) {
  if (field >= recipe.count || field >= kMaxRecipeVariables) {
    return 0;
  }
  std::size_t offset = 1;
  for (std::size_t i = 0; i < field; ++i) {
    offset += var_type_size_B(recipe.types[i]);
  }
  return offset;
}

bool field_in_package(const DataReader& r, std::size_t field) {
  return r.package != nullptr && r.recipe != nullptr && field < r.recipe->count &&
         field_offset(*r.recipe, field) + var_type_size_B(r.recipe->types[field]) <=
             r.package->payload_B;
}

}  // namespace

RtdeError decode_request_protocol_version(const PackageView& p, std::uint16_t& version) noexcept {
  if (!is_type(p, PackageType::kRequestProtocolVersion)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B != kU16_B) {
    return RtdeError::kPayloadLength;
  }
  version = load_u16(p.payload);
  return RtdeError::kOk;
}

RtdeError decode_accepted_reply(const PackageView& p, PackageType type, bool& accepted) noexcept {
  if (!is_type(p, type)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B != 1U) {
    return RtdeError::kPayloadLength;
  }
  accepted = p.payload[0] != 0U;
  return RtdeError::kOk;
}

RtdeError decode_get_controller_version(const PackageView& p) noexcept {
  return decode_empty_request(p, PackageType::kGetUrcontrolVersion);
}

RtdeError decode_controller_version(const PackageView& p, ControllerVersion& out) noexcept {
  if (!is_type(p, PackageType::kGetUrcontrolVersion)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B != kVersionReply_B) {
    return RtdeError::kPayloadLength;
  }
  out.major = load_u32(p.payload);
  out.minor = load_u32(p.payload + kU32_B);
  out.bugfix = load_u32(p.payload + 2 * kU32_B);
  out.build = load_u32(p.payload + 3 * kU32_B);
  return RtdeError::kOk;
}

RtdeError decode_text_message(const PackageView& p, TextMessage& out) noexcept {
  if (!is_type(p, PackageType::kTextMessage)) {
    return RtdeError::kWrongType;
  }
  // u8 n, n bytes, u8 m, m bytes, u8 level: at least 3 bytes and exactly n + m + 3.
  if (p.payload_B < 3U) {
    return RtdeError::kPayloadLength;
  }
  const std::size_t n = p.payload[0];
  if (1U + n + 1U > p.payload_B) {
    return RtdeError::kPayloadLength;
  }
  const std::size_t m = p.payload[1U + n];
  if (n + m + 3U != p.payload_B) {
    return RtdeError::kPayloadLength;
  }
  const std::uint8_t level = p.payload[p.payload_B - 1U];
  if (level > kMessageLevelLast) {
    return RtdeError::kBadLevel;
  }
  std::memcpy(out.message.data(), p.payload + 1, n);
  out.message[n] = '\0';
  std::memcpy(out.source.data(), p.payload + 2U + n, m);
  out.source[m] = '\0';
  out.level = static_cast<MessageLevel>(level);
  return RtdeError::kOk;
}

RtdeError decode_setup_outputs(const PackageView& p, std::uint64_t& frequency_bits,
                               NameList& names) noexcept {
  if (!is_type(p, PackageType::kSetupOutputs)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B < kU64_B) {
    return RtdeError::kPayloadLength;
  }
  frequency_bits = load_u64(p.payload);
  return parse_names(p.payload + kU64_B, p.payload_B - kU64_B, names);
}

RtdeError decode_setup_inputs(const PackageView& p, NameList& names) noexcept {
  if (!is_type(p, PackageType::kSetupInputs)) {
    return RtdeError::kWrongType;
  }
  return parse_names(p.payload, p.payload_B, names);
}

RtdeError decode_setup_reply(const PackageView& p, PackageType type, Recipe& out) noexcept {
  if (!is_type(p, type)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B < 1U) {
    return RtdeError::kPayloadLength;
  }
  out.id = p.payload[0];
  out.count = 0;
  const RtdeError error =
      for_each_token(p.payload + 1, p.payload_B - 1U, [&out](const std::uint8_t* t, std::size_t n) {
        if (out.count >= kMaxRecipeVariables) {
          return RtdeError::kTooManyVariables;
        }
        VarType type_of_token = VarType::kNotFound;
        if (!var_type_from_name(reinterpret_cast<const char*>(t), n, type_of_token)) {
          return RtdeError::kBadTypeName;
        }
        out.types[out.count++] = type_of_token;
        return RtdeError::kOk;
      });
  if (error != RtdeError::kOk) {
    return error;
  }
  return out.count == 0 ? RtdeError::kEmptyList : RtdeError::kOk;
}

RtdeError decode_empty_request(const PackageView& p, PackageType type) noexcept {
  if (!is_type(p, type)) {
    return RtdeError::kWrongType;
  }
  return p.payload_B == 0U ? RtdeError::kOk : RtdeError::kPayloadLength;
}

RtdeError decode_data_package(const PackageView& p, const Recipe* recipes, std::size_t count,
                              std::size_t& index) noexcept {
  if (!is_type(p, PackageType::kDataPackage)) {
    return RtdeError::kWrongType;
  }
  if (p.payload_B < 1U) {
    return RtdeError::kPayloadLength;
  }
  for (std::size_t i = 0; i < count && i < kMaxRecipes; ++i) {
    if (recipes[i].id == p.payload[0] && recipe_valid(recipes[i])) {
      if (recipe_payload_B(recipes[i]) != p.payload_B) {
        return RtdeError::kPayloadLength;
      }
      index = i;
      return RtdeError::kOk;
    }
  }
  return RtdeError::kUnknownRecipe;
}

const std::uint8_t* field_bytes(const DataReader& r, std::size_t field) noexcept {
  return field_in_package(r, field) ? r.package->payload + field_offset(*r.recipe, field) : nullptr;
}

RtdeError read_scaled(const DataReader& r, std::size_t field, std::uint32_t scale,
                      std::int32_t* out, std::size_t elements) noexcept {
  const std::uint8_t* bytes = field_bytes(r, field);
  if (bytes == nullptr) {
    return RtdeError::kPayloadLength;
  }
  const VarType type = r.recipe->types[field];
  const bool is_double =
      type == VarType::kDouble || type == VarType::kVector3d || type == VarType::kVector6d;
  if (!is_double || var_type_elements(type) != elements) {
    return RtdeError::kRecipeFieldType;
  }
  RtdeError result = RtdeError::kOk;
  for (std::size_t i = 0; i < elements; ++i) {
    if (scaled32_from_binary64(load_u64(bytes + i * kU64_B), scale, out[i]) ==
        Ieee754Status::kNotFinite) {
      result = RtdeError::kNotFinite;
    }
  }
  return result;
}

RtdeError read_scaled64(const DataReader& r, std::size_t field, std::uint32_t scale,
                        std::int64_t& out) noexcept {
  const std::uint8_t* bytes = field_bytes(r, field);
  if (bytes == nullptr) {
    return RtdeError::kPayloadLength;
  }
  if (r.recipe->types[field] != VarType::kDouble) {
    return RtdeError::kRecipeFieldType;
  }
  return scaled_from_binary64(load_u64(bytes), scale, out) == Ieee754Status::kNotFinite
             ? RtdeError::kNotFinite
             : RtdeError::kOk;
}

RtdeError read_integer(const DataReader& r, std::size_t field, std::int64_t& out) noexcept {
  const std::uint8_t* bytes = field_bytes(r, field);
  if (bytes == nullptr) {
    return RtdeError::kPayloadLength;
  }
  switch (r.recipe->types[field]) {
    case VarType::kBool: out = bytes[0] != 0U ? 1 : 0; return RtdeError::kOk;
    case VarType::kUint8: out = bytes[0]; return RtdeError::kOk;
    case VarType::kUint32: out = load_u32(bytes); return RtdeError::kOk;
    case VarType::kInt32: out = static_cast<std::int32_t>(load_u32(bytes)); return RtdeError::kOk;
    case VarType::kUint64: out = static_cast<std::int64_t>(load_u64(bytes)); return RtdeError::kOk;
    default: return RtdeError::kRecipeFieldType;
  }
}

}  // namespace haptos::boards::ur5e
