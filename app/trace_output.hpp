#pragma once
// The Chrome trace of a run, written from its record (docs/outputs.md "Trace"): block by block,
// one simulation time held at once, the payloads the codec's JSON of every field, the run's
// policy and options in the trace's metadata.
#include <ostream>
#include <string>

#include "support/result.hpp"

namespace labansim::app {

/// Writes the trace of the record file at `record` to `out`.
Result<void> write_trace_of_record(const std::string& record, std::ostream& out);

}  // namespace labansim::app
