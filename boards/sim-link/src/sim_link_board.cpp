// SimLinkBoard (sim_link_board.hpp): SensorFrames in, CommandFrames out, over one connected UDP
// socket.
#include "haptos/boards/sim_link/sim_link_board.hpp"

#include <time.h>

#include <cstdio>

namespace haptos::boards::sim_link {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
// Datagrams of another kind (or broken ones) tolerated in one read before it gives up the cycle.
constexpr std::uint32_t kMaxForeignPerRead = 64;

std::uint64_t monotonic_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kNsPerS + static_cast<std::uint64_t>(ts.tv_nsec);
}

// "sim link: <socket error>", cut to fit (the socket's message is as long as ours).
void link_error(ErrorText& out, const ErrorText& socket_error) noexcept {
  constexpr int kPrefix_chars = 10;  // "sim link: "
  constexpr int kRoom_chars = static_cast<int>(kErrorText_B) - kPrefix_chars - 1;
  std::snprintf(out.text.data(), out.text.size(), "sim link: %.*s", kRoom_chars,
                socket_error.c_str());
}

}  // namespace

SimLinkBoard::SimLinkBoard(const SimLinkBoardConfig& config) noexcept : config_(config) {}

SimLinkBoard::~SimLinkBoard() {
  close();
}

IoResult SimLinkBoard::send_safe_command() noexcept {
  wire::CommandFrame safe{};
  safe.seq = command_seq_;
  safe.t_ns = now_ns();
  safe.sensor_seq = last_sensor_seq_;
  safe.mode = wire::CommandMode::kZeroTorque;
  safe.n_joints = config_.n_joints;
  if (send_frame(sock_, safe) != UdpResult::kOk) {
    link_error(error_, sock_.error);
    return IoResult::kError;
  }
  return IoResult::kOk;
}

IoResult SimLinkBoard::open() noexcept {
  if (config_.n_joints > wire::kWireMaxJoints) {
    std::snprintf(error_.text.data(), error_.text.size(), "sim link: %u joints, at most %u",
                  static_cast<unsigned>(config_.n_joints),
                  static_cast<unsigned>(wire::kWireMaxJoints));
    return IoResult::kError;
  }
  if (udp_connect(sock_, config_.sim) != UdpResult::kOk) {
    link_error(error_, sock_.error);
    return IoResult::kError;
  }
  open_ = true;
  command_seq_ = 0;
  last_sensor_seq_ = 0;
  return send_safe_command();
}

IoResult SimLinkBoard::read(wire::SensorFrame& out) noexcept {
  if (!open_) {
    return IoResult::kClosed;
  }
  const std::uint64_t start_ns = monotonic_ns();
  const std::uint64_t timeout_ns = config_.lockstep ? kLockstepSilence_ns : 0;
  bool fresh = false;
  wire::SensorFrame newest{};
  for (std::uint32_t foreign = 0; foreign < kMaxForeignPerRead;) {
    wire::AnyFrame any{};
    // Real time: after the first frame, only take what is already queued.
    const FrameRecv r = recv_any_frame(sock_, fresh ? 0 : timeout_ns, any);
    if (r.io == UdpResult::kError) {
      link_error(error_, sock_.error);
      return IoResult::kError;
    }
    if (r.io == UdpResult::kTimeout) {
      break;
    }
    if (r.decode != wire::DecodeReason::kOk || any.kind != wire::FrameKind::kSensor) {
      ++rejected_;
      ++foreign;
      continue;
    }
    if (fresh) {
      ++skipped_;
    }
    newest = any.sensor;
    fresh = true;
    if (config_.lockstep) {
      break;  // exactly one step per cycle: the next frame is the next step
    }
  }
  if (!fresh) {
    if (config_.lockstep && monotonic_ns() - start_ns >= kLockstepSilence_ns) {
      std::snprintf(error_.text.data(), error_.text.size(),
                    "sim link: no SensorFrame for %llu s in lockstep",
                    static_cast<unsigned long long>(kLockstepSilence_ns / kNsPerS));
      return IoResult::kClosed;
    }
    return IoResult::kTimeout;
  }
  out = newest;
  last_sensor_seq_ = newest.seq;
  last_sim_ns_ = newest.t_sim_ns;
  return IoResult::kOk;
}

IoResult SimLinkBoard::write(const wire::CommandFrame& cmd) noexcept {
  if (!open_) {
    return IoResult::kClosed;
  }
  if (send_frame(sock_, cmd) != UdpResult::kOk) {
    link_error(error_, sock_.error);
    return IoResult::kError;
  }
  command_seq_ = cmd.seq + 1;
  return IoResult::kOk;
}

void SimLinkBoard::close() noexcept {
  if (!open_) {
    return;
  }
  static_cast<void>(send_safe_command());  // best effort: the link may already be gone
  udp_close(sock_);
  open_ = false;
}

std::uint64_t SimLinkBoard::now_ns() noexcept {
  return config_.lockstep ? last_sim_ns_ : monotonic_ns();
}

}  // namespace haptos::boards::sim_link
