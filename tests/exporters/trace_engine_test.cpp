// The walk's trace read by Chrome DevTools' own trace engine (npm @paulirish/trace_engine, run
// by Node on trace_engine.mjs): it binds a flow point only to a slice with the same ts, pid,
// tid and category, and it must build every flow of the trace. Node and the engine are part of
// the test set-up (scripts/setup.sh --test): their absence fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../command_support.hpp"
#include "node_support.hpp"

namespace labansim::exporters {
namespace {

namespace fs = std::filesystem;
using labansim::test::quoted;
using labansim::test::run_command;

TEST(TraceEngine, DevToolsBuildsEveryFlowOfTheWalksTrace) {
  fs::path modules;
  for (const fs::path& dir : node_test::node_dirs()) {
    if (fs::exists(dir / "node_modules" / "@paulirish" / "trace_engine" / "analyze-trace.mjs")) {
      modules = dir / "node_modules";
      break;
    }
  }
  ASSERT_FALSE(modules.empty()) << "@paulirish/trace_engine is not installed; run "
                                   "scripts/setup.sh --test";
  const fs::path dir = fs::path(::testing::TempDir()) / "labansim_trace_engine";
  fs::create_directories(dir);
  const fs::path trace = dir / "walk.trace.json";
  ASSERT_EQ(run_command(std::string(LABANSIM_BINARY) + " run " + LABANSIM_SOURCE_DIR +
                "/examples/walk.score --progress never --out " + quoted(dir) + " --trace " +
                quoted(trace) + " 2>&1")
                .status,
            0);
  // The flows the trace holds, by its own account.
  std::ifstream in(trace);
  std::stringstream text;
  text << in.rdbuf();
  const auto json = nlohmann::json::parse(text.str());
  std::size_t starts = 0;
  for (const auto& e : json["traceEvents"]) starts += e["ph"] == "s";
  ASSERT_GT(starts, 20000u);
  const auto r = run_command("node " + quoted(fs::path(LABANSIM_EXPORTERS_TEST_DIR) / "trace_engine.mjs") +
                     " " + quoted(modules) + " " + quoted(trace) + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto line = r.output.rfind("{\"flows\"");
  ASSERT_NE(line, std::string::npos) << r.output;
  const auto result = nlohmann::json::parse(r.output.substr(line));
  EXPECT_EQ(result.at("flows").get<std::size_t>(), starts);
  EXPECT_EQ(result.at("bound").get<std::size_t>(), starts);
  std::cout << "DevTools' trace engine: " << result.at("flows") << " flows of " << starts << "\n";
}

}  // namespace
}  // namespace labansim::exporters
