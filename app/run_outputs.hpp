#pragma once
// The output files of `labansim run` (docs/cli.md "Output files"): every one opened as a
// temporary beside its target before the simulation and committed together after it, so that
// an error leaves no output file.
#include <filesystem>
#include <memory>
#include <vector>

#include "app/run.hpp"
#include "exporters/atomic_file.hpp"
#include "exporters/spooled_file.hpp"
#include "messages/program.hpp"

namespace labansim::app {

/// The run's output files, each an AtomicFile. Destroyed uncommitted (any error), the
/// temporaries go, and so does an output folder that this run created and left empty.
class Outputs {
 public:
  explicit Outputs(const RunOptions& o) : o_(o) {}
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  ~Outputs();

  /// Checks the targets (check_output_paths), creates the output folder if needed and every
  /// temporary; false (with a message on stderr) when one cannot be made.
  bool open(const messages::Program& program);
  /// Checks every stream, then renames every temporary over its target (the scratch record
  /// is never committed).
  bool commit();

  /// The frames file, the trace (with --trace) and the record (with --record).
  std::unique_ptr<exporters::AtomicFile> frames, trace, record;
  /// The outputs whose heads are written after the simulation (their bodies spooled meanwhile).
  std::vector<std::unique_ptr<exporters::SpooledFile>> bvh;
  std::unique_ptr<exporters::SpooledFile> report;
  /// The record the run writes (asked for, or the trace's scratch record), or nullptr.
  exporters::AtomicFile* record_file() { return record ? record.get() : scratch_record_.get(); }

 private:
  std::vector<exporters::AtomicFile*> all();
  std::vector<exporters::SpooledFile*> spools();
  bool make_folders(const std::vector<std::filesystem::path>& targets);

  const RunOptions& o_;
  /// The trace is written from a record: a temporary one, never committed, when none is asked.
  std::unique_ptr<exporters::AtomicFile> scratch_record_;
  std::vector<std::filesystem::path> created_;  // deepest first
  bool committed_ = false;
};

}  // namespace labansim::app
