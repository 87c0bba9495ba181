// SimLinkBackend: TRC004 registers through the sim board's emulator over UDP
// (see sim_link_backend.hpp and wire/README.md "Port-level sim link").
#include "haptos/boards/trc/sim_link_backend.hpp"

#include <arpa/inet.h>

#include <cstdio>

#include "haptos/boards/trc/registers.hpp"
#include "haptos/boards/trc/trc_board.hpp"

namespace haptos::boards::trc {
namespace {

// The host as an IPv4 quad; false for anything else (the spec parser allows no names).
bool parse_ipv4(const SimLinkConfig& config, std::uint32_t& ipv4) noexcept {
  in_addr ip{};
  if (inet_pton(AF_INET, config.host, &ip) != 1) {
    return false;
  }
  ipv4 = ntohl(ip.s_addr);
  return true;
}

sim_link::PortLinkConfig port_link_config(const SimLinkConfig& config) noexcept {
  sim_link::PortLinkConfig out{};
  const int written = std::snprintf(out.sim.host.data(), out.sim.host.size(), "%.*s",
                                    static_cast<int>(sizeof config.host), config.host);
  static_cast<void>(written);  // kSpecHost_chars < kHostMax_chars: never cut
  static_cast<void>(parse_ipv4(config, out.sim.ipv4));  // a bad host fails at open()
  out.sim.port = config.udp_port;
  out.lockstep = config.lockstep;
  out.rate_Hz = config.rate_Hz == 0U ? kDefaultRate_Hz : config.rate_Hz;
  return out;
}

}  // namespace

SimLinkBackend::SimLinkBackend(const SimLinkConfig& config) noexcept
    : PortOverLink("trc", port_link_config(config)), config_(config) {}

IoResult SimLinkBackend::open() noexcept {
  if (link_.is_open()) {
    return IoResult::kOk;
  }
  std::uint32_t ipv4 = 0;
  if (!parse_ipv4(config_, ipv4) || config_.udp_port == 0) {
    return link_.fail(IoResult::kError, "bad address");
  }
  return link_.open();
}

std::uint16_t SimLinkBackend::read16(std::uint8_t offset) noexcept {
  // A read after a write must see the write's effect, and a STATUS poll while the A/D is busy
  // must see it finish: both ask for a fresh view of this step (the only registers ROBOT.C polls).
  const bool adc_poll =
      offset == kStatusReg && (link_.read16(kStatusReg) & kStatusAdcBusy) != 0U;
  if (link_.pending_writes() != 0U || adc_poll) {
    // In real time the sim board answers a mid-cycle request at its next step, up to one period
    // away, plus its own compute: allow two periods in the loop. Before the first cycle ends the
    // board is still opening (ROBOT.C's init sequence), which is not a real-time cycle: it waits
    // as long as lockstep does.
    constexpr std::uint64_t kMidCyclePeriods = 2;
    const bool opening = link_.cycle() == 0U;
    const std::uint64_t wait_ns =
        link_.lockstep() || opening ? kLockstepWait_ns : kMidCyclePeriods * link_.period_ns();
    if (!link_.request_snapshot(wait_ns)) {
      static_cast<void>(link_.fail(IoResult::kTimeout, "no snapshot after a mid-cycle write"));
    }
  }
  return link_.read16(offset);
}

void SimLinkBackend::aux_inputs(TrcAuxInputs& out) const noexcept {
  const wire::PortSnapshotFrame& view = link_.view();
  out.have_din = true;
  out.din = view.din;
  out.ft_valid = view.ft_valid != 0U;
  out.ft_rdt = view.ft_rdt;
  out.t_sim_ns = view.t_sim_ns;
  out.sim_step = view.sim_step;
}

std::uint64_t SimLinkBackend::monotonic_ns() const noexcept {
  return sim_link::PortLink::now_ns();
}

}  // namespace haptos::boards::trc
