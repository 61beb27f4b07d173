// Issue #18: the glTF export. Every example is run with `labansim run --gltf`; the Khronos glTF
// validator must report no error and no warning on each file, and three.js's GLTFLoader must
// give back every joint of every figure at every frame within 0.1 mm of the frames file
// (gltf_check.mjs). Node, the validator and three.js are part of the test set-up
// (scripts/setup.sh --test): their absence fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "exporters/gltf.hpp"
#include "exporters/gltf_buffer.hpp"
#include "viewer_support.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;

/// Every example score, as compare_examples.sh runs them.
std::vector<fs::path> example_scores() {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(LABANSIM_SOURCE_DIR) / "examples";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".score") out.push_back(e.path());
  for (const auto& e : fs::directory_iterator(dir / "led"))
    if (e.path().extension() == ".lbn") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("labansim_gltf_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(GltfExport, ValidatorAndGltfLoaderAcceptEveryExample) {
  ASSERT_EQ(run_command("node --version >/dev/null 2>&1").status, 0)
      << "node is not on PATH; run scripts/setup.sh --test";
  const fs::path modules = viewer_node_modules("gltf-validator/package.json");
  ASSERT_FALSE(modules.empty()) << "gltf-validator and three.js are not installed in "
                                << LABANSIM_VIEWER_NODE_DIR << "; run scripts/setup.sh --test";
  const fs::path dir = fresh("examples");
  std::string pairs;
  std::size_t files = 0;
  for (const fs::path& score : example_scores()) {
    const std::string stem = score.stem().string();
    // The walk also as text (.gltf, the buffer as a data URI): both containers are checked.
    for (const char* ext : stem == "walk" ? std::vector{".glb", ".gltf"} : std::vector{".glb"}) {
      const fs::path out = dir / (stem + ext);
      const fs::path frames = dir / (stem + ".frames.jsonl");
      const CommandRun r = run_command(std::string(LABANSIM_BINARY) + " run " + quoted(score) +
                                       " --out " + quoted(dir / stem) + " --frames " +
                                       quoted(frames) + " --gltf " + quoted(out) +
                                       " --progress never 2>&1");
      ASSERT_EQ(r.status, 0) << score << ": " << r.output;
      pairs += " " + quoted(out) + " " + quoted(frames);
      ++files;
    }
  }
  const fs::path script = fs::path(LABANSIM_VIEWER_TEST_DIR) / "gltf_check.mjs";
  const CommandRun r =
      run_command("node " + quoted(script) + " " + quoted(modules) + " 0.0001" + pairs + " 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line;
  std::size_t checked = 0;
  double worst = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("{\"file\"", 0) != 0) continue;
    const auto j = nlohmann::json::parse(line);
    ++checked;
    EXPECT_EQ(j.at("errors").get<int>(), 0) << line;
    EXPECT_EQ(j.at("warnings").get<int>(), 0) << line;
    ASSERT_TRUE(j.contains("max_error_m")) << line;
    EXPECT_GE(j.at("joints").get<int>(), 24) << line;
    EXPECT_LT(j.at("max_error_m").get<double>(), 1e-4) << line;
    worst = std::max(worst, j.at("max_error_m").get<double>());
  }
  EXPECT_EQ(checked, files) << r.output;
  std::cout << "glTF: " << checked << " files valid, GLTFLoader read-back max error " << worst
            << " m\n";
}

TEST(GltfExport, TwoFiguresAreTwoTreesUnderTheScene) {
  const fs::path dir = fresh("two");
  const fs::path out = dir / "two.gltf";
  const fs::path score = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "contact_barre.score";
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " + quoted(score) + " --out " +
                        quoted(dir) + " --gltf " + quoted(out) + " --progress never 2>&1")
                .status,
            0);
  std::ifstream in(out);
  const auto doc = nlohmann::json::parse(in);
  const auto& scene = doc.at("scenes").at(0).at("nodes");
  ASSERT_EQ(scene.size(), 2u);
  for (const auto& index : scene) {
    const auto& top = doc.at("nodes").at(index.get<std::size_t>());
    EXPECT_EQ(top.at("extras").at("figure"), top.at("name"));
    const auto& root = doc.at("nodes").at(top.at("children").at(0).get<std::size_t>());
    EXPECT_EQ(root.at("name"), "center_hip");
    // Y up: the hip is about 0.9 m above the floor.
    EXPECT_NEAR(root.at("translation").at(1).get<double>(), 0.93, 0.1);
  }
  EXPECT_EQ(doc.at("nodes").size(), 2u * 29u);  // the top node and the BVH's 28 per figure
}

TEST(GltfExport, BadPathFailsAndWritesNoOutput) {
  const fs::path dir = fresh("bad");
  const fs::path score = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score";
  const CommandRun r = run_command(std::string(LABANSIM_BINARY) + " run " + quoted(score) +
                                   " --out " + quoted(dir / "out") + " --gltf " +
                                   quoted(dir / "missing" / "walk.glb") + " --progress never 2>&1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("walk.glb"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "walk.frames.jsonl"));
}

TEST(GltfBuffer, Base64AndGlbLayout) {
  EXPECT_EQ(exporters::base64_data_uri("Man"), "data:application/octet-stream;base64,TWFu");
  EXPECT_EQ(exporters::base64_data_uri("Ma"), "data:application/octet-stream;base64,TWE=");
  EXPECT_EQ(exporters::base64_data_uri("M"), "data:application/octet-stream;base64,TQ==");
  std::ostringstream glb;
  exporters::write_glb(glb, "{}", std::string("\1\2\3\4", 4));
  const std::string b = glb.str();
  ASSERT_EQ(b.size(), 12u + 8u + 4u + 8u + 4u);  // JSON padded to 4 bytes with spaces
  EXPECT_EQ(b.substr(0, 4), "glTF");
  EXPECT_EQ(static_cast<unsigned char>(b[8]), b.size());
  EXPECT_EQ(b.substr(20, 4), "{}  ");
  EXPECT_EQ(b.substr(24, 8), std::string("\4\0\0\0BIN\0", 8));
}

}  // namespace
}  // namespace labansim::test
