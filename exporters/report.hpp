#pragma once
// The textual report of §2.3 ("a textual report of the model's position, contacts, and
// collisions"): for every output frame the joint positions of every figure, its supports and
// contacts, then the events since the previous frame (instructions started and finished,
// limits hit, collisions, contacts, notes); a summary closes it. Layout in docs/outputs.md,
// "Report".
#include <ostream>
#include <span>
#include <string>

#include "exporters/records.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

struct ReportOptions {
  /// Decimal places of metres in the position tables (4: a tenth of a millimetre).
  int decimals = 4;
  /// False: events and summary only, no position tables.
  bool positions = true;
  /// The score's name for the title line (may be empty).
  std::string title;
};

/// One event as one line (no newline): "1/25  dancer  limit      right_elbow: ...".
std::string event_line(const ReportEvent& e);

/// Events are listed under the first frame whose time is not before theirs (an event at a
/// frame's time is listed with that frame); events after the last frame close the report.
/// Events keep their given order within one time (stable by time).
void write_report(std::ostream& out, std::span<const Frame> frames,
                  std::span<const ReportEvent> events, const ReportOptions& options = {});

}  // namespace labansim::exporters
