// Ur5eBoard's cycle (ur5e_board.hpp): RTDE data packages → SensorFrames, CommandFrames → the
// torque registers. Setup and the spec parser are in ur5e_setup.cpp.
#include "haptos/boards/ur5e/ur5e_board.hpp"

#include <time.h>

#include <cstdio>

#include "haptos/boards/ur5e/ieee754.hpp"

namespace haptos::boards::ur5e {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000ULL;
constexpr std::uint64_t kNsPerMs = 1'000'000ULL;
constexpr std::int64_t kHalfRobotPeriod_ns = kRobotPeriod_ns / 2;

std::uint64_t monotonic_now_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * kNsPerS + static_cast<std::uint64_t>(ts.tv_nsec);
}

void sleep_until(std::uint64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / kNsPerS);
  ts.tv_nsec = static_cast<long>(t_ns % kNsPerS);
  static_cast<void>(::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr));
}

bool safety_ok(std::int32_t mode) {
  return mode == static_cast<std::int32_t>(SafetyMode::kNormal) ||
         mode == static_cast<std::int32_t>(SafetyMode::kReduced);
}

bool estop(std::int32_t mode) {
  return mode == static_cast<std::int32_t>(SafetyMode::kSystemEmergencyStop) ||
         mode == static_cast<std::int32_t>(SafetyMode::kRobotEmergencyStop);
}

std::uint8_t joint_bits() { return static_cast<std::uint8_t>((1U << kUr5eJoints) - 1U); }

}  // namespace

Ur5eBoard::Ur5eBoard(const Ur5eBoardConfig& config) noexcept : config_(config) {
  const std::uint32_t rate = config_.rate_Hz < kRobotRate_Hz ? kRobotRate_Hz : config_.rate_Hz;
  subcycles_ = rate / kRobotRate_Hz;
  period_ns_ = kRobotPeriod_ns / subcycles_;
}

Ur5eBoard::~Ur5eBoard() { close(); }

IoResult Ur5eBoard::fail(const char* what) noexcept {
  std::snprintf(error_.data(), error_.size(), "%s: %s", what, client_.error.data());
  return IoResult::kError;
}

