#pragma once
// Reading a record back for the commands that use one (replay, verify; docs/record.md): the
// whole record checked and indexed by figure and actor, and the run it is the record of.
#include <string>
#include <vector>

#include "actors/record_file.hpp"
#include "app/run.hpp"
#include "network/replay.hpp"
#include "support/result.hpp"

namespace labansim::app {

/// A record read whole: its header and each figure's messages, by actor and in order.
struct LoadedRecord {
  std::string path;
  actors::RecordHeader header;
  std::vector<network::ActorScripts> scripts;                   // per figure
  std::vector<std::vector<network::ScriptedMessage>> messages;  // per figure, in order
  std::uint64_t last_cycle = 0;
};
/// Reads and checks the record at `path` (every block, every message's fields).
Result<LoadedRecord> load_record(const std::string& path);
/// The options of the run the record is of, writing into `out`.
RunOptions options_of(const actors::RecordHeader& h, const std::string& out);
/// Checks that the prepared run is the record's: the score's hash, the figures and their
/// bodies' hashes. Errors name the record, what it holds and what was found.
Result<void> check_run(const LoadedRecord& r, const PreparedRun& p);
/// A diagnostic naming `file`: `message`, expected and found.
Diagnostics record_error(const std::string& file, std::string message, std::string expected,
                         std::string found);

}  // namespace labansim::app
