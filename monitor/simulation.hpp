#pragma once
// A whole simulation: one processor network per figure of the score (a monitor and one joint
// processor per joint, each a fiber), all under one clock (issue #4), run to the end of every
// stream. The clock's interval is the smallest of every figure's shortest delay and the time
// to the next output frame (§2.3, §4.1), so every instruction begins and ends exactly on a
// cycle and frames come at the fixed frame rate.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/engine.hpp"
#include "actors/router.hpp"
#include "messages/program.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"
#include "monitor/priority.hpp"
#include "support/result.hpp"

namespace labansim::monitor {

struct SimulationOptions {
  /// OS threads for the fibers (1: all on the calling thread, round_robin).
  int threads = 1;
  /// Output frames per time unit... per second of the score; nullopt: the score's (default 25).
  std::optional<messages::Rational> frame_rate;
  /// Keep the message record (for the trace and replays).
  bool record = true;
  /// Upper bound on cycles (a guard against runaway scores), 0: none.
  std::uint64_t max_cycles = 10'000'000;
  /// Called once per cycle with the clock's new time (for a progress display). Never reaches
  /// an output; called from whichever fiber completes the clock's agreement, under its lock.
  std::function<void(const messages::Rational& now)> progress;
};

struct FigureResult {
  std::string name;
  /// The figure in its standard position (BVH offsets, report).
  body::BodyDataBase standard;
  std::vector<PoseRecord> poses;
  std::vector<TimedEvent> events;
  /// Contacts made and broken (the support ledger's), with their times.
  std::vector<messages::GeneratedContact> contact_notes;
  /// The routing point's record (formatted by `record.entries()`).
  actors::Record record;
  std::uint64_t messages = 0;
  /// §5.2: the contacts this figure's monitor judged (made, maintained, broken, failed).
  std::vector<ContactRecord> contacts;
};

struct SimulationResult {
  std::vector<FigureResult> figures;
  /// Seconds per time unit and frames per second.
  messages::Rational seconds_per_unit{1};
  messages::Rational frame_rate{25};
  messages::Rational end_time{0};
  std::uint64_t cycles = 0;
};

/// The time at which the last stream, progression instruction or contact sign of the score
/// ends: the simulation's expected end (the run stops when every processor is dormant).
messages::Rational score_end(const messages::Program& program);

/// Makes the body of a figure (standard position with its dimensions and body file); errors are
/// the body file's.
Result<body::BodyDataBase> make_body(const messages::FigureProgram& figure,
                                     const std::string& score_dir);

/// Runs the program. `make_engine` makes each processor's engine (it interprets and executes
/// the processor's instructions); `scheduler` orders pairs.
Result<SimulationResult> simulate(
    const messages::Program& program, const std::string& score_dir,
    const SimulationOptions& options,
    const std::function<std::shared_ptr<actors::InstructionEngine>()>& make_engine,
    std::shared_ptr<const PriorityPolicy> policy);

}  // namespace labansim::monitor
