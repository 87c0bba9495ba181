// The OptoForce HEX-E link of Ur5eBoard (opto_link.hpp).
#include "haptos/boards/ur5e/opto_link.hpp"

#include <cstdio>

#include "haptos/fx/q.hpp"
#include "haptos/robot/forward_kinematics.hpp"
#include "haptos/robot/models.hpp"
#include "opto_serial.hpp"

namespace haptos::boards::ur5e {
namespace {

constexpr std::uint64_t kNsPerMs = 1'000'000ULL;
constexpr std::int32_t kMicroPerUnit = 1'000'000;
// Datagrams read per poll: a few more than one package's worth, so that a burst after a stall is
// taken up within a few packages without an unbounded loop.
constexpr std::uint32_t kMaxFramesPerPoll = 16;
constexpr std::size_t kDatagram_B = 64;

}  // namespace

void opto_link_config_command(std::array<std::uint8_t, ft::kOptoConfig_B>& out) noexcept {
  ft::OptoConfigCommand cmd{};
  cmd.speed = ft::opto_speed_code(kOptoRate_Hz);
  cmd.filter = kOptoFilterOff;
  cmd.zero = ft::kOptoZeroRemove;
  ft::encode_opto_config(cmd, out);
}

bool opto_link_open(OptoLink& link, std::uint32_t ipv4, std::uint16_t port, char* error,
                    std::size_t error_B) noexcept {
  opto_link_close(link);
  link.driver = ft::OptoDriverState{};
  link.reading = ft::OptoReading{};
  link.stats = OptoLinkStats{};
  link.packages_without_frame = 0;
  sim_link::UdpAddress peer{};
  peer.ipv4 = ipv4;
  peer.port = port;
  if (sim_link::udp_connect(link.socket, peer) != sim_link::UdpResult::kOk) {
    std::snprintf(error, error_B, "OptoForce link: %s", link.socket.error.c_str());
    return false;
  }
  std::array<std::uint8_t, ft::kOptoConfig_B> bytes{};
  opto_link_config_command(bytes);
  if (sim_link::udp_send(link.socket, bytes.data(), bytes.size()) != sim_link::UdpResult::kOk) {
    std::snprintf(error, error_B, "OptoForce link: config command: %s", link.socket.error.c_str());
    opto_link_close(link);
    return false;
  }
  // The reply; frames that were already streaming before it are skipped.
  for (std::uint32_t i = 0; i < kMaxFramesPerPoll; ++i) {
    std::array<std::uint8_t, kDatagram_B> buf{};
    std::size_t n = 0;
    const sim_link::UdpResult r = sim_link::udp_recv(link.socket, buf.data(), buf.size(),
                                                     kOptoReplyTimeout_ms * kNsPerMs, n);
    if (r != sim_link::UdpResult::kOk) {
      std::snprintf(error, error_B, "OptoForce link: no reply to the config command from port %u "
                    "within %u ms", static_cast<unsigned>(port),
                    static_cast<unsigned>(kOptoReplyTimeout_ms));
      opto_link_close(link);
      return false;
    }
    std::uint8_t err = 0;
    if (ft::decode_opto_reply(buf.data(), n, err)) {
      if (err != 0U) {
        std::snprintf(error, error_B, "OptoForce link: the DAQ refused the config command "
                      "(error %u)", static_cast<unsigned>(err));
        opto_link_close(link);
        return false;
      }
      link.open = true;
      return true;
    }
  }
  std::snprintf(error, error_B, "OptoForce link: no reply among the first %u datagrams",
                static_cast<unsigned>(kMaxFramesPerPoll));
  opto_link_close(link);
  return false;
}

void opto_link_close(OptoLink& link) noexcept {
  sim_link::udp_close(link.socket);
  detail::opto_serial_close(link);
  link.open = false;
}

void opto_link_poll(OptoLink& link, const std::array<std::int32_t, 6>& q_urad,
                    wire::SensorFrame& out) noexcept {
  if (!link.open) {
    return;
  }
  const robot::RobotModel& model = robot::models::kUr5e;
  for (std::size_t j = 0; j < model.n_joints && j < q_urad.size(); ++j) {
    link.fk.q[j] = fx::div<robot::QJointPos>(fx::Q<0>::from_raw(q_urad[j]),
                                             fx::Q<0>::from_raw(kMicroPerUnit));
  }
  robot::forward_kinematics(model, link.fk);
  bool got = link.serial_fd >= 0 && detail::opto_serial_take(link);
  for (std::uint32_t i = 0; link.serial_fd < 0 && i < kMaxFramesPerPoll; ++i) {
    std::array<std::uint8_t, kDatagram_B> buf{};
    std::size_t n = 0;
    if (sim_link::udp_recv(link.socket, buf.data(), buf.size(), 0, n) != sim_link::UdpResult::kOk) {
      break;
    }
    link.reading = ft::opto_update(link.config, link.driver, buf.data(), n,
                                   link.fk.T_base_sensor.R);
    ++link.stats.frames;
    got = true;
  }
  link.stats.bad_frames = link.driver.bad_frames + link.stream.bad_checksums;
  link.stats.lost = link.driver.lost_samples;
  link.packages_without_frame = got ? 0U : link.packages_without_frame + 1U;
  out.ft_status = link.packages_without_frame > kOptoStaleFrames ? wire::FtStatus::kFault
                                                                 : link.reading.status;
  for (std::size_t a = 0; a < out.force_sensor_mN.size(); ++a) {
    out.force_sensor_mN[a] = link.reading.force_mN[a];
    out.torque_sensor_uNm[a] = link.reading.torque_uNm[a];
  }
}

}  // namespace haptos::boards::ur5e
