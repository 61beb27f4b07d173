#pragma once
// What the read-back tests that run Node share (bvh_readback_test, trace_engine_test) besides
// ../command_support.hpp: where scripts/setup.sh --test put the npm modules.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace labansim::node_test {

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
