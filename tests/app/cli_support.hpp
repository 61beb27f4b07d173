#pragma once
// What the command-line tests share: running the real binary as a user does, reading a file
// whole, and a fresh output folder per test.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace labansim::test {

/// Runs `labansim ARGS` with stdout and stderr discarded; its exit code (-1: killed).
inline int run_labansim(const std::string& args) {
  const std::string cmd = std::string(LABANSIM_BINARY) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The folders fresh_dir made, removed when the test program ends.
struct MadeFolders {
  std::vector<std::filesystem::path> folders;
  ~MadeFolders() {
    std::error_code ec;
    for (const auto& f : folders) std::filesystem::remove_all(f, ec);
  }
};

/// An empty temporary folder named after the test and this process (two suites run at once,
/// e.g. from two build folders, must not share one); removed when the test program ends.
inline std::filesystem::path fresh_dir(const std::string& name) {
  static MadeFolders made;
  const auto d = std::filesystem::temp_directory_path() /
                 ("labansim_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  made.folders.push_back(d);
  return d;
}

}  // namespace labansim::test
