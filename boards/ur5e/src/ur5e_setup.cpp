// Ur5eBoard's setup (open) and its --board spec (ur5e_board.hpp). The sequence follows the
// official client (rtde.md §7): V(2) → v → O(500 Hz) → I → S, then the first input package,
// then — the script's watchdog needs the input recipe to exist first (rtde.md §7, issue #18) —
// the optional URScript upload.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/boards/ur5e/ieee754.hpp"
#include "haptos/boards/ur5e/ur5e_board.hpp"
#include "haptos/boards/ur5e/urscript_text.hpp"

namespace haptos::boards::ur5e {
namespace {

constexpr std::size_t kNameBuffer_B = kMaxName_B + 1;
constexpr std::uint32_t kMaxDeadmanBit = 63;
constexpr std::uint32_t kDecimalBase = 10;
constexpr std::size_t kHostPort_B = sim_link::kHostMax_chars + 8;

// The output recipe, in OutputField order; the echo register's index is appended at open().
constexpr const char* kOutputNames[kOutEcho] = {
    "timestamp",   "actual_q",      "actual_qd",     "actual_TCP_pose",
    "robot_mode",  "safety_mode",   "runtime_state", "actual_digital_input_bits",
};
constexpr VarType kOutputTypes[kOutputFieldCount] = {
    VarType::kDouble, VarType::kVector6d, VarType::kVector6d, VarType::kVector6d, VarType::kInt32,
    VarType::kInt32,  VarType::kUint32,   VarType::kUint64,   VarType::kInt32,
};

void register_name(std::array<char, kNameBuffer_B>& out, const char* prefix, std::uint32_t index) {
  std::snprintf(out.data(), out.size(), "%s%u", prefix, static_cast<unsigned>(index));
}

// A decimal number up to `max`; false for anything else.
bool parse_uint(const char* text, std::size_t n, std::uint32_t max, std::uint32_t& out) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (text[i] < '0' || text[i] > '9' || v > max) {
      return false;
    }
    v = v * kDecimalBase + static_cast<std::uint64_t>(text[i] - '0');
  }
  out = static_cast<std::uint32_t>(v);
  return n > 0 && v <= max;
}

}  // namespace

bool parse_ur5e_spec(const char* spec, Ur5eBoardConfig& out,
                     std::array<char, kClientError_B>& error) noexcept {
  const char* comma = std::strchr(spec, ',');
  const std::size_t host_n = comma == nullptr ? std::strlen(spec) : static_cast<std::size_t>(comma - spec);
  std::array<char, kHostPort_B> host_port{};
  if (host_n == 0 || host_n > sim_link::kHostMax_chars) {
    std::snprintf(error.data(), error.size(), "ur5e@: expected HOST[:PORT], got '%s'", spec);
    return false;
  }
  std::memcpy(host_port.data(), spec, host_n);
  if (std::memchr(spec, ':', host_n) == nullptr) {
    std::snprintf(host_port.data() + host_n, host_port.size() - host_n, ":%u",
                  static_cast<unsigned>(kRtdePort));
  }
  sim_link::UdpAddress address{};
  sim_link::ErrorText text{};
  if (!sim_link::parse_host_port(host_port.data(), false, address, text)) {
    std::snprintf(error.data(), error.size(), "ur5e@: %s", text.c_str());
    return false;
  }
  out.ipv4 = address.ipv4;
  out.port = address.port;
  // Options: ",key=value" each.
  constexpr std::uint32_t kMaxPort = 65535;
  for (std::size_t i = 0; comma != nullptr && i < kMaxRecipeVariables; ++i) {
    const char* key = comma + 1;
    comma = std::strchr(key, ',');
    const std::size_t n = comma == nullptr ? std::strlen(key) : static_cast<std::size_t>(comma - key);
    const char* eq = static_cast<const char*>(std::memchr(key, '=', n));
    const std::size_t key_n = eq == nullptr ? n : static_cast<std::size_t>(eq - key);
    const char* value = eq == nullptr ? key + n : eq + 1;
    const std::size_t value_n = eq == nullptr ? 0 : n - key_n - 1U;
    std::uint32_t v = 0;
    bool ok = false;
    if (key_n == 6 && std::strncmp(key, "upload", key_n) == 0) {
      ok = parse_uint(value, value_n, kMaxPort, v) && v != 0U;
      out.upload_port = static_cast<std::uint16_t>(v);
    } else if (key_n == 4 && std::strncmp(key, "base", key_n) == 0) {
      ok = parse_uint(value, value_n, kMaxRegisterBase, v);
      out.register_base = v;
    } else if (key_n == 7 && std::strncmp(key, "deadman", key_n) == 0) {
      ok = parse_uint(value, value_n, kMaxDeadmanBit, v);
      out.deadman_input = v;
    } else if (key_n == 4 && std::strncmp(key, "opto", key_n) == 0 && value_n > 0U &&
               value[0] == '/') {
      ok = value_n < out.opto_device.size();
      if (ok) {
        std::memcpy(out.opto_device.data(), value, value_n);
        out.opto_device[value_n] = '\0';
      }
    } else if (key_n == 4 && std::strncmp(key, "opto", key_n) == 0) {
      ok = parse_uint(value, value_n, kMaxPort, v) && v != 0U;
      out.opto_port = static_cast<std::uint16_t>(v);
    } else {
      std::snprintf(error.data(), error.size(),
                    "ur5e@: unknown option '%.*s' (known: upload=PORT, base=0..40, deadman=0..63, "
                    "opto=PORT|/dev/PATH)",
                    static_cast<int>(n), key);
      return false;
    }
    if (!ok) {
      std::snprintf(error.data(), error.size(), "ur5e@: bad value in '%.*s'", static_cast<int>(n),
                    key);
      return false;
    }
  }
  if (out.upload_port != 0U && out.register_base != kDefaultRegisterBase) {
    std::snprintf(error.data(), error.size(),
                  "ur5e@: upload= sends the shipped program, which uses registers %u..%u: "
                  "drop base= or upload your own script",
                  static_cast<unsigned>(kDefaultRegisterBase),
                  static_cast<unsigned>(kDefaultRegisterBase + kInputFieldCount - 1U));
    return false;
  }
  return true;
}