IoResult Ur5eBoard::wait_package() noexcept {
  const int timeout_ms = static_cast<int>(config_.lockstep ? kLockstepTimeout_ms : kLateTimeout_ms);
  PackageView p{};
  std::uint32_t superseded = 0;
  const ClientResult r = rtde_receive_newest(client_, timeout_ms, p, superseded);
  if (r == ClientResult::kTimeout) {
    if (config_.lockstep) {
      std::snprintf(error_.data(), error_.size(),
                    "RTDE: no data package for %u ms (the controller stopped stepping)",
                    static_cast<unsigned>(kLockstepTimeout_ms));
      return IoResult::kClosed;
    }
    ++stats_.timeouts;
    std::snprintf(error_.data(), error_.size(),
                  "RTDE: no data package within %u ms (%llu read timeouts so far)",
                  static_cast<unsigned>(kLateTimeout_ms),
                  static_cast<unsigned long long>(stats_.timeouts));
    return IoResult::kTimeout;
  }
  if (r != ClientResult::kOk) {
    std::snprintf(error_.data(), error_.size(), "%s", client_.error.data());
    return r == ClientResult::kClosed ? IoResult::kClosed : IoResult::kError;
  }
  std::size_t index = 0;
  const RtdeError decoded = decode_data_package(p, &output_, 1, index);
  if (decoded != RtdeError::kOk) {
    std::snprintf(error_.data(), error_.size(), "RTDE data package: %s",
                  rtde_error_text(decoded));
    return IoResult::kTimeout;  // a corrupted sample: stale this cycle
  }
  const DataReader d{&p, &output_};
  std::int64_t t_ns = 0;
  std::int64_t robot_mode = 0;
  std::int64_t safety_mode = 0;
  std::int64_t runtime_state = 0;
  std::int64_t inputs = 0;
  std::int64_t echo = 0;
  std::array<std::int32_t, kUr5eJoints> q{};
  std::array<std::int32_t, kUr5eJoints> qd{};
  std::array<std::int32_t, kUr5eJoints> pose{};
  const RtdeError errors[] = {
      read_scaled64(d, kOutTimestamp, kNanoPerUnit, t_ns),
      read_scaled(d, kOutActualQ, kMicroPerUnit, q.data(), kUr5eJoints),
      read_scaled(d, kOutActualQd, kMicroPerUnit, qd.data(), kUr5eJoints),
      read_scaled(d, kOutActualTcpPose, kMicroPerUnit, pose.data(), kUr5eJoints),
      read_integer(d, kOutRobotMode, robot_mode),
      read_integer(d, kOutSafetyMode, safety_mode),
      read_integer(d, kOutRuntimeState, runtime_state),
      read_integer(d, kOutDigitalInputs, inputs),
      read_integer(d, kOutEcho, echo),
  };
  for (const RtdeError e : errors) {
    if (e != RtdeError::kOk) {
      std::snprintf(error_.data(), error_.size(), "RTDE data package: %s", rtde_error_text(e));
      return IoResult::kTimeout;
    }
  }
  if (!have_package_) {
    t0_ns_ = t_ns;
  }
  // Packages since the first, from the controller's own clock (rounded to its 2 ms grid).
  const std::int64_t since_ns = t_ns - t0_ns_;
  const std::uint64_t index_now =
      since_ns <= 0 ? 0U
                    : static_cast<std::uint64_t>((since_ns + kHalfRobotPeriod_ns) /
                                                 std::int64_t{kRobotPeriod_ns});
  if (have_package_ && index_now <= index_) {
    std::snprintf(error_.data(), error_.size(),
                  "RTDE: data package timestamp %lld ns does not advance",
                  static_cast<long long>(t_ns));
    return IoResult::kTimeout;
  }
  // Between the last package used and this one: the late ones came (superseded), the rest
  // never did.
  const std::uint64_t between = have_package_ ? index_now - index_ - 1U : 0U;
  const std::uint64_t missed = between > superseded ? between - superseded : 0U;
  if (missed > 0U) {
    stats_.missed += missed;
    std::snprintf(error_.data(), error_.size(),
                  "RTDE: %llu data package(s) missed before t = %lld ns (%llu so far)",
                  static_cast<unsigned long long>(missed), static_cast<long long>(t_ns),
                  static_cast<unsigned long long>(stats_.missed));
  }
  if (superseded > 0U) {
    stats_.late += superseded;
    // Lockstep: each late package is a robot period in which no fresh sample reached the
    // firmware, as the real-time read would have timed out through it.
    stale_pending_ = config_.lockstep ? superseded * subcycles_ : 0U;
    std::snprintf(error_.data(), error_.size(),
                  "RTDE: %u data package(s) late (a newer one had arrived) before t = %lld ns "
                  "(%llu so far)",
                  static_cast<unsigned>(superseded), static_cast<long long>(t_ns),
                  static_cast<unsigned long long>(stats_.late));
  }
  index_ = index_now;
  have_package_ = true;
  t_ns_ = t_ns;
  arrival_ns_ = monotonic_now_ns();
  q_urad_ = q;
  qd_urad_per_s_ = qd;
  tcp_pose_ = pose;
  robot_mode_ = static_cast<std::int32_t>(robot_mode);
  safety_mode_ = static_cast<std::int32_t>(safety_mode);
  runtime_state_ = static_cast<std::uint32_t>(runtime_state);
  digital_inputs_ = static_cast<std::uint64_t>(inputs);
  echo_ = static_cast<std::int32_t>(echo);
  // The script echoes the counter of the last input it applied; ours is counter_.
  // In lockstep it is the one sent last; in real time it may be one behind.
  const bool tracking = echo_ != 0 && (echo_ == counter_ || echo_ == counter_ - 1);
  echo_seen_ = echo_seen_ || tracking;
  stats_.echo_lag = tracking ? 0U : stats_.echo_lag + 1U;
  ++stats_.packages;
  return IoResult::kOk;
}

