#pragma once
// The budget of a run (issue 23, docs/cli.md "Limits"): before the simulation starts, what the
// score implies (frames, cycles, figures, memory, output bytes) is estimated from the program
// and the frame rate alone, and a run over a limit is refused with the part of the score that
// makes it large and the option that raises the limit.
#include <cstdint>
#include <optional>
#include <string>

#include "messages/program.hpp"
#include "support/result.hpp"

namespace labansim::app {

/// The limits of one run; every one can be raised on the command line.
struct Limits {
  /// Output frames (times at which every figure is recorded): `--max-frames`.
  std::uint64_t frames = 1'000'000;
  /// Estimated peak memory, bytes: `--max-memory`.
  std::uint64_t memory = std::uint64_t{4} << 30;
  /// Estimated bytes of all output files together: `--max-output`.
  std::uint64_t output = std::uint64_t{4} << 30;
  /// Bytes of an input file: `--max-input` (the readers' own limit by default).
  std::uint64_t input = std::uint64_t{8} << 20;
};

/// What a run of a program implies; doubles, since the estimates may exceed any integer.
struct BudgetEstimate {
  /// The time the score ends (messages::score_end), time units.
  double end = 0;
  /// Output frames per second and seconds per time unit of the run.
  double frame_rate = 25;
  double seconds_per_unit = 1;
  /// Output frames, and an upper bound on the clock's cycles (every cycle ends at a frame
  /// time or at an instruction's boundary).
  double frames = 0;
  double cycles = 0;
  /// Estimated peak memory and total output bytes.
  double memory = 0;
  double output = 0;
};

/// The estimate for `program` at `frame_rate` (nullopt: the score's, else 25); `traced`: the
/// run writes a trace (its message record is kept).
BudgetEstimate estimate(const messages::Program& program,
                        const std::optional<messages::Rational>& frame_rate, bool traced);

/// Nothing when the run fits `limits`; else one diagnostic for `file` naming what is over its
/// limit, the part of the score that makes it so, and the option that raises the limit.
Result<void> check_budget(const messages::Program& program, const std::string& file,
                          const std::optional<messages::Rational>& frame_rate,
                          const Limits& limits, bool traced);

/// "4 GiB", "1.5 MiB", "512 bytes": a byte count for messages.
std::string byte_text(double bytes);

}  // namespace labansim::app
