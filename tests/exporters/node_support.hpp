#pragma once
// What the read-back tests that run Node share (bvh_readback_test, trace_engine_test): running a
// command, quoting a path, and where scripts/setup.sh --test put the npm modules.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace labansim::node_test {

struct CommandRun {
  int status = -1;
  std::string output;
};

inline CommandRun run(const std::string& command) {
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

/// Where scripts/setup.sh --test put the npm modules: $LABANSIM_NODE_DIR if set, else this build
/// tree's node/, else the default build tree's (sanitize.sh's build-asan shares build/'s).
inline std::vector<std::filesystem::path> node_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("LABANSIM_NODE_DIR")) dirs.emplace_back(env);
  dirs.emplace_back(LABANSIM_NODE_DIR);
  dirs.emplace_back(std::filesystem::path(LABANSIM_SOURCE_DIR) / "build" / "node");
  return dirs;
}

}  // namespace labansim::node_test
