#pragma once
// A whole simulation (§2.3): one network of processors per figure of the score
// (network/figure_network.hpp), all under one clock (network/shared_clock.hpp), run until every
// processor of every figure is dormant. The clock's interval is the smallest of every figure's
// shortest delay and the time to the next output frame (§2.3, §4.1), so every instruction
// begins and ends exactly on a cycle and frames come at the fixed frame rate.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/engine.hpp"
#include "messages/program.hpp"
#include "monitor/priority.hpp"
#include "network/figure_network.hpp"
#include "network/frame_assembler.hpp"
#include "support/result.hpp"

namespace labansim::network {

struct SimulationOptions {
  /// OS threads for the figures' networks (at most one per figure; 1: all on the calling
  /// thread).
  int threads = 1;
  /// Output frames per second; nullopt: the score's (default 25).
  std::optional<messages::Rational> frame_rate;
  /// Keep the message record (for the trace and replays).
  bool record = true;
  /// Where each figure's record goes as the run makes it (score order), with `record`.
  std::vector<actors::RecordSink*> record_sinks;
  /// With `record`: each figure's result keeps its record too (FigureResult::record).
  bool keep_record = true;
  /// Upper bound on cycles (a guard against runaway scores), 0: none.
  std::uint64_t max_cycles = 10'000'000;
  /// Called once per cycle with the clock's new time (for a progress display). Never reaches
  /// an output; called from whichever fiber completes the clock's agreement, under its lock.
  std::function<void(const messages::Rational& now)> progress;
  /// Gets every output frame as soon as every figure has recorded it, in time order (the
  /// writers of outputs that stream); may be empty.
  FrameSink frames;
  /// With `frames`: gets what every figure reported up to each frame just before that frame
  /// (the results then keep only what came after the last frame); may be empty.
  EventSink events;
  /// The figures' results keep their poses (FigureResult::poses); false with a `frames` sink
  /// keeps the run's memory from growing with its length.
  bool keep_poses = true;
};

struct SimulationResult {
  /// Every figure's results, in score order.
  std::vector<FigureResult> figures;
  /// Seconds per time unit and output frames per second.
  messages::Rational seconds_per_unit{1};
  messages::Rational frame_rate{25};
  /// The time at which the last figure's processors all became dormant.
  messages::Rational end_time{0};
  /// The cycles run (every figure runs every cycle of the shared clock).
  std::uint64_t cycles = 0;
};

/// Every figure's network of a program, built and not yet run, with what they share.
struct ScoreNetworks {
  NetworkSetup setup;
  /// In score order; each network's fibers must run on one OS thread.
  std::vector<std::unique_ptr<FigureNetwork>> figures;
  messages::Rational seconds_per_unit{1};
  messages::Rational frame_rate{25};
};

/// The networks `simulate` runs (every argument as there), for simulate and for running a
/// network another way (network/stepping.hpp).
Result<ScoreNetworks> build_networks(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const monitor::PriorityPolicy> policy);

/// Runs networks built by build_networks with `options` (as simulate does).
SimulationResult run_networks(ScoreNetworks& n, const SimulationOptions& options);
/// Runs the program. `make_engine` makes each joint processor's engine (it interprets and
/// executes the processor's instructions); `policy` orders the pairs (§5.1). Errors: a body
/// file that cannot be read (with its diagnostics).
Result<SimulationResult> simulate(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const monitor::PriorityPolicy> policy);

}  // namespace labansim::network
