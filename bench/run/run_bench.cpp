// Whole runs of `labansim run` as a user runs them (issue #22): each iteration starts the
// labansim binary as a child process on a score and waits for it; the benchmark's time is the
// child's wall time (manual time), and its counters are the child's CPU time, its peak
// resident memory (wait4's ru_maxrss), the frames it wrote and the bytes of its outputs.
// Scores: the paper's walk and the hand clap of examples/, and walks of any length and any
// number of figures written by bench/run/make_walk.sh.
//
//   build/run_bench [--benchmark_filter=...] [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct ChildRun {
  double wall = 0;       // seconds
  double cpu = 0;        // user + system seconds
  double peak_mib = 0;   // ru_maxrss
  int status = 0;
};

ChildRun run_child(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start " + args[0]);
  posix_spawn_file_actions_destroy(&actions);
  ChildRun r;
  rusage usage{};
  if (wait4(pid, &r.status, 0, &usage) != pid) throw std::runtime_error("wait4 failed");
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
  r.cpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  return r;
}

fs::path work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("labansim-run-bench-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

/// A walk of `steps` steps for each of `figures` figures (bench/run/make_walk.sh), written once.
fs::path walk_score(int steps, int figures) {
  const fs::path score =
      work_dir() / ("walk_" + std::to_string(steps) + "x" + std::to_string(figures) + ".score");
  if (!fs::exists(score)) {
    const std::string command = std::string("bash '") + LABANSIM_SOURCE_DIR +
                                "/bench/run/make_walk.sh' " + std::to_string(steps) + " " +
                                std::to_string(figures) + " > '" + score.string() + "'";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("make_walk.sh failed");
  }
  return score;
}

fs::path example(const std::string& name) {
  return fs::path(LABANSIM_SOURCE_DIR) / "examples" / (name + ".score");
}

/// The frame count the run printed ("..., N frames, ..."), from its log.
double frames_of(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find(" frames, ") != std::string::npos) last = line;
  }
  const auto at = last.find(" frames, ");
  if (at == std::string::npos) return 0;
  const auto from = last.rfind(' ', at - 1);
  return std::stod(last.substr(from + 1, at - from - 1));
}

double bytes_in(const fs::path& dir) {
  double total = 0;
  for (const auto& e : fs::directory_iterator(dir)) total += static_cast<double>(e.file_size());
  return total;
}

/// Whether the binary has an option (its `run --help` names it).
bool has_option(const std::string& option) {
  const fs::path help = work_dir() / "run-help.txt";
  const std::string command =
      std::string("'") + LABANSIM_BINARY + "' run --help > '" + help.string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) return false;
  std::ifstream in(help);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str().find(option) != std::string::npos;
}

enum class Extra { none, trace, record };

void run_score(benchmark::State& state, const fs::path& score, int threads, Extra extra) {
  if (extra == Extra::record && !has_option("--record")) {
    state.SkipWithError("this labansim has no --record option");
    return;
  }
  const fs::path out = work_dir() / "out";
  const fs::path log = work_dir() / "run.log";
  std::vector<std::string> args = {LABANSIM_BINARY, "run", score.string(),
                                   "--out", out.string(), "--progress", "never",
                                   "--threads", std::to_string(threads)};
  if (extra == Extra::trace) args.insert(args.end(), {"--trace", (out / "run.trace.json").string()});
  if (extra == Extra::record) args.insert(args.end(), {"--record", (out / "run.lsr").string()});
  ChildRun sum;
  double peak = 0, frames = 0, bytes = 0;
  for (auto _ : state) {
    fs::remove_all(out);
    const ChildRun r = run_child(args, log);
    if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
      state.SkipWithError("labansim run failed (see its log)");
      return;
    }
    state.SetIterationTime(r.wall);
    sum.cpu += r.cpu;
    peak = std::max(peak, r.peak_mib);
    frames = frames_of(log);
    bytes = bytes_in(out);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["cpu_s"] = sum.cpu / n;
  state.counters["peak_MiB"] = peak;
  state.counters["frames"] = frames;
  state.counters["output_MB"] = bytes / 1e6;
  state.counters["frames_per_s"] = benchmark::Counter(frames * n, benchmark::Counter::kIsRate);
}

void BM_RunWalk(benchmark::State& state) {
  run_score(state, example("walk"), 1, static_cast<Extra>(state.range(0)));
}
void BM_RunHandClap(benchmark::State& state) {
  run_score(state, example("hand_clap"), 1, static_cast<Extra>(state.range(0)));
}
/// range(0) steps, range(1) figures, range(2) threads, range(3) the extra output.
void BM_RunWalks(benchmark::State& state) {
  run_score(state, walk_score(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))),
            static_cast<int>(state.range(2)), static_cast<Extra>(state.range(3)));
}

/// The scaling table of docs/performance.md (bench/run/scaling.sh): range(0) steps,
/// range(1) figures, range(2) threads; default outputs.
void BM_Scaling(benchmark::State& state) {
  run_score(state, walk_score(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))),
            static_cast<int>(state.range(2)), Extra::none);
  state.counters["steps"] = static_cast<double>(state.range(0));
  state.counters["figures"] = static_cast<double>(state.range(1));
  state.counters["threads"] = static_cast<double>(state.range(2));
}

void scaling(benchmark::internal::Benchmark* b) {
  for (int steps : {2, 8, 32, 128, 512}) b->Args({steps, 1, 1});
  for (int figures : {2, 4, 8}) {
    for (int threads : {1, 2}) b->Args({8, figures, threads});
  }
}

/// `labansim check` on a walk of about 4 MB (8,400 steps), as a whole process: bytes of score
/// per second of wall time.
void BM_CheckLargeScore(benchmark::State& state) {
  const fs::path score = walk_score(8400, 1);
  const fs::path log = work_dir() / "check.log";
  const std::vector<std::string> args = {LABANSIM_BINARY, "check", score.string()};
  double cpu = 0;
  for (auto _ : state) {
    const ChildRun r = run_child(args, log);
    if (!WIFEXITED(r.status) || WEXITSTATUS(r.status) != 0) {
      state.SkipWithError("labansim check failed (see its log)");
      return;
    }
    state.SetIterationTime(r.wall);
    cpu += r.cpu;
  }
  const double bytes = static_cast<double>(fs::file_size(score));
  state.counters["cpu_s"] = cpu / static_cast<double>(state.iterations());
  state.counters["MB_per_s"] =
      benchmark::Counter(bytes / 1e6 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void extras(benchmark::internal::Benchmark* b) {
  for (int e = 0; e <= 2; ++e) b->Arg(e);
}

}  // namespace

// Extra: 0 default outputs, 1 with --trace, 2 with --record.
BENCHMARK(BM_RunWalk)->Apply(extras)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunHandClap)->Apply(extras)->UseManualTime()->Unit(benchmark::kMillisecond);
// The LINTEL-length walk (12 steps, 301 frames at 25 fps), the 128-step walk, 8 figures.
BENCHMARK(BM_RunWalks)
    ->ArgNames({"steps", "figures", "threads", "extra"})
    ->Args({12, 1, 1, 0})
    ->Args({128, 1, 1, 0})
    ->Args({128, 1, 1, 1})
    ->Args({128, 1, 1, 2})
    ->Args({8, 2, 1, 0})
    ->Args({8, 2, 2, 0})
    ->Args({8, 8, 1, 0})
    ->Args({8, 8, 2, 0})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_CheckLargeScore)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Scaling)
    ->ArgNames({"steps", "figures", "threads"})
    ->Apply(scaling)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
