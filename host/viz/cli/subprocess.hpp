// A child program fed through its standard input (ffmpeg for videos, gnuplot for plots), started
// with fork/exec so that no shell sees the paths.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace haptos::viz::cli {

// The program's path found on PATH, or "" when it is not there.
std::string find_on_path(const std::string& program);

class PipeToProgram {
 public:
  // Starts argv[0] (looked up on PATH) with its stdin on a pipe and stdout discarded; stderr is
  // inherited so its own error messages reach the user. Throws VizError when it cannot start.
  explicit PipeToProgram(const std::vector<std::string>& argv);
  ~PipeToProgram();  // kills and reaps a child still running (on an error path)
  PipeToProgram(const PipeToProgram&) = delete;
  PipeToProgram& operator=(const PipeToProgram&) = delete;

  // Throws VizError when the program stopped reading (it failed).
  void write(const std::uint8_t* data, std::size_t n_B);
  void write(const std::string& text);
  // Closes its stdin and waits; true when it exited with status 0.
  bool finish();

 private:
  std::string program_;
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace haptos::viz::cli