IoResult Ur5eBoard::open() noexcept {
  close();
  if (config_.rate_Hz % kRobotRate_Hz != 0U || config_.rate_Hz == 0U) {
    std::snprintf(error_.data(), error_.size(),
                  "ur5e board: firmware rate %u Hz is not a multiple of the robot's 500 Hz",
                  static_cast<unsigned>(config_.rate_Hz));
    return IoResult::kError;
  }
  have_package_ = false;
  echo_seen_ = false;
  subcycle_ = 0;
  counter_ = 0;
  tau_sum_uNm_ = {};
  stats_ = {};
  const IoResult r = setup();
  if (r != IoResult::kOk) {
    rtde_close(client_);
  }
  return r;
}

IoResult Ur5eBoard::setup() noexcept {
  if (rtde_connect(client_, config_.ipv4, config_.port, kConnectTimeout_ms) != ClientResult::kOk) {
    return fail("ur5e board");
  }
  PackageView reply{};
  bool accepted = false;
  if (rtde_request(client_, encode_request_protocol_version(client_.tx, kProtocolVersion2),
                   PackageType::kRequestProtocolVersion, kSetupReplyTimeout_ms,
                   reply) != ClientResult::kOk) {
    return fail("ur5e board: protocol version");
  }
  if (decode_accepted_reply(reply, PackageType::kRequestProtocolVersion, accepted) !=
          RtdeError::kOk ||
      !accepted) {
    std::snprintf(error_.data(), error_.size(),
                  "ur5e board: the controller refused RTDE protocol version 2");
    return IoResult::kError;
  }
  if (rtde_request(client_, encode_get_controller_version(client_.tx),
                   PackageType::kGetUrcontrolVersion, kSetupReplyTimeout_ms,
                   reply) != ClientResult::kOk) {
    return fail("ur5e board: controller version");
  }
  ControllerVersion& v = stats_.version;
  const RtdeError version_error = decode_controller_version(reply, v);
  if (version_error != RtdeError::kOk) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: controller version reply: %s",
                  rtde_error_text(version_error));
    return IoResult::kError;
  }
  if (!has_direct_torque(v)) {
    std::snprintf(error_.data(), error_.size(),
                  "ur5e board: controller %u.%u.%u.%u is too old: direct_torque needs PolyScope "
                  ">= 5.23 (or >= 10.10)",
                  static_cast<unsigned>(v.major), static_cast<unsigned>(v.minor),
                  static_cast<unsigned>(v.bugfix), static_cast<unsigned>(v.build));
    return IoResult::kError;
  }

  NameList outputs{};
  std::array<char, kNameBuffer_B> name{};
  for (const char* n : kOutputNames) {
    static_cast<void>(add_name(outputs, n));
  }
  register_name(name, "output_int_register_", config_.register_base);
  static_cast<void>(add_name(outputs, name.data()));
  const std::uint64_t frequency = binary64_from_scaled(kRobotRate_Hz, 1);
  if (rtde_request(client_, encode_setup_outputs(client_.tx, frequency, outputs),
                   PackageType::kSetupOutputs, kSetupReplyTimeout_ms, reply) != ClientResult::kOk) {
    return fail("ur5e board: output setup");
  }
  RtdeError e = decode_setup_reply(reply, PackageType::kSetupOutputs, output_);
  if (e != RtdeError::kOk || output_.count != outputs.count) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: output setup reply: %s",
                  e != RtdeError::kOk ? rtde_error_text(e) : "one type per variable expected");
    return IoResult::kError;
  }
  for (std::size_t i = 0; i < outputs.count; ++i) {
    if (output_.types[i] != kOutputTypes[i]) {
      std::snprintf(error_.data(), error_.size(),
                    "ur5e board: output variable '%s' is %s on this controller (expected %s)",
                    outputs.names[i].data(), var_type_name(output_.types[i]),
                    var_type_name(kOutputTypes[i]));
      return IoResult::kError;
    }
  }

  NameList inputs{};
  for (std::uint32_t j = 0; j < kUr5eJoints; ++j) {
    register_name(name, "input_double_register_", config_.register_base + j);
    static_cast<void>(add_name(inputs, name.data()));
  }
  register_name(name, "input_int_register_", config_.register_base);
  static_cast<void>(add_name(inputs, name.data()));
  register_name(name, "input_int_register_", config_.register_base + 1U);
  static_cast<void>(add_name(inputs, name.data()));
  if (rtde_request(client_, encode_setup_inputs(client_.tx, inputs), PackageType::kSetupInputs,
                   kSetupReplyTimeout_ms, reply) != ClientResult::kOk) {
    return fail("ur5e board: input setup");
  }
  e = decode_setup_reply(reply, PackageType::kSetupInputs, input_);
  if (e != RtdeError::kOk || input_.count != inputs.count) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: input setup reply: %s",
                  e != RtdeError::kOk ? rtde_error_text(e) : "one type per variable expected");
    return IoResult::kError;
  }
  for (std::size_t i = 0; i < inputs.count; ++i) {
    const VarType expected = i < kUr5eJoints ? VarType::kDouble : VarType::kInt32;
    if (input_.types[i] == VarType::kInUse) {
      std::snprintf(error_.data(), error_.size(),
                    "ur5e board: input variable '%s' is IN_USE (another RTDE client or a "
                    "fieldbus owns it; try base=N)",
                    inputs.names[i].data());
      return IoResult::kError;
    }
    if (input_.types[i] != expected) {
      std::snprintf(error_.data(), error_.size(),
                    "ur5e board: input variable '%s' is %s on this controller (expected %s)",
                    inputs.names[i].data(), var_type_name(input_.types[i]),
                    var_type_name(expected));
      return IoResult::kError;
    }
  }
  if (input_.id == 0U) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: the controller returned input recipe id 0");
    return IoResult::kError;
  }

  // The OptoForce first, so that its frames accompany the first data package.
  if (config_.opto_device[0] != '\0' &&
      !opto_link_open_serial(opto_, config_.opto_device.data(), error_.data(), error_.size())) {
    return IoResult::kError;
  }
  if (config_.opto_device[0] == '\0' && config_.opto_port != 0U &&
      !opto_link_open(opto_, config_.ipv4, config_.opto_port, error_.data(), error_.size())) {
    return IoResult::kError;
  }
  if (rtde_request(client_, encode_start(client_.tx), PackageType::kStart, kSetupReplyTimeout_ms,
                   reply) != ClientResult::kOk) {
    return fail("ur5e board: start");
  }
  if (decode_accepted_reply(reply, PackageType::kStart, accepted) != RtdeError::kOk || !accepted) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: the controller refused to start");
    return IoResult::kError;
  }
  opened_ = true;
  // Real time: registers hold a zero command before the program starts. Lockstep: the emulator
  // steps on every input package, so the first one answers the first data package instead.
  if (!config_.lockstep && send_inputs(false, {}) != IoResult::kOk) {
    opened_ = false;
    return IoResult::kError;
  }
  if (config_.upload_port != 0U &&
      !send_script(config_.ipv4, config_.upload_port, kUrscriptText, sizeof kUrscriptText - 1U,
                   kConnectTimeout_ms, client_.error)) {
    opened_ = false;
    return fail("ur5e board");
  }
  return IoResult::kOk;
}

}  // namespace haptos::boards::ur5e
