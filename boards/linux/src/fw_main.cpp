// haptos-fw: the haptos firmware as a Linux process (boards/linux/README.md).
#include <cstdio>
#include <exception>
#include <optional>

#include "haptos/boards/linux/fw_options.hpp"
#include "haptos/boards/linux/fw_process.hpp"

int main(int argc, char** argv) {
  namespace lp = haptos::boards::linux_platform;
  try {
    const std::optional<lp::FwOptions> options = lp::parse_fw_options(argc, argv);
    if (!options) {
      return lp::kExitOk;  // --help
    }
    return lp::run_firmware(*options);
  } catch (const lp::UsageError& e) {
    std::fprintf(stderr, "haptos-fw: %s\n", e.what());
    return lp::kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haptos-fw: %s\n", e.what());
    return lp::kExitFailure;
  }
}
