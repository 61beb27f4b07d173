// Issue 23, "a long score runs in bounded memory": the peak resident memory of `labansim run`
// (a child process; wait4's rusage, ru_maxrss) on a walk of N steps by F figures, and the
// ratio of a long walk's peak to a short one's. The goal: a 512-step walk of 16 figures within
// 1.3 times the peak of a 64-step walk of 16 figures (docs/performance.md "Memory of long
// runs"). The runs raise the budget's limits (they measure memory, not the budget) and run
// under an address-space cap (LABANSIM_BENCH_MEMORY_CAP_MB, default 8192), so that a run whose
// memory grows with its length ends with exit 3 instead of taking the machine; that shows as
// the counter `failed` = 1.
//   build/run_memory_bench --benchmark_filter='Walk/64/16|Walk/512/16'
//   build/run_memory_bench --benchmark_filter='Walk/(4|32)/2'     (a quicker look at the trend)
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>

namespace {

namespace fs = std::filesystem;

/// A walk of `steps` steps (the §2.4 step, alternating feet, one time unit each) by `figures`
/// figures side by side.
std::string walk(int steps, int figures) {
  std::string out = "seconds per time unit 1\nconvention cube\n";
  for (int f = 0; f < figures; ++f) {
    out += "figure w" + std::to_string(f) + " {\n  progression {\n";
    for (int s = 0; s < steps; ++s) {
      const std::string side = s % 2 == 0 ? "left" : "right";
      out += "    agent " + side + " ankle start " + std::to_string(s) + " {\n" +
             "      direction 1 place middle forward proximal " + side + " hip movement\n" +
             "    }\n";
    }
    out += "  }\n}\n";
  }
  return out;
}

struct Peak {
  long rss_kb = 0;
  int exit_code = -1;
  double cpu_seconds = 0;
};

Peak run_child(const fs::path& score, const fs::path& out) {
  const char* cap_text = std::getenv("LABANSIM_BENCH_MEMORY_CAP_MB");
  const rlim_t cap = static_cast<rlim_t>(cap_text ? std::atol(cap_text) : 8192) << 20;
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit r{cap, cap};
    ::setrlimit(RLIMIT_AS, &r);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execl(LABANSIM_BINARY, LABANSIM_BINARY, "run", score.c_str(), "--out", out.c_str(),
            "--max-frames", "100000000", "--max-memory", "1P", "--max-output", "1P", "--progress",
            "never", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage ru{};
  ::wait4(pid, &status, 0, &ru);
  Peak p;
  p.rss_kb = ru.ru_maxrss;
  p.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  p.cpu_seconds = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return p;
}

std::map<std::pair<int, int>, long>& peaks() {
  static std::map<std::pair<int, int>, long> all;
  return all;
}

void Walk(benchmark::State& state) {
  const int steps = static_cast<int>(state.range(0));
  const int figures = static_cast<int>(state.range(1));
  const fs::path dir =
      fs::temp_directory_path() / ("labansim_memory_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path score =
      dir / ("walk_" + std::to_string(steps) + "_" + std::to_string(figures) + ".score");
  std::ofstream(score) << walk(steps, figures);
  Peak p;
  for (auto _ : state) p = run_child(score, dir / "out");
  fs::remove_all(dir);
  state.counters["peak_rss_mb"] = static_cast<double>(p.rss_kb) / 1024.0;
  state.counters["child_cpu_s"] = p.cpu_seconds;
  state.counters["failed"] = p.exit_code == 0 ? 0 : 1;
  peaks()[{steps, figures}] = p.rss_kb;
  // Against the walk of 1/8 the steps by as many figures, when it ran before this one.
  if (auto shorter = peaks().find({steps / 8, figures});
      shorter != peaks().end() && shorter->second > 0)
    state.counters["ratio_to_an_eighth"] =
        static_cast<double>(p.rss_kb) / static_cast<double>(shorter->second);
}
BENCHMARK(Walk)
    ->Args({4, 2})
    ->Args({32, 2})
    ->Args({64, 16})
    ->Args({512, 16})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
