#include "firmware_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

#include "haptos/boards/sim_link/udp.hpp"

namespace haptos::simboard {
namespace {

constexpr int kSignalExitBase = 128;
constexpr std::uint32_t kLoopbackIpv4 = 0x7F000001U;  // 127.0.0.1, host order

int decode_status(int raw) {
  if (WIFEXITED(raw)) {
    return WEXITSTATUS(raw);
  }
  if (WIFSIGNALED(raw)) {
    return kSignalExitBase + WTERMSIG(raw);
  }
  return -1;
}

}  // namespace

FirmwareProcess::FirmwareProcess(const std::string& path, const std::vector<std::string>& args) {
  if (::access(path.c_str(), X_OK) != 0) {
    throw std::runtime_error("firmware '" + path + "' is not an executable (--firmware PATH)");
  }
  std::vector<std::string> argv_strings;
  argv_strings.push_back(path);
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&pid_, path.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) {
    throw std::runtime_error("cannot start firmware '" + path + "': " + std::strerror(rc));
  }
}

FirmwareProcess::~FirmwareProcess() {
  if (pid_ > 0 && !exited_) {
    ::kill(pid_, SIGKILL);
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
  }
}

bool FirmwareProcess::running() {
  if (exited_) {
    return false;
  }
  int raw = 0;
  const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
  if (r == pid_) {
    exited_ = true;
    status_ = decode_status(raw);
    return false;
  }
  return true;
}

void FirmwareProcess::interrupt() {
  if (running()) {
    ::kill(pid_, SIGINT);
  }
}

int FirmwareProcess::kill_and_wait() {
  if (running()) {
    ::kill(pid_, SIGKILL);
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
    exited_ = true;
    status_ = decode_status(raw);
  }
  return status_;
}

std::uint16_t pick_free_udp_port() {
  // Bind an ephemeral loopback port, note it, let it go: haptos-fw binds it for its control input.
  boards::sim_link::UdpAddress local{};
  local.ipv4 = kLoopbackIpv4;
  boards::sim_link::UdpSocket sock{};
  if (boards::sim_link::udp_bind(sock, local) != boards::sim_link::UdpResult::kOk) {
    throw std::runtime_error(std::string("cannot bind a UDP port on 127.0.0.1: ") +
                             sock.error.c_str());
  }
  const std::uint16_t port = sock.local.port;
  boards::sim_link::udp_close(sock);
  return port;
}

}  // namespace haptos::simboard
