// The scripted RTDE controller of the board tests (fake_controller.hpp).
#include "fake_controller.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace haptos::boards::ur5e::testing {
namespace {

constexpr int kPollStep_ms = 20;

void send_all(int fd, const std::uint8_t* data, std::size_t n) {
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t k = ::send(fd, data + sent, n - sent, MSG_NOSIGNAL);
    if (k <= 0) {
      return;
    }
    sent += static_cast<std::size_t>(k);
  }
}

}  // namespace

FakeController::FakeController(FakePolicy policy) : policy_(std::move(policy)) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_fd_, 1) != 0) {
    throw std::runtime_error("fake controller: cannot listen");
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { serve(); });
}

FakeController::~FakeController() {
  stop_ = true;
  if (thread_.joinable()) {
    thread_.join();
  }
  if (fd_ >= 0) {
    ::close(fd_);
  }
  ::close(listen_fd_);
}

bool FakeController::read_package(std::vector<std::uint8_t>& out, int timeout_ms) {
  for (int waited = 0; waited <= timeout_ms && !stop_; waited += kPollStep_ms) {
    PackageView v{};
    if (frame_package(rx_.data(), rx_.size(), v) == RtdeError::kOk) {
      out.assign(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(v.total_B));
      rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(v.total_B));
      return true;
    }
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, kPollStep_ms) == 1) {
      std::uint8_t chunk[4096];
      const ssize_t k = ::recv(fd_, chunk, sizeof chunk, 0);
      if (k <= 0) {
        return false;
      }
      rx_.insert(rx_.end(), chunk, chunk + k);
    }
  }
  return false;
}

void FakeController::serve() {
  pollfd p{listen_fd_, POLLIN, 0};
  for (int i = 0; i < 250 && !stop_ && ::poll(&p, 1, kPollStep_ms) != 1; ++i) {
  }
  if (stop_) {
    return;
  }
  fd_ = ::accept(listen_fd_, nullptr, nullptr);
  PackageBuffer tx{};
  std::vector<std::uint8_t> pkg;
  while (!stop_ && read_package(pkg, 100000)) {
    PackageView v{};
    static_cast<void>(frame_package(pkg.data(), pkg.size(), v));
    std::size_t n = 0;
    switch (static_cast<PackageType>(v.type)) {
      case PackageType::kRequestProtocolVersion:
        n = encode_accepted_reply(tx, PackageType::kRequestProtocolVersion, policy_.accept_protocol);
        break;
      case PackageType::kGetUrcontrolVersion: n = encode_controller_version(tx, policy_.version); break;
      case PackageType::kSetupOutputs:
      case PackageType::kSetupInputs: {
        const bool is_output = v.type == static_cast<std::uint8_t>(PackageType::kSetupOutputs);
        NameList names{};
        std::uint64_t f = 0;
        static_cast<void>(is_output ? decode_setup_outputs(v, f, names) : decode_setup_inputs(v, names));
        Recipe r{};
        r.id = 1;
        r.count = names.count;
        for (std::size_t i = 0; i < names.count; ++i) {
          const std::string name = names.names[i].data();
          const auto o = policy_.type_override.find(name);
          r.types[i] = o != policy_.type_override.end() ? o->second
                       : is_output                      ? output_variable_type(name.c_str())
                                                        : input_variable_type(name.c_str());
          if (is_output) {
            output_names_.push_back(name);
            output_types_.push_back(r.types[i]);
          } else {
            input_names_.push_back(name);
          }
          r.id = var_type_is_data(r.types[i]) ? r.id : 0U;
        }
        n = encode_setup_reply(tx, static_cast<PackageType>(v.type), r);
        break;
      }
      case PackageType::kStart: n = encode_accepted_reply(tx, PackageType::kStart, true); break;
      case PackageType::kPause: n = encode_accepted_reply(tx, PackageType::kPause, true); break;
      case PackageType::kDataPackage: {
        const std::lock_guard<std::mutex> lock(mutex_);
        inputs_.emplace_back(v.payload + 1, v.payload + v.payload_B);
        break;
      }
      default: break;
    }
    if (n > 0) {
      send_all(fd_, tx.data(), n);
    }
    if (v.type == static_cast<std::uint8_t>(PackageType::kStart)) {
      started_ = true;
    }
  }
}

bool FakeController::wait_started() {
  for (int i = 0; i < 500 && !started_; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return started_;
}

void FakeController::send(const FakeSample& s) { send_burst({s}); }

void FakeController::send_burst(const std::vector<FakeSample>& samples) {
  std::vector<std::uint8_t> bytes;
  for (const FakeSample& s : samples) {
    const std::vector<std::uint8_t> one = encode(s);
    bytes.insert(bytes.end(), one.begin(), one.end());
  }
  send_all(fd_, bytes.data(), bytes.size());
}

std::vector<std::uint8_t> FakeController::encode(const FakeSample& s) const {
  PackageBuffer tx{};
  PackageWriter w = begin_data_package(tx, 1);
  const auto put_d = [&w](double x) { put_u64(w, std::bit_cast<std::uint64_t>(x)); };
  for (std::size_t i = 0; i < output_names_.size(); ++i) {
    const std::string& n = output_names_[i];
    if (n == "timestamp") {
      put_d(s.t_s);
    } else if (n == "actual_q") {
      for (double x : s.q_rad) put_d(x);
    } else if (n == "actual_qd") {
      for (double x : s.qd_rad_per_s) put_d(x);
    } else if (n == "actual_TCP_pose") {
      for (int k = 0; k < 6; ++k) put_d(0.0);
    } else if (n == "robot_mode") {
      put_i32(w, s.robot_mode);
    } else if (n == "safety_mode") {
      put_i32(w, s.safety_mode);
    } else if (n == "runtime_state") {
      put_u32(w, s.runtime_state);
    } else if (n == "actual_digital_input_bits") {
      put_u64(w, s.digital_inputs);
    } else {
      put_i32(w, s.echo);
    }
  }
  const std::size_t size = finish_package(w);
  return {tx.begin(), tx.begin() + static_cast<std::ptrdiff_t>(size)};
}

std::vector<std::vector<std::uint8_t>> FakeController::inputs() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return inputs_;
}

}  // namespace haptos::boards::ur5e::testing
