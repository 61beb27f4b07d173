#pragma once
// `labansim run`'s steps, for the commands that run a score another way (replay, verify): the
// options, the run prepared from them (the score read, its engines and policy), and the run
// itself with the outputs it writes (docs/cli.md).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "actors/engine.hpp"
#include "app/budget.hpp"
#include "messages/program.hpp"
#include "monitor/priority.hpp"
#include "network/simulation.hpp"
#include "support/result.hpp"

namespace labansim::app {

/// The options of `labansim run` (docs/cli.md).
struct RunOptions {
  std::string score;
  /// The score's text (nullopt: read from `score`).
  std::optional<std::string> score_text;
  double rate = 0;  // 0: the score's
  std::string out = "out";
  std::string frames, bvh, report, trace, record;  // trace, record: only when given
  std::string gltf;                                // empty: none
  std::string metrics;                             // empty: none (docs/metrics.md)
  int threads = 1;
  std::string policy = "paper";
  std::uint64_t seed = 1;  // the `random` policy's (docs/priorities.md)
  std::string easing = "identity";
  std::string shape_paths = "linear";
  std::string progress = "auto";
  double bpm = 0;  // 0: LINTEL's (LED scores)
  Limits limits;
};

/// A run ready to simulate: the score's text and program, its engines, its policy, the
/// simulation's options and the score's folder (body files are found from it).
struct PreparedRun {
  /// The score's text: for the record's header; `run` releases it before the simulation
  /// (its hash stays, for replay's check).
  std::string text;
  std::uint64_t text_hash = 0;
  messages::Program program;
  std::function<std::shared_ptr<actors::InstructionEngine>()> make_engine;
  std::shared_ptr<const monitor::PriorityPolicy> policy;
  network::SimulationOptions options;
  std::string dir;
};
/// Reads the score (its warnings on stderr), refuses a score with no figure or over its budget
/// (app/budget.hpp) and prepares its run; else the exit code, the diagnostics printed (1: an
/// invalid score, a file over the input limit, a run over its budget; 2: unreadable).
std::variant<PreparedRun, int> prepare_run(const RunOptions& o);
/// How a run simulates: the result, or the diagnostics and (in `error_exit`, 2 unless set) the
/// exit code.
using Simulate = std::function<Result<network::SimulationResult>(PreparedRun&, int& error_exit)>;
/// network::simulate of the prepared run.
Result<network::SimulationResult> simulate(PreparedRun& p, int& error_exit);
/// `labansim run`: prepares, simulates with `simulate`, writes the outputs atomically; the
/// exit code.
int run(const RunOptions& o, const Simulate& simulate);

}  // namespace labansim::app
