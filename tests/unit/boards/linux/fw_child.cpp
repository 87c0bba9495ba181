#include "fw_child.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

extern char** environ;

namespace haptos::boards::linux_platform::testing {

namespace sl = sim_link;

sl::UdpSocket bind_loopback() {
  sl::UdpSocket sock{};
  sl::UdpAddress any{};
  sl::ErrorText error{};
  if (!sl::parse_host_port("127.0.0.1:0", true, any, error) ||
      sl::udp_bind(sock, any) != sl::UdpResult::kOk) {
    std::abort();
  }
  return sock;
}

std::uint16_t free_port() {
  sl::UdpSocket sock = bind_loopback();
  const std::uint16_t port = sock.local.port;
  sl::udp_close(sock);
  return port;
}

std::string loopback_url(std::uint16_t port) {
  return "udp://127.0.0.1:" + std::to_string(port);
}

FwChild::FwChild(FwChild&& other) noexcept
    : pid(other.pid), stderr_path(std::move(other.stderr_path)) {
  other.pid = -1;
  other.stderr_path.clear();
}

FwChild::~FwChild() {
  if (pid > 0) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  if (!stderr_path.empty()) {
    unlink(stderr_path.c_str());
  }
}

FwChild spawn_fw(const std::vector<std::string>& args) {
  FwChild child;
  char path[] = "/tmp/haptos-fw-test-XXXXXX";
  const int fd = mkstemp(path);
  child.stderr_path = path;
  std::vector<std::string> all = {HAPTOS_FW_PATH};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  if (posix_spawn(&child.pid, HAPTOS_FW_PATH, &actions, nullptr, argv.data(), environ) != 0) {
    child.pid = -1;
  }
  posix_spawn_file_actions_destroy(&actions);
  close(fd);
  return child;
}

int wait_fw(FwChild& child, int timeout_ms) {
  constexpr int kPoll_ms = 5;
  for (int waited = 0; waited < timeout_ms; waited += kPoll_ms) {
    int status = 0;
    if (waitpid(child.pid, &status, WNOHANG) == child.pid) {
      child.pid = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    const timespec pause{0, kPoll_ms * 1'000'000L};
    nanosleep(&pause, nullptr);
  }
  kill(child.pid, SIGKILL);
  waitpid(child.pid, nullptr, 0);
  child.pid = -1;
  return -1;
}

std::string read_stderr(const FwChild& child) {
  std::ifstream in(child.stderr_path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool recv_frame(sl::UdpSocket& sock, std::uint64_t timeout_ns, wire::AnyFrame& out) {
  const sl::FrameRecv r = sl::recv_any_frame(sock, timeout_ns, out);
  return r.io == sl::UdpResult::kOk && r.decode == wire::DecodeReason::kOk;
}

}  // namespace haptos::boards::linux_platform::testing
