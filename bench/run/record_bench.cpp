// What the record costs and what it buys (docs/performance.md "The record"): the paper's walk
// simulated without a record, with its record streamed to a file, replayed from that record,
// and its trace written from the record. Inputs are read once, outside the timed loops.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "actors/log.hpp"
#include "actors/record_file.hpp"
#include "actors/register_engine.hpp"
#include "app/record_input.hpp"
#include "app/record_output.hpp"
#include "app/trace_output.hpp"
#include "frontends/read_program.hpp"
#include "network/replay.hpp"
#include "network/simulation.hpp"

namespace labansim {
namespace {

const std::string kWalk = std::string(LABANSIM_SOURCE_DIR) + "/examples/walk.score";
const std::string kRecord = "/tmp/labansim_record_bench_walk.lsr";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

app::PreparedRun prepared() {
  app::RunOptions o;
  o.score = kWalk;
  return std::get<app::PreparedRun>(app::prepare_run(o));
}

void simulate(benchmark::State& state, bool record) {
  app::PreparedRun p = prepared();
  p.options.record = false;
  const auto header = app::record_header({kWalk, p.text}, p.program).value();
  std::size_t bytes = 0;
  std::string last;
  for (auto _ : state) {
    // The record streams into a file as `run --record` writes it.
    std::ofstream out;
    std::unique_ptr<actors::RecordWriter> writer;
    if (record) {
      out.open(kRecord, std::ios::binary | std::ios::trunc);
      writer = app::attach_record(out, header, p.options);
    }
    auto r = network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
    benchmark::DoNotOptimize(r.value().cycles);
    if (record) bytes = static_cast<std::size_t>(out.tellp());
  }
  state.counters["record_bytes"] = static_cast<double>(bytes);
}

void BM_WalkUnrecorded(benchmark::State& state) { simulate(state, false); }
void BM_WalkRecorded(benchmark::State& state) { simulate(state, true); }
BENCHMARK(BM_WalkRecorded)->Unit(benchmark::kMillisecond);  // first: it leaves kRecord
BENCHMARK(BM_WalkUnrecorded)->Unit(benchmark::kMillisecond);

// Runs after BM_WalkRecorded (registration order), which leaves the record in kRecord.
void BM_WalkReplay(benchmark::State& state) {
  const auto loaded = app::load_record(kRecord).value();
  app::PreparedRun p = prepared();
  for (auto _ : state) {
    auto n = network::build_networks(p.program, p.dir, p.options, p.make_engine, p.policy);
    auto r = network::replay(n.value(), loaded.scripts, p.options);
    if (r.divergence) state.SkipWithError("the replay diverged");
    benchmark::DoNotOptimize(r.run.cycles);
  }
}
BENCHMARK(BM_WalkReplay)->Unit(benchmark::kMillisecond);

void BM_WalkTraceFromRecord(benchmark::State& state) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    if (!app::write_trace_of_record(kRecord, out)) state.SkipWithError("no record");
    bytes = out.str().size();
  }
  state.counters["trace_bytes"] = static_cast<double>(bytes);
  state.counters["record_bytes"] = static_cast<double>(slurp(kRecord).size());
}
BENCHMARK(BM_WalkTraceFromRecord)->Unit(benchmark::kMillisecond);

// Logs (docs/cli.md "Logs"): the walk with the libraries' logs off (the default), at `info`
// (every debug and trace site checks its level and writes nothing) and at `trace` into a
// sink that drops the lines (the cost of formatting every message).
void walk_logged(benchmark::State& state, actors::log::Level level) {
  app::PreparedRun p = prepared();
  p.options.record = false;
  std::size_t lines = 0;
  static std::size_t* counter = nullptr;
  counter = &lines;
  actors::log::install(level, [](actors::log::Level, std::string_view) { ++*counter; });
  for (auto _ : state) {
    auto r = network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
    benchmark::DoNotOptimize(r.value().cycles);
  }
  actors::log::install(actors::log::Level::off, nullptr);
  state.counters["lines"] = static_cast<double>(lines) / static_cast<double>(state.iterations());
}
void BM_WalkLogsOff(benchmark::State& state) { walk_logged(state, actors::log::Level::off); }
void BM_WalkLogsInfo(benchmark::State& state) { walk_logged(state, actors::log::Level::info); }
void BM_WalkLogsTrace(benchmark::State& state) { walk_logged(state, actors::log::Level::trace); }
BENCHMARK(BM_WalkLogsOff)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkLogsInfo)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkLogsTrace)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace labansim

BENCHMARK_MAIN();
