// Issue #18: the walk's glTF and BVH imported in Blender (Debian's `blender`, headless), every
// joint of every frame within 0.1 mm of the frames file (blender_readback.py, which also works
// around Debian's Blender 3.4.1 BVH importer, docs/outputs.md). Skips, saying so, where Blender
// is not installed: scripts/setup.sh does not install it (hundreds of megabytes).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "viewer_support.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;

TEST(BlenderReadBack, GltfAndBvhOfTheWalk) {
  if (run_command("command -v blender >/dev/null 2>&1").status != 0)
    GTEST_SKIP() << "blender is not installed (apt-get install blender); the Blender read-back "
                    "of the glTF and the BVH is not checked";
  const fs::path dir = fs::path(::testing::TempDir()) / "labansim_blender";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path walk = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score";
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " + quoted(walk) + " --out " +
                        quoted(dir) + " --gltf " + quoted(dir / "walk.glb") +
                        " --progress never 2>&1")
                .status,
            0);
  const fs::path script = fs::path(LABANSIM_VIEWER_TEST_DIR) / "blender_readback.py";
  for (const auto& [kind, file] : {std::pair{"gltf", dir / "walk.glb"}, std::pair{"bvh", dir / "walk.bvh"}}) {
    const CommandRun r = run_command("blender -b --factory-startup --python " + quoted(script) +
                                     " -- " + kind + " " + quoted(file) + " " +
                                     quoted(dir / "walk.frames.jsonl") + " walker 0.0001 2>&1");
    EXPECT_EQ(r.status, 0) << kind << ": " << r.output;
    const auto line = r.output.rfind("{\"frames\"");
    ASSERT_NE(line, std::string::npos) << r.output;
    const auto result = nlohmann::json::parse(r.output.substr(line, r.output.find('\n', line) - line));
    EXPECT_EQ(result.at("joints").get<int>(), 24) << kind;
    EXPECT_LT(result.at("max_error_m").get<double>(), 1e-4) << kind << ": " << result.dump();
    std::cout << "Blender " << kind << ": " << result.dump() << "\n";
  }
}

}  // namespace
}  // namespace labansim::test
