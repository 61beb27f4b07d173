// Parsing speed of the score language in bytes of score text per second. The input is every
// file of examples/ repeated to about 4 MB (figures and objects renamed apart per file and
// copy): comments, all instruction kinds, placement modifiers, concurrencies, progression and
// contacts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "notation/lexer.hpp"
#include "notation/parser.hpp"
#include "notation/score.hpp"

namespace {

const std::string& score_text() {
  static const std::string text = [] {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(fs::path(LABANSIM_SOURCE_DIR) / "examples")) {
      if (e.path().extension() == ".score") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    // Each file without its settings (a score gives each once: the copy's header does), its
    // figures and objects renamed apart by file and copy, so that the whole reads as one
    // valid score.
    const std::regex settings(R"((^|\n)(convention|frame rate|seconds per time unit)[^\n]*)");
    const std::regex figure(R"(\b(figure|person) ([A-Za-z_0-9]+))");
    const std::regex object(R"re(\bobject "([^"]*)")re");
    std::vector<std::string> bodies;
    for (const auto& f : files) {
      std::ifstream in(f);
      std::ostringstream ss;
      ss << in.rdbuf();
      bodies.push_back(std::regex_replace(ss.str(), settings, "$1"));
    }
    std::string out = "seconds per time unit 1\nconvention cube\n";
    for (int k = 0; out.size() < 4'000'000; ++k) {
      for (std::size_t i = 0; i < bodies.size(); ++i) {
        const std::string tag = "_" + std::to_string(i) + "_" + std::to_string(k);
        const std::string renamed = std::regex_replace(bodies[i], figure, "$1 $2" + tag);
        std::string text = std::regex_replace(renamed, object, "object \"$1" + tag + "\"");
        // The floor is the room's own, never declared.
        const std::string floor = "object \"the floor" + tag + "\"";
        for (auto at = text.find(floor); at != std::string::npos; at = text.find(floor, at))
          text.replace(at, floor.size(), "object \"the floor\"");
        out += text;
        out += '\n';
      }
    }
    return out;
  }();
  return text;
}

void BM_Lex(benchmark::State& state) {
  const auto& text = score_text();
  for (auto _ : state) {
    labansim::Diagnostics diags;
    auto tokens = labansim::notation::lex(text, "bench.score", diags);
    benchmark::DoNotOptimize(tokens.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

void BM_Parse(benchmark::State& state) {
  const auto& text = score_text();
  for (auto _ : state) {
    auto program = labansim::notation::parse(text, "bench.score");
    if (!program) state.SkipWithError("the benchmark score does not parse");
    benchmark::DoNotOptimize(program);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

// What `labansim check` does: parse with a source map, then validate.
void BM_ReadScore(benchmark::State& state) {
  const auto& text = score_text();
  for (auto _ : state) {
    auto program = labansim::notation::read_score(text, "bench.score");
    if (!program) {
      state.SkipWithError(("the benchmark score is not valid: " +
                           program.error().render(text).substr(0, 300)).c_str());
      return;
    }
    benchmark::DoNotOptimize(program);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}

}  // namespace

BENCHMARK(BM_Lex)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadScore)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
