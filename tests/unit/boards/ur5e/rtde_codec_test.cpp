// The RTDE codec against the byte layouts of ../shared/ref/rtde.md (§3, the [VERIFIED] bytes of
// the official Python client), its error cases with their one-line reasons, and random input
// (no decoder may read past what arrived; under ASan that is checked byte by byte).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "haptos/boards/ur5e/ieee754.hpp"
#include "haptos/boards/ur5e/rtde_codec.hpp"

namespace ur = haptos::boards::ur5e;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes bytes_of(const ur::PackageBuffer& b, std::size_t n) { return Bytes(b.begin(), b.begin() + n); }

ur::PackageView frame(const Bytes& b) {
  ur::PackageView v{};
  EXPECT_EQ(ur::frame_package(b.data(), b.size(), v), ur::RtdeError::kOk);
  return v;
}

Bytes with_header(char type, const Bytes& payload) {
  const std::size_t n = payload.size() + 3;
  Bytes b{static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n & 0xFF),
          static_cast<std::uint8_t>(type)};
  for (const std::uint8_t c : payload) {
    b.push_back(c);
  }
  return b;
}

Bytes ascii(const std::string& s) { return Bytes(s.begin(), s.end()); }

TEST(RtdeCodec, RequestsAreByteExact) {
  ur::PackageBuffer b{};
  // rtde.md §3.1 [VERIFIED]: 00 05 56 00 02.
  EXPECT_EQ(bytes_of(b, ur::encode_request_protocol_version(b, 2)), (Bytes{0, 5, 'V', 0, 2}));
  EXPECT_EQ(bytes_of(b, ur::encode_get_controller_version(b)), (Bytes{0, 3, 'v'}));
  EXPECT_EQ(bytes_of(b, ur::encode_start(b)), (Bytes{0, 3, 'S'}));
  EXPECT_EQ(bytes_of(b, ur::encode_pause(b)), (Bytes{0, 3, 'P'}));
  // §3.4 [VERIFIED]: 125 Hz is 40 5F 40 00 00 00 00 00, then the names joined by ','.
  ur::NameList names{};
  ASSERT_TRUE(ur::add_name(names, "timestamp"));
  ASSERT_TRUE(ur::add_name(names, "actual_q"));
  Bytes expected = with_header('O', Bytes{0x40, 0x5F, 0x40, 0, 0, 0, 0, 0});
  const Bytes list = ascii("timestamp,actual_q");
  expected.insert(expected.end(), list.begin(), list.end());
  expected[1] = static_cast<std::uint8_t>(expected.size());
  EXPECT_EQ(bytes_of(b, ur::encode_setup_outputs(b, ur::binary64_from_scaled(125, 1), names)),
            expected);
  EXPECT_EQ(bytes_of(b, ur::encode_setup_inputs(b, names)), with_header('I', list));
}

TEST(RtdeCodec, RepliesAreByteExact) {
  ur::PackageBuffer b{};
  EXPECT_EQ(bytes_of(b, ur::encode_accepted_reply(b, ur::PackageType::kRequestProtocolVersion, true)),
            (Bytes{0, 4, 'V', 1}));
  EXPECT_EQ(bytes_of(b, ur::encode_accepted_reply(b, ur::PackageType::kStart, false)),
            (Bytes{0, 4, 'S', 0}));
  // §3.2: 4 × u32, total 19.
  EXPECT_EQ(bytes_of(b, ur::encode_controller_version(b, {5, 23, 0, 1234})),
            (Bytes{0, 19, 'v', 0, 0, 0, 5, 0, 0, 0, 23, 0, 0, 0, 0, 0, 0, 0x04, 0xD2}));
  // §3.4: id + types, no trailing comma.
  ur::Recipe r{};
  r.id = 1;
  r.count = 3;
  r.types = {ur::VarType::kDouble, ur::VarType::kNotFound, ur::VarType::kVector6d};
  Bytes payload{1};
  const Bytes types = ascii("DOUBLE,NOT_FOUND,VECTOR6D");
  payload.insert(payload.end(), types.begin(), types.end());
  EXPECT_EQ(bytes_of(b, ur::encode_setup_reply(b, ur::PackageType::kSetupOutputs, r)),
            with_header('O', payload));
  // §3.3 v2: u8 n, message, u8 m, source, u8 level.
  Bytes text{2, 'h', 'i', 1, 'x', 3};
  EXPECT_EQ(bytes_of(b, ur::encode_text_message(b, "hi", "x", ur::MessageLevel::kInfo)),
            with_header('M', text));
}

