// Issue #4: the BVH file read back by a real tool. Writes the BVH and the frames file of a
// non-trivial motion, runs Node on bvh_readback.mjs (three.js's BVHLoader and AnimationMixer)
// and asserts that every body joint of every frame comes back within 0.1 mm. Node and three.js
// are part of the test set-up (scripts/setup.sh --test): their absence fails the test.
#include <sys/wait.h>

#include <gtest/gtest.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exporters/bvh.hpp"
#include "exporters/frames.hpp"
#include "motion.hpp"
#include "../command_support.hpp"
#include "node_support.hpp"

namespace labansim::exporters {
namespace {

namespace fs = std::filesystem;

using labansim::test::CommandRun;
using node_test::node_dirs;
using labansim::test::quoted;
using labansim::test::run_command;

TEST(BvhReadBack, ThreeJsBvhLoaderReproducesEveryJointOfEveryFrame) {
  const fs::path script = fs::path(LABANSIM_EXPORTERS_TEST_DIR) / "bvh_readback.mjs";
  ASSERT_EQ(run_command("node --version >/dev/null 2>&1").status, 0)
      << "node is not on PATH; the BVH read-back test needs it: run scripts/setup.sh --test";
  fs::path modules;
  std::string looked;
  for (const fs::path& dir : node_dirs()) {
    if (fs::exists(dir / "node_modules" / "three" / "examples" / "jsm" / "loaders" /
                   "BVHLoader.js")) {
      modules = dir / "node_modules";
      break;
    }
    looked += " " + (dir / "node_modules").string();
  }
  ASSERT_FALSE(modules.empty()) << "three.js is not installed in any of" << looked
                                << "; run LABANSIM_BUILD_DIR="
                                << fs::path(LABANSIM_NODE_DIR).parent_path().string()
                                << " scripts/setup.sh --test";

  const auto motion = testing::sample_motion(13);
  const fs::path dir = fs::path(::testing::TempDir()) / "labansim_bvh_readback";
  fs::create_directories(dir);
  const fs::path bvh = dir / "motion.bvh";
  const fs::path jsonl = dir / "motion.frames.jsonl";
  ASSERT_TRUE(write_bvh_file(bvh, testing::rest_pose(), motion.poses, testing::kRate));
  ASSERT_TRUE(write_frames_file(jsonl, motion.frames));

  const CommandRun r = run_command("node " + quoted(script) + " " + quoted(modules) + " " + quoted(bvh) +
                           " " + quoted(jsonl) + " dancer 0.0001 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto line = r.output.rfind("{\"frames\"");
  ASSERT_NE(line, std::string::npos) << r.output;
  const auto result = nlohmann::json::parse(r.output.substr(line));
  EXPECT_EQ(result.at("frames").get<int>(), 13);
  EXPECT_EQ(result.at("joints").get<int>(), body::kBodyJointCount);
  const double max_error = result.at("max_error_m").get<double>();
  EXPECT_LT(max_error, 1e-4) << r.output;
  RecordProperty("max_error_m", std::to_string(max_error));
  std::cout << "BVH read-back by three.js: max error " << max_error << " m over "
            << result.at("frames").get<int>() << " frames (" << result.at("worst").dump() << ")\n";
}

}  // namespace
}  // namespace labansim::exporters
