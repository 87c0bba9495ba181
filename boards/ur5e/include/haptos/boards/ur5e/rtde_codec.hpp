// The RTDE v2 codec: package framing, encoders and decoders over caller-owned fixed buffers.
// Both ends use it — the board's client (boards/ur5e) and the controller emulator
// (sim/devices/rtde). Every decoder checks the exact payload length of its package (rtde.md §3)
// and reports one reason (rtde_error_text) instead of reading past what arrived.
//
// Byte layouts (big-endian; size includes the 3 header bytes), rtde.md §3:
//   V request  u16 version                       V reply  u8 accepted
//   v request  -                                 v reply  4 × u32 major minor bugfix build
//   M (v2)     u8 n, n chars, u8 m, m chars (source), u8 level
//   O request  f64 frequency, names "a,b,c"      O reply  u8 recipe id, types "T1,T2,T3"
//   I request  names                             I reply  u8 recipe id (0: invalid), types
//   S, P       -                                 replies  u8 accepted
//   U          u8 recipe id, the recipe's fields in order (rtde.md §4 sizes)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "haptos/boards/ur5e/rtde_types.hpp"

namespace haptos::boards::ur5e {

enum class RtdeError : std::uint8_t {
  kOk = 0,
  kNeedMore,            // framing: the package is not complete yet
  kSizeBelowHeader,     // header size < 3
  kSizeAboveLimit,      // header size > kMaxPackage_B
  kUnknownType,         // type byte is no RTDE package type
  kWrongType,           // a decoder got another package type
  kPayloadLength,       // payload length differs from what the package type defines
  kNameListTooLong,     // more than kMaxNameList_B bytes of names
  kNameTooLong,         // a name longer than kMaxName_B
  kBadNameCharacter,    // a control or non-ASCII byte in a name list
  kTooManyVariables,    // more than kMaxRecipeVariables names or types
  kEmptyList,           // no name / type at all
  kBadTypeName,         // a reply token that is no RTDE type
  kBadLevel,            // text message level > 3
  kUnknownRecipe,       // a data package whose recipe id is not set up
  kRecipeFieldType,     // a field accessed as the wrong type
  kBufferFull,          // an encoder ran out of buffer
  kNotFinite,           // a NaN / inf double where a number was required
};
// One line, e.g. "package size 2 is below the 3-byte header".
[[nodiscard]] const char* rtde_error_text(RtdeError error) noexcept;

using PackageBuffer = std::array<std::uint8_t, kMaxPackage_B>;

// One complete package inside a byte stream.
struct PackageView {
  std::uint8_t type = 0;  // the raw type byte (is_package_type tells whether it is known)
  const std::uint8_t* payload = nullptr;
  std::size_t payload_B = 0;
  std::size_t total_B = 0;  // header + payload
};

// Looks at the first bytes of a stream: kOk with `out` when one whole package is there,
// kNeedMore when more bytes are needed, or an error (size < 3 or > kMaxPackage_B) after which the
// stream cannot be resynchronised. Unknown type bytes are framed (kOk); decoders reject them.
[[nodiscard]] RtdeError frame_package(const std::uint8_t* data, std::size_t size_B,
                                      PackageView& out) noexcept;

// --- building packages ---------------------------------------------------------------------

struct PackageWriter {
  std::uint8_t* data = nullptr;
  std::size_t capacity_B = 0;
  std::size_t size_B = 0;
  bool overflow = false;
};
// Starts a package of `type` in `buffer` (the header is filled by finish_package).
[[nodiscard]] PackageWriter begin_package(PackageBuffer& buffer, PackageType type) noexcept;
void put_u8(PackageWriter& w, std::uint8_t v) noexcept;
void put_u16(PackageWriter& w, std::uint16_t v) noexcept;
void put_u32(PackageWriter& w, std::uint32_t v) noexcept;
void put_u64(PackageWriter& w, std::uint64_t v) noexcept;
void put_i32(PackageWriter& w, std::int32_t v) noexcept;
void put_bytes(PackageWriter& w, const char* text, std::size_t n) noexcept;
// Writes the header's size; the package's total length, or 0 after an overflow.
[[nodiscard]] std::size_t finish_package(PackageWriter& w) noexcept;

// A list of names as a setup request carries them.
struct NameList {
  std::array<std::array<char, kMaxName_B + 1>, kMaxRecipeVariables> names{};
  std::size_t count = 0;
};
// Appends `name` (false when the list is full or the name too long).
[[nodiscard]] bool add_name(NameList& list, const char* name) noexcept;

// Whole packages (returning the total length, 0 when the buffer is too small).
std::size_t encode_request_protocol_version(PackageBuffer& b, std::uint16_t version) noexcept;
std::size_t encode_accepted_reply(PackageBuffer& b, PackageType type, bool accepted) noexcept;
std::size_t encode_get_controller_version(PackageBuffer& b) noexcept;
std::size_t encode_controller_version(PackageBuffer& b, const ControllerVersion& v) noexcept;
std::size_t encode_text_message(PackageBuffer& b, const char* message, const char* source,
                                MessageLevel level) noexcept;
// frequency_bits: the binary64 pattern of the output frequency in Hz (ieee754.hpp).
std::size_t encode_setup_outputs(PackageBuffer& b, std::uint64_t frequency_bits,
                                 const NameList& names) noexcept;
std::size_t encode_setup_inputs(PackageBuffer& b, const NameList& names) noexcept;
std::size_t encode_start(PackageBuffer& b) noexcept;
std::size_t encode_pause(PackageBuffer& b) noexcept;

// A recipe as the controller answered it: id and one type per variable.
struct Recipe {
  std::uint8_t id = 0;
  std::size_t count = 0;
  std::array<VarType, kMaxRecipeVariables> types{};
};
// Setup reply (O or I): id + the types joined by ',' with no trailing separator (rtde.md §3.4).
std::size_t encode_setup_reply(PackageBuffer& b, PackageType type, const Recipe& recipe) noexcept;
// Payload bytes of a data package of `recipe` (the id byte included); 0 if a type is not data.
[[nodiscard]] std::size_t recipe_payload_B(const Recipe& recipe) noexcept;
// True when every type is a data type (no NOT_FOUND / IN_USE) and count > 0.
[[nodiscard]] bool recipe_valid(const Recipe& recipe) noexcept;

// --- reading packages ----------------------------------------------------------------------

[[nodiscard]] RtdeError decode_request_protocol_version(const PackageView& p,
                                                        std::uint16_t& version) noexcept;
// V, S and P replies: exactly one byte.
[[nodiscard]] RtdeError decode_accepted_reply(const PackageView& p, PackageType type,
                                              bool& accepted) noexcept;
[[nodiscard]] RtdeError decode_get_controller_version(const PackageView& p) noexcept;
[[nodiscard]] RtdeError decode_controller_version(const PackageView& p,
                                                  ControllerVersion& out) noexcept;

struct TextMessage {
  std::array<char, kMaxText_B + 1> message{};
  std::array<char, kMaxText_B + 1> source{};
  MessageLevel level = MessageLevel::kInfo;
};
[[nodiscard]] RtdeError decode_text_message(const PackageView& p, TextMessage& out) noexcept;

// O request: the frequency's bit pattern and the names (trailing commas, spaces, CR/LF ignored).
[[nodiscard]] RtdeError decode_setup_outputs(const PackageView& p, std::uint64_t& frequency_bits,
                                             NameList& names) noexcept;
[[nodiscard]] RtdeError decode_setup_inputs(const PackageView& p, NameList& names) noexcept;
// O or I reply.
[[nodiscard]] RtdeError decode_setup_reply(const PackageView& p, PackageType type,
                                           Recipe& out) noexcept;
// S and P requests: no payload.
[[nodiscard]] RtdeError decode_empty_request(const PackageView& p, PackageType type) noexcept;

// U: the recipe among `recipes[0..count)` whose id the package carries and whose size matches
// exactly; `index` is its position.
[[nodiscard]] RtdeError decode_data_package(const PackageView& p, const Recipe* recipes,
                                            std::size_t count, std::size_t& index) noexcept;

// --- data package fields -------------------------------------------------------------------

// Reads field `field` of a decoded data package (p matches recipe).
struct DataReader {
  const PackageView* package = nullptr;
  const Recipe* recipe = nullptr;
};
// Doubles and double vectors as round(x · scale) into out[0..elements).
[[nodiscard]] RtdeError read_scaled(const DataReader& r, std::size_t field, std::uint32_t scale,
                                    std::int32_t* out, std::size_t elements) noexcept;
// One DOUBLE as round(x · scale), 64-bit (timestamps in ns).
[[nodiscard]] RtdeError read_scaled64(const DataReader& r, std::size_t field, std::uint32_t scale,
                                      std::int64_t& out) noexcept;
// A BOOL, UINT8, UINT32, UINT64 or INT32 field (UINT64 wraps into int64).
[[nodiscard]] RtdeError read_integer(const DataReader& r, std::size_t field,
                                     std::int64_t& out) noexcept;
// The raw bytes of field `field` (for emulator read-back); nullptr when out of range.
[[nodiscard]] const std::uint8_t* field_bytes(const DataReader& r, std::size_t field) noexcept;

// Starts a data package for `recipe_id`; the fields follow with put_* in recipe order.
[[nodiscard]] PackageWriter begin_data_package(PackageBuffer& b, std::uint8_t recipe_id) noexcept;

// Big-endian loads (also used by the emulator).
[[nodiscard]] std::uint16_t load_u16(const std::uint8_t* p) noexcept;
[[nodiscard]] std::uint32_t load_u32(const std::uint8_t* p) noexcept;
[[nodiscard]] std::uint64_t load_u64(const std::uint8_t* p) noexcept;

}  // namespace haptos::boards::ur5e