void Ur5eBoard::fill(wire::SensorFrame& out) const noexcept {
  const std::uint32_t k = subcycle_;
  out.seq = static_cast<std::uint32_t>(index_ * subcycles_ + k + 1U);
  const std::uint64_t t_ns =
      static_cast<std::uint64_t>(t_ns_ - t0_ns_) + std::uint64_t{k} * period_ns_;
  out.t_ns = t_ns;
  out.t_sim_ns = config_.lockstep ? t_ns : 0U;
  out.sim_step = config_.lockstep ? out.seq : 0U;
  out.n_joints = static_cast<std::uint8_t>(kUr5eJoints);
  out.valid = wire::kSensorValidPosition | wire::kSensorValidVelocity;
  // The OptoForce's reading at this package (kAbsent without one, and while it takes its offset).
  out.ft_status = opto_.open ? ft_.ft_status : wire::FtStatus::kAbsent;
  out.force_sensor_mN = ft_.force_sensor_mN;
  out.torque_sensor_uNm = ft_.torque_sensor_uNm;
  const std::int64_t dt_ns = std::int64_t{k} * period_ns_;
  for (std::size_t j = 0; j < kUr5eJoints; ++j) {
    // Zero-order hold of q̇ over the sub-cycle (rad/s · ns / 10^9 = rad).
    const std::int64_t dq = std::int64_t{qd_urad_per_s_[j]} * dt_ns / std::int64_t{kNsPerS};
    out.q_urad[j] = static_cast<std::int32_t>(q_urad_[j] + dq);
    out.qd_urad_per_s[j] = qd_urad_per_s_[j];
    out.enc_counts[j] = 0;
  }
  const bool running = robot_mode_ == static_cast<std::int32_t>(RobotMode::kRunning);
  const bool playing = runtime_state_ == static_cast<std::uint32_t>(RuntimeState::kPlaying);
  const bool lagging = echo_seen_ && stats_.echo_lag > kMaxEchoLag_packages;
  std::uint32_t din = 0;
  if (((digital_inputs_ >> config_.deadman_input) & 1U) != 0U) {
    din |= wire::kDinDeadmanHeld;
  }
  if (estop(safety_mode_)) {
    din |= wire::kDinEstopPressed;
  }
  if (running && safety_ok(safety_mode_) && playing && echo_seen_) {
    din |= std::uint32_t{joint_bits()} << wire::kDinAmpOkShift;
  }
  if (running) {
    din |= std::uint32_t{joint_bits()} << wire::kDinBrakeReleasedShift;
  }
  out.din = din;
  std::uint32_t status = config_.lockstep ? wire::kBoardStatusLockstep : 0U;
  if (!safety_ok(safety_mode_)) {
    status |= wire::kBoardFaultProtectiveStop;
  }
  if (lagging) {
    status |= wire::kBoardFaultComm;
  }
  out.board_status = status;
  out.watchdog = !echo_seen_ ? wire::BoardWatchdog::kDisarmed
                 : lagging   ? wire::BoardWatchdog::kExpired
                             : wire::BoardWatchdog::kArmed;
}

