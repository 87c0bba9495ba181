// The firmware process after its flags are parsed: servo model, config, board, sockets, the
// cycle loop (real time: absolute deadlines; lockstep: paced by the board), the safe stop and the
// statistics line. Exit status: 0 after a stop signal, --duration or the end of the simulation;
// 1 when the board or a socket fails; 2 for a bad spec, URL or config (one line on stderr).
#pragma once

#include "haptos/boards/linux/fw_options.hpp"

namespace haptos::boards::linux_platform {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

[[nodiscard]] int run_firmware(const FwOptions& options);

}  // namespace haptos::boards::linux_platform
