#include "subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "haptos/viz/error.hpp"

namespace haptos::viz::cli {
namespace {
constexpr int kExecFailed = 127;  // the shell's status for "command not found"
}

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return "";
  const std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, colon - start);
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) {
      return candidate.string();
    }
    start = colon + 1;
  }
  return "";
}

PipeToProgram::PipeToProgram(const std::vector<std::string>& argv) : program_(argv.at(0)) {
  const std::string exe = find_on_path(program_);
  if (exe.empty()) throw VizError(program_ + " is not on PATH");
  int fds[2];
  if (::pipe(fds) != 0) throw VizError(std::string("pipe: ") + std::strerror(errno));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw VizError(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::dup2(fds[0], STDIN_FILENO);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(exe.c_str(), args.data());
    ::_exit(kExecFailed);
  }
  ::close(fds[0]);
  fd_ = fds[1];
  // A child that dies must show up as a failed write, not kill this process.
  ::signal(SIGPIPE, SIG_IGN);
}

PipeToProgram::~PipeToProgram() {
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void PipeToProgram::write(const std::uint8_t* data, std::size_t n_B) {
  std::size_t done = 0;
  while (done < n_B) {
    const ssize_t n = ::write(fd_, data + done, n_B - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw VizError(program_ + " stopped reading its input (it failed; see above)");
    done += static_cast<std::size_t>(n);
  }
}

void PipeToProgram::write(const std::string& text) {
  write(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

bool PipeToProgram::finish() {
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  const pid_t pid = pid_;
  pid_ = -1;
  if (::waitpid(pid, &status, 0) != pid) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace haptos::viz::cli
