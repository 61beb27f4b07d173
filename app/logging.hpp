#pragma once
// The logs of every command (docs/cli.md "Logs"), through spdlog's default logger: `info` says
// what a run does (score read, figures, cycles, outputs written), `debug` the monitor's
// decisions of every cycle (the priority order and why, contact judgements, limits), `trace`
// every message. Off by default below `warn`; lines carry no wall-clock time.
#include <string>

#include "support/result.hpp"

namespace labansim::app {

/// Logs at `level` (off, error, warn, info, debug, trace) to `file` (empty: stderr). Errors:
/// a file that cannot be opened.
Result<void> configure_logging(const std::string& level, const std::string& file);

}  // namespace labansim::app