TEST(RtdeCodec, DataPackageOfTimestampAndActualQIsSixtyBytes) {
  // §3.7: recipe timestamp,actual_q → 3 + 1 + 8 + 48 = 60 (00 3C 55 01 ...).
  ur::Recipe r{};
  r.id = 1;
  r.count = 2;
  r.types = {ur::VarType::kDouble, ur::VarType::kVector6d};
  ur::PackageBuffer b{};
  ur::PackageWriter w = ur::begin_data_package(b, 1);
  ur::put_u64(w, std::bit_cast<std::uint64_t>(100.25));
  const double q[6] = {0.1, -1.5, 1.5, -0.000001, 3.0, -3.0};
  for (double v : q) {
    ur::put_u64(w, std::bit_cast<std::uint64_t>(v));
  }
  const Bytes pkg = bytes_of(b, ur::finish_package(w));
  ASSERT_EQ(pkg.size(), 60U);
  EXPECT_EQ((Bytes{pkg[0], pkg[1], pkg[2], pkg[3]}), (Bytes{0x00, 0x3C, 0x55, 0x01}));
  EXPECT_EQ(ur::recipe_payload_B(r), 57U);
  const ur::PackageView v = frame(pkg);
  std::size_t index = 9;
  ASSERT_EQ(ur::decode_data_package(v, &r, 1, index), ur::RtdeError::kOk);
  EXPECT_EQ(index, 0U);
  const ur::DataReader reader{&v, &r};
  std::int64_t t_ns = 0;
  ASSERT_EQ(ur::read_scaled64(reader, 0, ur::kNanoPerUnit, t_ns), ur::RtdeError::kOk);
  EXPECT_EQ(t_ns, 100'250'000'000);
  std::int32_t q_urad[6] = {};
  ASSERT_EQ(ur::read_scaled(reader, 1, ur::kMicroPerUnit, q_urad, 6), ur::RtdeError::kOk);
  EXPECT_EQ(q_urad[0], 100'000);
  EXPECT_EQ(q_urad[3], -1);
  EXPECT_EQ(q_urad[5], -3'000'000);
  std::int64_t ignored = 0;
  EXPECT_EQ(ur::read_integer(reader, 0, ignored), ur::RtdeError::kRecipeFieldType);
  EXPECT_EQ(ur::read_scaled(reader, 0, 1, q_urad, 6), ur::RtdeError::kRecipeFieldType);
  EXPECT_EQ(ur::read_scaled64(reader, 2, 1, t_ns), ur::RtdeError::kPayloadLength);
}

TEST(RtdeCodec, FramingNeedsWholePackagesAndRejectsBadSizes) {
  ur::PackageView v{};
  const Bytes partial{0, 5, 'V', 0};
  EXPECT_EQ(ur::frame_package(partial.data(), partial.size(), v), ur::RtdeError::kNeedMore);
  EXPECT_EQ(ur::frame_package(partial.data(), 2, v), ur::RtdeError::kNeedMore);
  const Bytes tiny{0, 2, 'V'};
  EXPECT_EQ(ur::frame_package(tiny.data(), tiny.size(), v), ur::RtdeError::kSizeBelowHeader);
  EXPECT_STREQ(ur::rtde_error_text(ur::RtdeError::kSizeBelowHeader),
               "package size is below the 3-byte header");
  const Bytes huge{0x20, 0x00, 'U'};
  EXPECT_EQ(ur::frame_package(huge.data(), huge.size(), v), ur::RtdeError::kSizeAboveLimit);
  // Two packages back to back: the first is framed alone.
  const Bytes two{0, 3, 'S', 0, 4, 'S', 1};
  ASSERT_EQ(ur::frame_package(two.data(), two.size(), v), ur::RtdeError::kOk);
  EXPECT_EQ(v.total_B, 3U);
  EXPECT_EQ(v.type, 'S');
}

TEST(RtdeCodec, DecodersCheckTypeAndExactLength) {
  bool accepted = false;
  EXPECT_EQ(ur::decode_accepted_reply(frame({0, 4, 'V', 1}), ur::PackageType::kRequestProtocolVersion,
                                      accepted),
            ur::RtdeError::kOk);
  EXPECT_TRUE(accepted);
  EXPECT_EQ(ur::decode_accepted_reply(frame({0, 5, 'V', 1, 0}),
                                      ur::PackageType::kRequestProtocolVersion, accepted),
            ur::RtdeError::kPayloadLength);
  EXPECT_EQ(ur::decode_accepted_reply(frame({0, 4, 'S', 1}), ur::PackageType::kPause, accepted),
            ur::RtdeError::kWrongType);
  ur::ControllerVersion version{};
  EXPECT_EQ(ur::decode_controller_version(frame(with_header('v', Bytes(15, 0))), version),
            ur::RtdeError::kPayloadLength);
  ur::TextMessage m{};
  EXPECT_EQ(ur::decode_text_message(frame(with_header('M', {2, 'h', 'i', 0, 3})), m),
            ur::RtdeError::kOk);
  EXPECT_STREQ(m.message.data(), "hi");
  EXPECT_EQ(ur::decode_text_message(frame(with_header('M', {9, 'h', 'i', 0, 3})), m),
            ur::RtdeError::kPayloadLength);
  EXPECT_EQ(ur::decode_text_message(frame(with_header('M', {0, 0, 7})), m), ur::RtdeError::kBadLevel);
  EXPECT_EQ(ur::decode_empty_request(frame({0, 4, 'S', 0}), ur::PackageType::kStart),
            ur::RtdeError::kPayloadLength);
}

TEST(RtdeCodec, NameListsTolerateTrailingCommaAndWhitespace) {
  // rtde.md §3.4: ur_rtde sends "a,b," and the controller accepts it.
  ur::NameList names{};
  EXPECT_EQ(ur::decode_setup_inputs(frame(with_header('I', ascii(" input_int_register_24 ,\r\nspeed_slider_mask,"))),
                                    names),
            ur::RtdeError::kOk);
  ASSERT_EQ(names.count, 2U);
  EXPECT_STREQ(names.names[0].data(), "input_int_register_24");
  EXPECT_STREQ(names.names[1].data(), "speed_slider_mask");
  EXPECT_EQ(ur::decode_setup_inputs(frame(with_header('I', ascii(",, ,"))), names),
            ur::RtdeError::kEmptyList);
  EXPECT_EQ(ur::decode_setup_inputs(frame(with_header('I', ascii(std::string(49, 'a')))), names),
            ur::RtdeError::kNameTooLong);
  EXPECT_EQ(ur::decode_setup_inputs(frame(with_header('I', {'a', 0x01, 'b'})), names),
            ur::RtdeError::kBadNameCharacter);
  std::string many;
  for (int i = 0; i < 33; ++i) {
    many += "a,";
  }
  EXPECT_EQ(ur::decode_setup_inputs(frame(with_header('I', ascii(many))), names),
            ur::RtdeError::kTooManyVariables);
  std::uint64_t f = 0;
  EXPECT_EQ(ur::decode_setup_outputs(frame(with_header('O', {0x40, 0x5F})), f, names),
            ur::RtdeError::kPayloadLength);
}

TEST(RtdeCodec, SetupRepliesParseTypesAndRejectUnknownTokens) {
  ur::Recipe r{};
  Bytes payload{0};
  const Bytes t = ascii("INT32,IN_USE,NOT_FOUND");
  payload.insert(payload.end(), t.begin(), t.end());
  ASSERT_EQ(ur::decode_setup_reply(frame(with_header('I', payload)), ur::PackageType::kSetupInputs, r),
            ur::RtdeError::kOk);
  EXPECT_EQ(r.id, 0U);
  ASSERT_EQ(r.count, 3U);
  EXPECT_EQ(r.types[1], ur::VarType::kInUse);
  EXPECT_FALSE(ur::recipe_valid(r));
  Bytes bad{1};
  const Bytes u = ascii("DOUBLE,FLOAT");
  bad.insert(bad.end(), u.begin(), u.end());
  EXPECT_EQ(ur::decode_setup_reply(frame(with_header('O', bad)), ur::PackageType::kSetupOutputs, r),
            ur::RtdeError::kBadTypeName);
}

TEST(RtdeCodec, DataPackagesWithWrongIdOrLengthAreRejected) {
  ur::Recipe r{};
  r.id = 2;
  r.count = 1;
  r.types = {ur::VarType::kInt32};
  std::size_t index = 0;
  EXPECT_EQ(ur::decode_data_package(frame(with_header('U', {2, 0, 0, 0, 7})), &r, 1, index),
            ur::RtdeError::kOk);
  EXPECT_EQ(ur::decode_data_package(frame(with_header('U', {3, 0, 0, 0, 7})), &r, 1, index),
            ur::RtdeError::kUnknownRecipe);
  EXPECT_EQ(ur::decode_data_package(frame(with_header('U', {2, 0, 0, 7})), &r, 1, index),
            ur::RtdeError::kPayloadLength);
  EXPECT_EQ(ur::decode_data_package(frame(with_header('U', {})), &r, 1, index),
            ur::RtdeError::kPayloadLength);
}

TEST(RtdeCodec, RandomBytesNeverCrashADecoder) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 80);
  const char types[] = {'V', 'v', 'M', 'U', 'O', 'I', 'S', 'P', 'x'};
  ur::Recipe recipe{};
  recipe.id = 1;
  recipe.count = 2;
  recipe.types = {ur::VarType::kDouble, ur::VarType::kInt32};
  int framed = 0;
  for (int i = 0; i < 20000; ++i) {
    Bytes payload(static_cast<std::size_t>(length(rng)));
    for (auto& c : payload) {
      c = static_cast<std::uint8_t>(byte(rng));
    }
    Bytes pkg = with_header(types[i % 9], payload);
    // Exact-size buffer: ASan flags any read past it.
    std::vector<std::uint8_t> exact(pkg.begin(), pkg.end());
    ur::PackageView v{};
    if (ur::frame_package(exact.data(), exact.size(), v) != ur::RtdeError::kOk) {
      continue;
    }
    ++framed;
    std::uint16_t version = 0;
    bool accepted = false;
    ur::ControllerVersion cv{};
    ur::TextMessage m{};
    ur::NameList names{};
    std::uint64_t f = 0;
    ur::Recipe out{};
    std::size_t index = 0;
    static_cast<void>(ur::decode_request_protocol_version(v, version));
    static_cast<void>(ur::decode_accepted_reply(v, ur::PackageType::kStart, accepted));
    static_cast<void>(ur::decode_controller_version(v, cv));
    static_cast<void>(ur::decode_text_message(v, m));
    static_cast<void>(ur::decode_setup_outputs(v, f, names));
    static_cast<void>(ur::decode_setup_inputs(v, names));
    static_cast<void>(ur::decode_setup_reply(v, ur::PackageType::kSetupOutputs, out));
    if (ur::decode_data_package(v, &recipe, 1, index) == ur::RtdeError::kOk) {
      const ur::DataReader r{&v, &recipe};
      std::int64_t x = 0;
      EXPECT_NE(ur::read_scaled64(r, 0, ur::kNanoPerUnit, x), ur::RtdeError::kPayloadLength);
      EXPECT_EQ(ur::read_integer(r, 1, x), ur::RtdeError::kOk);
    }
    EXPECT_LE(m.message.size(), ur::kMaxText_B + 1);
  }
  EXPECT_GT(framed, 10000);
}

