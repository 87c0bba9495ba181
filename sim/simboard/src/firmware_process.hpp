// haptos-fw as a child process of the sim board (brief item 4): spawned with its flags, stopped
// with SIGINT (its safe stop: amps off, exit 0), killed when it does not stop in time.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace haptos::simboard {

class FirmwareProcess {
 public:
  // Spawns `path` with `args`; throws std::runtime_error (one line) when it cannot start.
  FirmwareProcess(const std::string& path, const std::vector<std::string>& args);
  FirmwareProcess(const FirmwareProcess&) = delete;
  FirmwareProcess& operator=(const FirmwareProcess&) = delete;
  ~FirmwareProcess();  // kills a child that is still running

  // True while the child has not exited; collects its status when it has.
  [[nodiscard]] bool running();
  // Sends SIGINT (haptos-fw's safe stop). In lockstep the child sees it only when its blocking
  // read returns, so the caller keeps serving it until running() is false or its patience ends.
  void interrupt();
  // SIGKILL if still running, then the exit status (128 + signal when killed by one).
  int kill_and_wait();
  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  [[nodiscard]] int exit_status() const noexcept { return status_; }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

// A free UDP port on 127.0.0.1: bound to port 0, read back, closed (the firmware binds it next).
[[nodiscard]] std::uint16_t pick_free_udp_port();

}  // namespace haptos::simboard
