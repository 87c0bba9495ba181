// Test-side helpers around a haptos-fw child process and a fake simulator: the sockets the sim
// board would bind, spawning the firmware with its flags, and collecting its exit and stderr.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "haptos/boards/sim_link/udp.hpp"
#include "haptos/wire/decode_any.hpp"

namespace haptos::boards::linux_platform::testing {

// Owns the child and its stderr file: both are gone when it goes out of scope.
struct FwChild {
  pid_t pid = -1;
  std::string stderr_path;

  FwChild() = default;
  FwChild(FwChild&& other) noexcept;
  FwChild(const FwChild&) = delete;
  FwChild& operator=(const FwChild&) = delete;
  FwChild& operator=(FwChild&&) = delete;
  ~FwChild();
};

// Binds 127.0.0.1:0 and returns the socket (its local.port is the bound port).
sim_link::UdpSocket bind_loopback();
// A free loopback port for haptos-fw to bind (bound once and released).
std::uint16_t free_port();
std::string loopback_url(std::uint16_t port);

// Starts haptos-fw with args; its stderr goes to a temp file.
FwChild spawn_fw(const std::vector<std::string>& args);
// Waits up to timeout_ms for the child; the exit status, or -1 if it had to be killed.
int wait_fw(FwChild& child, int timeout_ms);
std::string read_stderr(const FwChild& child);

// Receives one frame of any kind within timeout_ns; false on timeout or a bad datagram.
bool recv_frame(sim_link::UdpSocket& sock, std::uint64_t timeout_ns, wire::AnyFrame& out);

}  // namespace haptos::boards::linux_platform::testing
