// Issue 17, "a 14-score x 7-policy study finishes in under a minute on this machine": the wall
// time of `labansim study` over the first 14 scores of examples/conflicts/ (name order) under
// every policy (`random` with one seed), with --jobs 1 and 2 (docs/performance.md "A study").
//   build/study_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

void Study14x7(benchmark::State& state) {
  std::vector<std::string> scores;
  for (const auto& e : fs::directory_iterator(fs::path(LABANSIM_SOURCE_DIR) / "examples" / "conflicts"))
    if (e.path().extension() == ".score") scores.push_back(e.path().string());
  std::sort(scores.begin(), scores.end());
  scores.resize(std::min<std::size_t>(scores.size(), 14));
  const fs::path out = fs::temp_directory_path() / "labansim_study_bench";
  std::string cmd = std::string(LABANSIM_BINARY) + " study";
  for (const auto& s : scores) cmd += " " + s;
  cmd += " --jobs " + std::to_string(state.range(0)) + " --progress never --out " + out.string() +
         " >/dev/null 2>&1";
  int failed = 0;
  for (auto _ : state) {
    fs::remove_all(out);
    failed += std::system(cmd.c_str()) != 0;
  }
  fs::remove_all(out);
  state.counters["scores"] = static_cast<double>(scores.size());
  state.counters["failed"] = failed;
}
BENCHMARK(Study14x7)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
