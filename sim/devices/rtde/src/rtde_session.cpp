// The RTDE server's request handling, one package at a time (rtde_server.hpp; rtde.md §3, §8).
#include <bit>
#include <cmath>
#include <cstdio>
#include <string>

#include "session.hpp"

namespace haptos::sim::devices::rtde {
namespace {

using ur::PackageType;
using ur::RtdeError;
using ur::VarType;

std::uint8_t code(PackageType t) { return static_cast<std::uint8_t>(t); }

std::vector<std::string> names_of(const ur::NameList& list) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < list.count; ++i) {
    names.emplace_back(list.names[i].data());
  }
  return names;
}

}  // namespace

void RtdeServer::handle(Session& s, const ur::PackageView& p) {
  RtdeError error = RtdeError::kOk;
  switch (static_cast<PackageType>(p.type)) {
    case PackageType::kRequestProtocolVersion: {
      std::uint16_t version = 0;
      error = ur::decode_request_protocol_version(p, version);
      if (error == RtdeError::kOk) {
        const bool ok = version == 1U || version == ur::kProtocolVersion2;
        s.protocol = ok ? version : s.protocol;
        send_package(s, ur::encode_accepted_reply(tx_, PackageType::kRequestProtocolVersion, ok));
      }
      break;
    }
    case PackageType::kGetUrcontrolVersion:
      error = ur::decode_get_controller_version(p);
      if (error == RtdeError::kOk) {
        send_package(s, ur::encode_controller_version(tx_, controller_.options.version));
      }
      break;
    case PackageType::kTextMessage: {
      ur::TextMessage m{};
      error = ur::decode_text_message(p, m);
      if (error == RtdeError::kOk) {
        std::fprintf(stderr, "haptos-ursim: client %llu says (%s, level %u): %s\n",
                     static_cast<unsigned long long>(s.id), m.source.data(),
                     static_cast<unsigned>(m.level), m.message.data());
      }
      break;
    }
    case PackageType::kSetupOutputs: handle_setup_outputs(s, p); return;
    case PackageType::kSetupInputs: handle_setup_inputs(s, p); return;
    case PackageType::kStart:
      error = ur::decode_empty_request(p, PackageType::kStart);
      if (error == RtdeError::kOk) {
        // rtde.md §1/§3.6: no sync without a valid output recipe; the reply goes out before the
        // first data package.
        send_package(s, ur::encode_accepted_reply(tx_, PackageType::kStart, s.has_output));
        if (s.has_output) {
          s.started = true;
          s.started_step = controller_.steps;
          send_data(s);
        } else {
          send_text(s, "start refused: no valid output recipe", ur::MessageLevel::kError);
        }
      }
      break;
    case PackageType::kPause:
      error = ur::decode_empty_request(p, PackageType::kPause);
      if (error == RtdeError::kOk) {
        s.started = false;
        s.awaiting_input = false;
        send_package(s, ur::encode_accepted_reply(tx_, PackageType::kPause, true));
      }
      break;
    case PackageType::kDataPackage: handle_data(s, p); return;
    default: error = RtdeError::kUnknownType; break;
  }
  if (error != RtdeError::kOk) {
    ++stats_.bad_packages;
    send_text(s, std::string("package '") + static_cast<char>(p.type) +
                     "' rejected: " + ur::rtde_error_text(error),
              ur::MessageLevel::kError);
  }
}

void RtdeServer::handle_setup_outputs(Session& s, const ur::PackageView& p) {
  ur::NameList names{};
  double frequency_Hz = kMaxFrequency_Hz;
  RtdeError error = RtdeError::kOk;
  if (s.protocol >= ur::kProtocolVersion2) {
    std::uint64_t bits = 0;
    error = ur::decode_setup_outputs(p, bits, names);
    frequency_Hz = std::bit_cast<double>(bits);
  } else {
    // v1: names only, maximum rate (rtde.md §5). Reuse the v2 parser on the names alone.
    ur::PackageView names_only = p;
    names_only.type = code(PackageType::kSetupInputs);
    error = ur::decode_setup_inputs(names_only, names);
  }
  ur::Recipe recipe{};
  recipe.id = 1;  // rtde.md §3.4: one output recipe per connection
  if (error != RtdeError::kOk) {
    ++stats_.bad_packages;
    send_text(s, std::string("output setup rejected: ") + ur::rtde_error_text(error),
              ur::MessageLevel::kError);
    recipe.count = 0;
    s.has_output = false;
    send_package(s, ur::encode_setup_reply(tx_, PackageType::kSetupOutputs, recipe));
    return;
  }
  // rtde.md §5: an unsupported frequency is rejected — every type NOT_FOUND plus an ERROR text.
  const bool frequency_ok = std::isfinite(frequency_Hz) && frequency_Hz > 0.0 &&
                            frequency_Hz <= kMaxFrequency_Hz;
  recipe.count = names.count;
  for (std::size_t i = 0; i < names.count; ++i) {
    recipe.types[i] =
        frequency_ok ? ur::output_variable_type(names.names[i].data()) : VarType::kNotFound;
  }
  if (!frequency_ok) {
    char text[96];
    std::snprintf(text, sizeof text, "output frequency %g Hz is outside (0, 500] Hz", frequency_Hz);
    send_text(s, text, ur::MessageLevel::kError);
  }
  s.output = recipe;
  s.output_names = names_of(names);
  s.has_output = ur::recipe_valid(recipe);
  s.decimation = frequency_ok ? static_cast<std::uint64_t>(std::floor(kMaxFrequency_Hz / frequency_Hz))
                              : 1U;
  if (s.protocol < ur::kProtocolVersion2) {
    // v1 reply: the types without a recipe id (rtde.md §3.4).
    ur::PackageWriter w = ur::begin_package(tx_, PackageType::kSetupOutputs);
    for (std::size_t i = 0; i < recipe.count; ++i) {
      const char* t = ur::var_type_name(recipe.types[i]);
      if (i > 0) {
        ur::put_u8(w, ',');
      }
      ur::put_bytes(w, t, std::char_traits<char>::length(t));
    }
    send_package(s, ur::finish_package(w));
    return;
  }
  send_package(s, ur::encode_setup_reply(tx_, PackageType::kSetupOutputs, recipe));
}

