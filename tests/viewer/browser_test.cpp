// Issue #18, "Tested as a person would use it": `labansim serve` on a free loopback port,
// Debian's chromium headless driven by puppeteer-core (browser_check.mjs) runs the walk in
// the viewer; the page's joint positions must equal the frames file of `labansim run` within
// 1e-6 m, the timeline must hold the run's messages, a score error must show at the line:col
// `labansim check` gives, the stage's screenshot must not be blank; the server must stop
// cleanly on SIGINT. The first frame's latency is printed, not asserted. Node, chromium and
// puppeteer-core are part of the test set-up (scripts/setup.sh --test): their absence fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "viewer_support.hpp"

namespace labansim::test {
namespace {

namespace fs = std::filesystem;

/// The line:col of the first error `labansim check` reports for `file`.
std::string first_error_at(const fs::path& file) {
  const CommandRun r = run_command(std::string(LABANSIM_BINARY) + " check " + quoted(file) + " 2>&1");
  std::smatch m;
  const std::regex at(":([0-9]+):([0-9]+): error:");
  return std::regex_search(r.output, m, at) ? m[1].str() + ":" + m[2].str() : "";
}

TEST(Viewer, BrowserRunsTheWalkAndShowsAnErrorAtItsPlace) {
  ASSERT_EQ(run_command("node --version >/dev/null 2>&1").status, 0)
      << "node is not on PATH; run scripts/setup.sh --test";
  ASSERT_EQ(run_command("command -v chromium >/dev/null 2>&1").status, 0)
      << "chromium is not installed; run scripts/setup.sh --test";
  const fs::path modules = viewer_node_modules("puppeteer-core/package.json");
  ASSERT_FALSE(modules.empty()) << "puppeteer-core is not installed in " << LABANSIM_VIEWER_NODE_DIR
                                << "; run scripts/setup.sh --test";
  ASSERT_TRUE(fs::exists(fs::path(LABANSIM_SOURCE_DIR) / "viewer" / "node_modules" / "three"))
      << "the viewer's three.js is not installed in viewer/node_modules; run scripts/setup.sh";

  const fs::path dir = fs::path(::testing::TempDir()) / "labansim_browser";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path walk = fs::path(LABANSIM_SOURCE_DIR) / "examples" / "walk.score";
  const fs::path frames = dir / "walk.frames.jsonl";
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " + quoted(walk) + " --out " +
                        quoted(dir) + " --frames " + quoted(frames) + " --progress never 2>&1")
                .status,
            0);
  // The error the page types: the first "place low forward" misspelt.
  std::ifstream in(walk);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("place low forward"), 17, "place lwo forward");
  const fs::path bad = dir / "walk.score";
  std::ofstream(bad) << text;
  const std::string error_at = first_error_at(bad);
  ASSERT_FALSE(error_at.empty());

  ServerProcess server({"--root", LABANSIM_SOURCE_DIR, "examples"}, dir / "serve.log");
  ASSERT_FALSE(server.url.empty()) << "labansim serve did not start: "
                                   << run_command("cat " + quoted(dir / "serve.log")).output;
  const fs::path screenshot = dir / "viewer.png";
  const fs::path script = fs::path(LABANSIM_VIEWER_TEST_DIR) / "browser_check.mjs";
  const CommandRun r = run_command("node " + quoted(script) + " " + quoted(modules) +
                                   " $(command -v chromium) " + server.url +
                                   " examples/walk.score " + quoted(frames) + " " +
                                   quoted(screenshot) + " " + error_at + " 1e-6 2>&1");
  EXPECT_EQ(r.status, 0) << r.output;
  const auto line = r.output.rfind("{\"checks\"");
  ASSERT_NE(line, std::string::npos) << r.output;
  const auto result = nlohmann::json::parse(r.output.substr(line));
  for (const auto& [name, check] : result.at("checks").items())
    EXPECT_TRUE(check.at("ok").get<bool>()) << name << ": " << check.dump();
  std::cout << "viewer: first frame of the walk " << result.at("first_frame_latency_ms").dump()
            << " ms after the request (the start message " << result.at("start_latency_ms").dump()
            << " ms); checks " << result.at("checks").dump() << "\n"
            << "screenshot: " << screenshot << "\n";
  // LABANSIM_VIEWER_SCREENSHOT=FILE keeps the whole page's screenshot (docs/viewer.md's).
  if (const char* keep = std::getenv("LABANSIM_VIEWER_SCREENSHOT")) {
    fs::copy_file(dir / "viewer.page.png", keep, fs::copy_options::overwrite_existing);
  }
  EXPECT_EQ(server.stop(), 0) << run_command("cat " + quoted(dir / "serve.log")).output;
}

}  // namespace
}  // namespace labansim::test