TEST(RtdeTypes, VariableTablesKnowRegistersAndRejectTheRest) {
  EXPECT_EQ(ur::output_variable_type("actual_q"), ur::VarType::kVector6d);
  EXPECT_EQ(ur::output_variable_type("robot_mode"), ur::VarType::kInt32);
  EXPECT_EQ(ur::output_variable_type("output_int_register_47"), ur::VarType::kInt32);
  EXPECT_EQ(ur::output_variable_type("output_int_register_48"), ur::VarType::kNotFound);
  EXPECT_EQ(ur::output_variable_type("output_int_register_07"), ur::VarType::kNotFound);
  EXPECT_EQ(ur::output_variable_type("input_double_register_24"), ur::VarType::kDouble);
  EXPECT_EQ(ur::output_variable_type("actual_qq"), ur::VarType::kNotFound);
  EXPECT_EQ(ur::input_variable_type("input_double_register_29"), ur::VarType::kDouble);
  EXPECT_EQ(ur::input_variable_type("input_bit_register_64"), ur::VarType::kBool);
  EXPECT_EQ(ur::input_variable_type("input_bit_register_63"), ur::VarType::kNotFound);
  EXPECT_EQ(ur::input_variable_type("actual_q"), ur::VarType::kNotFound);
  EXPECT_TRUE(ur::has_direct_torque({5, 23, 0, 0}));
  EXPECT_TRUE(ur::has_direct_torque({5, 25, 1, 0}));
  EXPECT_FALSE(ur::has_direct_torque({5, 22, 9, 0}));
  EXPECT_FALSE(ur::has_direct_torque({3, 15, 0, 0}));
  EXPECT_TRUE(ur::has_direct_torque({10, 10, 0, 0}));
  EXPECT_FALSE(ur::has_direct_torque({10, 9, 0, 0}));
}

}  // namespace
