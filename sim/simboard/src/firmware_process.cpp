#include "firmware_process.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace haptos::simboard {
namespace {

constexpr int kSignalExitBase = 128;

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
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) {
    throw std::runtime_error(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  }
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const int err = errno;
    ::close(fd);
    throw std::runtime_error(std::string("cannot bind a UDP port on 127.0.0.1: ") +
                             std::strerror(err));
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

}  // namespace haptos::simboard
