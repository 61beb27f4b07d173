#pragma once
// What the tests that run an outside program share (Node, Chromium, Blender, the validator):
// running a command and reading its output, and quoting a path for the shell.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace labansim::test {

struct CommandRun {
  /// The exit code; -1 when the command could not run or was killed.
  int status = -1;
  /// Its standard output (and standard error, when the command redirects it there).
  std::string output;
};

inline CommandRun run_command(const std::string& command) {
  CommandRun r;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace labansim::test
