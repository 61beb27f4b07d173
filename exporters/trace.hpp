#pragma once
// The message timeline as Chrome trace-event JSON (the format Perfetto's UI and
// chrome://tracing open): one process per network (a figure, or "score" for what all figures
// share), one thread per actor, a complete slice ("ph":"X") per recorded send and per recorded
// receipt (`handled`: the routing point saw the receiver take it from its mailbox), and a flow
// arrow ("ph":"s" -> "ph":"f", bp "e") from each send to its receipt.
//
// Time axis (choice, docs/outputs.md "Trace"): simulation time, by default 1 time unit = 1 s =
// 1e6 us. All records of one simulation time (one cycle, or several cycles at the same time)
// are spread evenly over the interval up to the next recorded time, in record order, each
// slice 80% of its share; the last time gets the previous interval (1 unit if it is the only
// one). So slices never overlap on a track and the picture is the same on every run.
#include <ostream>
#include <span>

#include "exporters/records.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

struct TraceOptions {
  /// Microseconds of the trace's axis per simulation time unit.
  double microseconds_per_time_unit = 1e6;
  /// The priority policy and its parameters (`monitor::policy_label`), as `otherData.policy`
  /// (left out when empty).
  std::string policy;
};

/// `records` in routing order (sequence increasing, time not decreasing). A flow is drawn for
/// every handled record whose send is in `records`; unmatched ones get their slice only.
void write_trace(std::ostream& out, std::span<const MessageRecord> records,
                 const TraceOptions& options = {});

}  // namespace labansim::exporters
