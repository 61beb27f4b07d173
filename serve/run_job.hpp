#pragma once
// One simulation for a client of the server (issue #18): a score's text read (any format
// frontends::read_program reads), simulated by network::simulate with the `labansim run`
// defaults, its frames handed on as the simulation produces them (SimulationOptions::frames).
// Runs on the calling thread, which is never the server's I/O thread. Nothing here prints.
//
// What it sends, one JSON text per message, in this order:
//   {"type":"start","score":NAME,"figures":[...],"segments":[[name,proximal,distal],..],
//    "end_s":E}
//   {"type":"frame","index":K,"frame":F}      F: the frames file's line (exporters/frames.hpp)
//   then exactly one of
//   {"type":"end","cycles":C,"frames":K,"messages":M,"frame_rate":R,"timeline":{...},
//    "report":TEXT}
//   {"type":"error","message":TEXT,"diagnostics":[{"file","line","column","message",...}]}
// The timeline: {"truncated":B,"lanes":[..],"types":[..],"cycle_s":[..],"messages":[[cycle,from,to,type],..]}
// (lanes "figure processor", every message sent, in the record's order).
#include <cstdint>
#include <functional>
#include <string>

namespace labansim::network {
struct SimulationResult;
}

namespace labansim::serve {

/// What one run may cost; past a limit the run ends with an error to its client only.
struct RunLimits {
  /// Score texts longer than this are refused (bytes).
  std::size_t max_text_bytes = std::size_t{1} << 20;
  /// Scores lasting longer than this are refused before they run (seconds of score time).
  double max_score_seconds = 600;
  /// The simulation stops after this many cycles and the run is an error.
  std::uint64_t max_cycles = 200'000;
  /// The end message's timeline holds at most this many messages ("truncated": true past it).
  std::size_t max_timeline_messages = 1'000'000;
};

/// The run's way out.
struct RunSink {
  /// Gets each message (never called after the sink's `cancelled` said true, but once).
  std::function<void(std::string message)> send;
  /// True once the client is gone: the rest of the run's messages are not made.
  std::function<bool()> cancelled;
  /// The §2.3 report of a finished run (exporters/report.hpp), as `labansim run` writes it;
  /// may be empty (the end message then has no report).
  std::function<std::string(const network::SimulationResult&)> report;
};

/// Reads and simulates `text`, the score `name` (its body files looked up in `dir`).
void run_score(const std::string& name, const std::string& text, const std::string& dir,
               const RunLimits& limits, const RunSink& sink);

/// The error message of the protocol: `message` and, for bad input, its diagnostics.
std::string error_message(const std::string& message, const std::string& diagnostics_json = "[]");

}  // namespace labansim::serve
