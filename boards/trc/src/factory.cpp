// make_trc_board: spec + options -> backend + TrcBoard in static storage (see factory.hpp).
#include "haptos/boards/trc/factory.hpp"

#include <cstring>

namespace haptos::boards::trc {
namespace {

bool refuse(SpecError& err, const char* text) {
  std::strncpy(err.text, text, kSpecError_chars - 1);
  err.text[kSpecError_chars - 1] = '\0';
  return false;
}

}  // namespace

Board* make_trc_board(const TrcBoardSpec& spec, const TrcBoardOptions& options,
                      TrcBoardStorage& storage, SpecError& err) noexcept {
  TrcBoardConfig config = options.board;
  config.rate_Hz = options.rate_Hz;
  storage.board.reset();
  storage.sim.reset();
  storage.port.reset();
  storage.mem.reset();
  TrcPort* port = nullptr;
  switch (spec.kind) {
    case TrcBackendKind::kSimLink: {
      if (options.deadman.present) {
        refuse(err, "trc: --deadman is for a real card; the sim board supplies the switches");
        return nullptr;
      }
      SimLinkConfig link{};
      std::memcpy(link.host, spec.host, sizeof link.host);
      link.host[sizeof link.host - 1] = '\0';
      link.udp_port = spec.udp_port;
      link.lockstep = options.lockstep;
      link.rate_Hz = options.rate_Hz;
      port = &storage.sim.emplace(link);
      break;
    }
    case TrcBackendKind::kDevPort:
      if (options.lockstep) {
        refuse(err, "trc: --lockstep needs the sim board (trc:sim@HOST:PORT), not a real card");
        return nullptr;
      }
      port = &storage.port.emplace(static_cast<std::uint16_t>(spec.base), options.deadman);
      break;
    case TrcBackendKind::kDevMem:
      if (options.lockstep || options.deadman.present) {
        refuse(err, options.lockstep
                        ? "trc: --lockstep needs the sim board (trc:sim@HOST:PORT), not a real card"
                        : "trc: --deadman needs the port backend (trc:port@BASE)");
        return nullptr;
      }
      port = &storage.mem.emplace(spec.base);
      break;
  }
  if (port == nullptr) {
    refuse(err, "trc: unknown backend");
    return nullptr;
  }
  return &storage.board.emplace(*port, config);
}

}  // namespace haptos::boards::trc
