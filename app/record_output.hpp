#pragma once
// What `labansim run --record FILE` adds to a run (docs/record.md): the record's header, built
// from the score and the options that change the run, and its writer on an output file.
#include <memory>
#include <string>

#include "actors/record_file.hpp"
#include "messages/program.hpp"
#include "network/simulation.hpp"
#include "support/result.hpp"

namespace labansim::app {

/// The options of a run that change what it computes, as given on the command line.
struct RunSettings {
  std::string score;
  std::string score_text;
  double rate = 0;  // 0: the score's
  double bpm = 0;   // 0: LINTEL's
  std::string policy = "paper";
  std::uint64_t seed = 1;
  std::string easing = "identity";
  std::string shape_paths = "linear";
  int threads = 1;
};

/// The header of the record of `program` (read from `s.score_text`) run with `s`. Errors:
/// a figure's body file that cannot be read.
Result<actors::RecordHeader> record_header(const RunSettings& s, const messages::Program& program);

/// The version this program writes in its records.
std::string_view labansim_version();

/// A record writer on `out` for `header`, whose figures' sinks go into `options`.
std::unique_ptr<actors::RecordWriter> attach_record(std::ostream& out,
                                                    const actors::RecordHeader& header,
                                                    network::SimulationOptions& options);

}  // namespace labansim::app
