// What the record costs and what it buys (docs/performance.md "The record"): the paper's walk
// simulated without a record, with its record streamed to a file, replayed from that record,
// and its trace written from the record. Inputs are read once, outside the timed loops.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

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
  for (auto _ : state) {
    std::ostringstream out;
    std::unique_ptr<actors::RecordWriter> writer;
    if (record) writer = app::attach_record(out, header, p.options);
    auto r = network::simulate(p.program, p.dir, p.options, p.make_engine, p.policy);
    benchmark::DoNotOptimize(r.value().cycles);
    bytes = out.str().size();
    if (record) std::ofstream(kRecord, std::ios::binary) << out.str();
  }
  state.counters["record_bytes"] = static_cast<double>(bytes);
}

void BM_WalkUnrecorded(benchmark::State& state) { simulate(state, false); }
void BM_WalkRecorded(benchmark::State& state) { simulate(state, true); }
BENCHMARK(BM_WalkUnrecorded)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WalkRecorded)->Unit(benchmark::kMillisecond);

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

}  // namespace
}  // namespace labansim

BENCHMARK_MAIN();