void RtdeServer::handle_setup_inputs(Session& s, const ur::PackageView& p) {
  ur::NameList names{};
  const RtdeError error = ur::decode_setup_inputs(p, names);
  ur::Recipe recipe{};
  if (error != RtdeError::kOk) {
    ++stats_.bad_packages;
    send_text(s, std::string("input setup rejected: ") + ur::rtde_error_text(error),
              ur::MessageLevel::kError);
    send_package(s, ur::encode_setup_reply(tx_, PackageType::kSetupInputs, recipe));
    return;
  }
  recipe.count = names.count;
  bool valid = true;
  for (std::size_t i = 0; i < names.count; ++i) {
    const std::string name = names.names[i].data();
    VarType type = ur::input_variable_type(name.c_str());
    const auto owner = input_owner_.find(name);
    if (type != VarType::kNotFound && owner != input_owner_.end() && owner->second != &s) {
      type = VarType::kInUse;  // rtde.md §3.5: owned by another connection
    }
    valid = valid && ur::var_type_is_data(type);
    recipe.types[i] = type;
  }
  // rtde.md §3.5: an invalid recipe gets id 0 and claims nothing; valid ones are numbered
  // 1, 2, 3, ... per connection (ur_rtde hard-codes that order).
  if (valid && s.next_input_id <= ur::kMaxRecipes) {
    recipe.id = static_cast<std::uint8_t>(s.next_input_id++);
    s.inputs.push_back(recipe);
    s.input_names.push_back(names_of(names));
    for (const std::string& name : s.input_names.back()) {
      input_owner_[name] = &s;
    }
  }
  send_package(s, ur::encode_setup_reply(tx_, PackageType::kSetupInputs, recipe));
}

void RtdeServer::handle_data(Session& s, const ur::PackageView& p) {
  std::size_t index = 0;
  const RtdeError error = ur::decode_data_package(p, s.inputs.data(), s.inputs.size(), index);
  if (error != RtdeError::kOk || !s.started) {
    ++stats_.bad_packages;
    send_text(s,
              std::string("input data package dropped: ") +
                  (error != RtdeError::kOk ? ur::rtde_error_text(error) : "not started"),
              ur::MessageLevel::kError);
    return;
  }
  const ur::Recipe& recipe = s.inputs[index];
  const ur::DataReader reader{&p, &recipe};
  for (std::size_t i = 0; i < recipe.count; ++i) {
    if (!detail::unpack_input(controller_, s.input_names[index][i], recipe.types[i],
                              ur::field_bytes(reader, i))) {
      send_text(s, "input " + s.input_names[index][i] + " is not finite: ignored",
                ur::MessageLevel::kWarning);
    }
  }
  ++stats_.inputs_received;
  s.awaiting_input = false;
}

void RtdeServer::send_text(Session& s, const std::string& text, ur::MessageLevel level) {
  if (s.protocol >= ur::kProtocolVersion2) {
    send_package(s, ur::encode_text_message(tx_, text.c_str(), "haptos-ursim", level));
    return;
  }
  // v1 controller → client: level, then the message to the end (rtde.md §3.3).
  ur::PackageWriter w = ur::begin_package(tx_, PackageType::kTextMessage);
  ur::put_u8(w, static_cast<std::uint8_t>(level));
  ur::put_bytes(w, text.data(), text.size() > ur::kMaxText_B ? ur::kMaxText_B : text.size());
  send_package(s, ur::finish_package(w));
}

void RtdeServer::send_data(Session& s, bool hold) {
  ur::PackageWriter w = ur::begin_data_package(tx_, s.output.id);
  if (s.protocol < ur::kProtocolVersion2) {
    w.size_B = ur::kHeader_B;  // v1 data packages carry no recipe id (URCL's reading, rtde.md §3.7)
  }
  for (std::size_t i = 0; i < s.output.count; ++i) {
    detail::pack_output(controller_, s.output_names[i], s.output.types[i], w);
  }
  const std::size_t n_B = ur::finish_package(w);
  if (hold) {
    s.held.insert(s.held.end(), tx_.begin(), tx_.begin() + static_cast<std::ptrdiff_t>(n_B));
    ++stats_.data_held;
    return;
  }
  // The held packages go out in front, in the order the controller made them.
  s.tx.insert(s.tx.end(), s.held.begin(), s.held.end());
  s.held.clear();
  send_package(s, n_B);
  ++stats_.data_sent;
  s.awaiting_input = !s.inputs.empty();
}

}  // namespace haptos::sim::devices::rtde
