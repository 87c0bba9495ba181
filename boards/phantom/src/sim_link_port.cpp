// SimLinkPort: the card's registers through the sim board's emulator over UDP (sim_link_port.hpp).
#include "haptos/boards/phantom/sim_link_port.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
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

// The options after HOST:PORT (sim_link_port.hpp): ",warm=PERMILLE" and ",limiting=0|1".
constexpr const char* kOptWarm = "warm=";
constexpr const char* kOptLimiting = "limiting=";
constexpr long kPermilleFull = 1000;
constexpr int kDecimal = 10;
constexpr std::size_t kMaxOptions = 2;

bool parse_option(const char* opt, PhantomBoardConfig& config) noexcept {
  const std::size_t warm = std::strlen(kOptWarm);
  const std::size_t limiting = std::strlen(kOptLimiting);
  char* end = nullptr;
  if (std::strncmp(opt, kOptWarm, warm) == 0) {
    const long permille = std::strtol(opt + warm, &end, kDecimal);
    if (end == opt + warm || (*end != '\0' && *end != ',') || permille < 0 ||
        permille >= kPermilleFull) {
      return false;
    }
    config.thermal_theta0 =
        fx::div<QNormTemp>(fx::Q<0>::from_raw(static_cast<std::int32_t>(permille)),
                           fx::Q<0>::from_raw(static_cast<std::int32_t>(kPermilleFull)));
    return true;
  }
  if (std::strncmp(opt, kOptLimiting, limiting) == 0) {
    const char v = opt[limiting];
    const char after = v == '\0' ? '\0' : opt[limiting + 1];
    if ((v != '0' && v != '1') || (after != '\0' && after != ',')) {
      return false;
    }
    config.thermal_limiting = v == '1';
    return true;
  }
  return false;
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
    std::snprintf(error.text.data(), error.text.size(), "expected phantom:sim@HOST:PORT, got '%s'",
                  spec == nullptr ? "" : spec);
    return nullptr;
  }
  // HOST:PORT up to the first ',' (a bounded copy), then the options.
  std::array<char, kMaxHostPortChars> host_port{};
  const char* options = std::strchr(spec + prefix, ',');
  const std::size_t n = options == nullptr ? std::strlen(spec + prefix)
                                           : static_cast<std::size_t>(options - (spec + prefix));
  if (n >= host_port.size()) {
    std::snprintf(error.text.data(), error.text.size(), "phantom:sim@: HOST:PORT too long in '%s'",
                  spec);
    return nullptr;
  }
  std::memcpy(host_port.data(), spec + prefix, n);
  SimLinkPortConfig port{};
  if (!sim_link::parse_host_port(host_port.data(), false, port.sim, error)) {
    return nullptr;
  }
  port.lockstep = lockstep;
  port.rate_Hz = rate_Hz;
  PhantomBoardConfig config{};
  config.rate_Hz = rate_Hz;
  for (std::size_t k = 0; options != nullptr; ++k) {
    if (k == kMaxOptions || !parse_option(options + 1, config)) {
      std::snprintf(error.text.data(), error.text.size(),
                    "phantom:sim@: bad option '%s' (known: warm=0..999, limiting=0|1)", options + 1);
      return nullptr;
    }
    options = std::strchr(options + 1, ',');
  }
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
