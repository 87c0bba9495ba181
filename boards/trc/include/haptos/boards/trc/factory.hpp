// Builds a TRC board from its --board spec into caller-provided static storage (no heap), for
// haptos-fw: parse_trc_board_spec() the spec, then make_trc_board(). Linux only (backends).
#pragma once

#include <optional>

#include "haptos/boards/board.hpp"
#include "haptos/boards/trc/dev_mem_backend.hpp"
#include "haptos/boards/trc/dev_port_backend.hpp"
#include "haptos/boards/trc/sim_link_backend.hpp"
#include "haptos/boards/trc/spec.hpp"
#include "haptos/boards/trc/trc_board.hpp"

namespace haptos::boards::trc {

struct TrcBoardOptions {
  std::uint32_t rate_Hz = kDefaultRate_Hz;
  bool lockstep = false;   // sim link only (--lockstep)
  DeadmanSpec deadman{};   // real card only (--deadman)
  TrcBoardConfig board{};  // its rate_Hz is overwritten by rate_Hz
};

// Holds the backend and the board; give it static storage duration.
struct TrcBoardStorage {
  std::optional<SimLinkBackend> sim;
  std::optional<DevPortBackend> port;
  std::optional<DevMemBackend> mem;
  std::optional<TrcBoard> board;
};

// Constructs backend + board (not yet opened) in storage; nullptr with a one-line err on a bad
// combination (e.g. --lockstep with a real card, --deadman with the sim link).
Board* make_trc_board(const TrcBoardSpec& spec, const TrcBoardOptions& options,
                      TrcBoardStorage& storage, SpecError& err) noexcept;

}  // namespace haptos::boards::trc
