// Private to the RTDE server: one client connection's protocol state (rtde.md §8) and the
// controller's variables by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "haptos/devices/rtde/rtde_server.hpp"

namespace haptos::sim::devices::rtde {

struct RtdeServer::Session {
  std::uint64_t id = 0;
  int fd = -1;
  std::vector<std::uint8_t> rx;
  std::vector<std::uint8_t> tx;  // queued bytes the socket has not taken yet
  std::vector<std::uint8_t> held;  // data packages held back (Delivery::kHold), sent with the next
  std::uint16_t protocol = 1;    // until a V request is accepted (rtde.md §8)
  bool has_output = false;       // a valid output recipe is set up
  ur::Recipe output{};
  std::vector<std::string> output_names;
  std::uint64_t decimation = 1;  // a data package every this many control cycles
  std::vector<ur::Recipe> inputs;
  std::vector<std::vector<std::string>> input_names;
  std::uint32_t next_input_id = 1;
  bool started = false;
  std::uint64_t started_step = 0;
  bool awaiting_input = false;  // lockstep: a data package went out and no input came back yet
  bool closed = false;
};

namespace detail {

// Appends the value of output variable `name` (of `type`, from the variable table) to `w`.
void pack_output(const Ur5eController& c, const std::string& name, ur::VarType type,
                 ur::PackageWriter& w);
// Stores input variable `name` of `type` from its wire bytes; false for a non-finite double.
bool unpack_input(Ur5eController& c, const std::string& name, ur::VarType type,
                  const std::uint8_t* bytes);

}  // namespace detail
}  // namespace haptos::sim::devices::rtde
