// SimLinkPort: the card's registers through the sim board's emulator over UDP (sim_link_port.hpp).
#include "haptos/boards/phantom/sim_link_port.hpp"

#include <cstdio>
#include <cstring>

#include "haptos/boards/phantom/registers.hpp"

namespace haptos::boards::phantom {
namespace {

sim_link::PortLinkConfig port_link_config(const SimLinkPortConfig& config) noexcept {
  sim_link::PortLinkConfig out{};
  out.sim = config.sim;
  out.lockstep = config.lockstep;
  out.rate_Hz = config.rate_Hz == 0U ? kDefaultRate_Hz : config.rate_Hz;
  return out;
}

}  // namespace

SimLinkPort::SimLinkPort(const SimLinkPortConfig& config) noexcept
    : PortOverLink("phantom", port_link_config(config)) {}

IoResult SimLinkPort::open() noexcept {
  if (link_.is_open()) {
    return IoResult::kOk;
  }
  const IoResult opened = link_.open();
  if (opened != IoResult::kOk) {
    return opened;
  }
  if (link_.read16(offset(Reg::kId)) != kCardId) {
    return link_.fail(IoResult::kError, "no PHANToM card id in the sim board's register window");
  }
  hello_unused_ = true;
  return IoResult::kOk;
}

IoResult SimLinkPort::begin_cycle() noexcept {
  const bool wait_for_step = !hello_unused_ || !link_.is_open();
  const IoResult begun = link_.begin_cycle(wait_for_step);
  if (begun == IoResult::kOk && !wait_for_step) {
    hello_unused_ = false;
  }
  return begun;
}

std::uint16_t SimLinkPort::read16(std::uint8_t offset) noexcept {
  if ((offset & 1U) != 0U || offset >= kWindow_B) {
    static_cast<void>(link_.fail(IoResult::kError, "register offset outside the window"));
    return 0;
  }
  return link_.read16(offset);
}

IoResult SimLinkPort::end_cycle() noexcept {
  const IoResult sent = link_.end_cycle();
  return sent == IoResult::kOk && !link_.io_failed() ? IoResult::kOk
                                                      : link_.fail(IoResult::kClosed, "send failed");
}

std::uint64_t SimLinkPort::monotonic_ns() const noexcept {
  return link_.lockstep() ? link_.view().t_sim_ns : sim_link::PortLink::now_ns();
}

Board* make_sim_board(const char* spec, std::uint32_t rate_Hz, bool lockstep,
                      SimBoardStorage& storage, sim_link::ErrorText& error) noexcept {
  const std::size_t prefix = std::strlen(kSimBoardPrefix);
  if (spec == nullptr || std::strncmp(spec, kSimBoardPrefix, prefix) != 0) {
    std::snprintf(error.text.data(), error.text.size(),
                  "expected phantom:sim@HOST:PORT, got '%s'", spec == nullptr ? "" : spec);
    return nullptr;
  }
  SimLinkPortConfig port{};
  if (!sim_link::parse_host_port(spec + prefix, false, port.sim, error)) {
    return nullptr;
  }
  port.lockstep = lockstep;
  port.rate_Hz = rate_Hz;
  PhantomBoardConfig config{};
  config.rate_Hz = rate_Hz;
  for (std::size_t i = 0; i < kPhantomJoints; ++i) {
    // Actuator angles: (q1, q2, q3) = (joint1, joint2, joint3 + joint2), conversions.hpp.
    const double theta = i == 2 ? kSimInkwellJoint_rad[2] + kSimInkwellJoint_rad[1]
                                : kSimInkwellJoint_rad[i];
    config.inkwell_actuator_rad[i] = QJointPos::from_double(theta);
  }
  storage.board.reset();
  storage.port.emplace(port);
  storage.board.emplace(*storage.port, config);
  return &*storage.board;
}

}  // namespace haptos::boards::phantom
