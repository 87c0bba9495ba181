// Every test program gets a temporary directory of its own. CTest runs the TESTs of one program as
// separate processes, two at a time, and the presets' runs may overlap: a fixed name under /tmp
// (gtest's TempDir() is "/tmp/" unless TEST_TMPDIR is set) would be written by two tests at once.
// Before main() this makes /tmp/haptos-test-XXXXXX, points TEST_TMPDIR (gtest's TempDir()) and
// TMPDIR (std::filesystem::temp_directory_path(), and every child process) at it, and removes it
// when the program exits.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace {

std::string& private_dir() {
  static std::string dir;
  return dir;
}

void remove_private_dir() {
  std::error_code ignored;
  std::filesystem::remove_all(private_dir(), ignored);
}

const bool kPrivateTmpdir = [] {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base != nullptr && base[0] != '\0' ? base : "/tmp") +
                        "/haptos-test-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror(("haptos tests: mkdtemp " + pattern).c_str());
    std::exit(1);
  }
  private_dir() = pattern;
  ::setenv("TEST_TMPDIR", (pattern + "/").c_str(), 1);
  ::setenv("TMPDIR", pattern.c_str(), 1);
  std::atexit(remove_private_dir);
  return true;
}();

}  // namespace