IoResult Ur5eBoard::read(wire::SensorFrame& out) noexcept {
  if (!opened_) {
    std::snprintf(error_.data(), error_.size(), "ur5e board: read() before open()");
    return IoResult::kError;
  }
  read_ok_ = false;
  if (subcycle_ == 0U) {
    if (!unread_) {
      const IoResult r = wait_package();
      if (r != IoResult::kOk) {
        return r;
      }
      opto_link_poll(opto_, q_urad_, ft_);
      unread_ = true;
    }
    if (stale_pending_ > 0U) {
      // Lockstep: the stale cycles of the late packages come before the newest package.
      --stale_pending_;
      return IoResult::kTimeout;
    }
    unread_ = false;
  } else if (!config_.lockstep) {
    sleep_until(arrival_ns_ + std::uint64_t{subcycle_} * period_ns_);
  }
  fill(out);
  read_ok_ = true;
  return IoResult::kOk;
}

IoResult Ur5eBoard::write(const wire::CommandFrame& cmd) noexcept {
  if (!opened_ || !have_package_ || !read_ok_) {
    // No frame this cycle (late or corrupted package): the command answers nothing and the
    // sub-cycle waits for the package; the robot keeps the last input until then.
    return opened_ ? IoResult::kOk : IoResult::kError;
  }
  read_ok_ = false;
  const bool torque = cmd.mode == wire::CommandMode::kTorque;
  for (std::size_t j = 0; j < kUr5eJoints; ++j) {
    const bool on = torque && ((cmd.amp_enable_mask >> j) & 1U) != 0U;
    tau_sum_uNm_[j] += on ? cmd.tau_uNm[j] : 0;
  }
  enable_ = torque && (cmd.amp_enable_mask & joint_bits()) != 0U;
  subcycle_ = (subcycle_ + 1U) % subcycles_;
  if (subcycle_ != 0U) {
    return IoResult::kOk;
  }
  std::array<std::int64_t, kUr5eJoints> mean{};
  for (std::size_t j = 0; j < kUr5eJoints; ++j) {
    mean[j] = tau_sum_uNm_[j] / static_cast<std::int64_t>(subcycles_);
    tau_sum_uNm_[j] = 0;
  }
  return send_inputs(enable_, mean);
}

IoResult Ur5eBoard::send_inputs(bool enable,
                                const std::array<std::int64_t, kUr5eJoints>& tau_uNm) noexcept {
  ++counter_;
  PackageWriter w = begin_data_package(client_.tx, input_.id);
  for (std::size_t j = 0; j < kUr5eJoints; ++j) {
    put_u64(w, binary64_from_scaled(tau_uNm[j], kMicroPerUnit));
  }
  put_i32(w, counter_);
  put_i32(w, enable ? 1 : 0);
  const ClientResult r = rtde_send(client_, finish_package(w));
  if (r != ClientResult::kOk) {
    std::snprintf(error_.data(), error_.size(), "%s", client_.error.data());
    return r == ClientResult::kClosed ? IoResult::kClosed : IoResult::kError;
  }
  ++stats_.inputs_sent;
  return IoResult::kOk;
}

void Ur5eBoard::close() noexcept {
  if (client_.fd >= 0) {
    if (opened_) {
      static_cast<void>(send_inputs(false, {}));
      PackageView reply{};
      constexpr int kPauseReplyTimeout_ms = 200;
      static_cast<void>(rtde_request(client_, encode_pause(client_.tx), PackageType::kPause,
                                     kPauseReplyTimeout_ms, reply));
    }
    rtde_close(client_);
  }
  opto_link_close(opto_);
  opened_ = false;
}

std::uint64_t Ur5eBoard::now_ns() noexcept {
  if (!config_.lockstep) {
    return monotonic_now_ns();
  }
  const std::uint64_t base = have_package_ ? static_cast<std::uint64_t>(t_ns_ - t0_ns_) : 0U;
  // The sub-cycle just read ended one period ago.
  const std::uint32_t k = subcycle_ == 0U ? subcycles_ - 1U : subcycle_ - 1U;
  return base + std::uint64_t{k} * period_ns_;
}

static_assert(kNsPerMs * 2U == kRobotPeriod_ns, "the UR5e control period is 2 ms");

}  // namespace haptos::boards::ur5e
