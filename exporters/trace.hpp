#pragma once
// The message timeline as Chrome trace-event JSON (the format Perfetto's UI, chrome://tracing
// and Chrome DevTools open): one process per network (a figure, or "score" for what all
// figures share), one thread per actor, a complete slice ("ph":"X", category "message") per
// recorded send and per recorded receipt (args.phase "sent" or "handled": the routing point saw
// the receiver take it from its mailbox), and a flow ("ph":"s" -> "ph":"f", bp "e", category
// "message") from each send to its receipt. Each flow point has its slice's ts, pid, tid and
// category, which is how DevTools' trace engine binds a flow to a slice (Perfetto binds it to
// the slice enclosing ts on the track).
//
// Time axis (choice, docs/outputs.md "Trace"): simulation time, by default 1 time unit = 1 s =
// 1e6 us. All records of one simulation time (one cycle, or several cycles at the same time)
// are spread evenly over the interval up to the next recorded time, in record order, each
// slice 80% of its share; the last time gets the previous interval (1 unit if it is the only
// one). So slices never overlap on a track and the picture is the same on every run.
//
// `TraceWriter` writes as the records come (it holds one simulation time's records), building
// no JSON value: the memory it needs does not grow with the run.
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "exporters/records.hpp"
#include "support/result.hpp"

namespace labansim::exporters {

struct TraceOptions {
  /// Microseconds of the trace's axis per simulation time unit.
  double microseconds_per_time_unit = 1e6;
  /// Members added to the trace's "otherData" object, as (name, JSON value text) pairs: the
  /// run's policy and options (app/trace_output.cpp).
  std::vector<std::pair<std::string, std::string>> metadata;
};

/// Writes a trace record by record. Records come in routing order (sequence increasing, time
/// not decreasing); a receipt follows its send within the same simulation time (as the
/// record has it). A flow is drawn for every handled record whose send came before it at the
/// same time; other receipts get their slice only.
class TraceWriter {
 public:
  TraceWriter(std::ostream& out, const TraceOptions& options);
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  void add(MessageRecord r);
  /// Writes what is held and closes the JSON (call once, after the last record).
  void finish();

 private:
  struct Track {
    int pid;
    int tid;
  };
  Track track(const ActorId& a);
  void flush(double span);
  void slice(const MessageRecord& r, double ts, double dur, bool flow);

  std::ostream& out_;
  TraceOptions options_;
  std::vector<MessageRecord> held_;  // the records of one time
  double previous_span_;
  std::map<std::string, int> pids_;
  std::map<std::pair<std::string, std::string>, int> tids_;
  std::string line_;
  bool first_ = true;
};

/// `records` in routing order, written by a TraceWriter.
void write_trace(std::ostream& out, std::span<const MessageRecord> records,
                 const TraceOptions& options = {});

}  // namespace labansim::exporters
