#pragma once
// The outputs of `labansim run` written as the simulation produces the frames (the frames
// file, the BVH motion lines, the report's tables and events), so that the run keeps neither
// frames nor events (docs/outputs.md).
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/run_events.hpp"
#include "app/run_outputs.hpp"
#include "exporters/bvh.hpp"
#include "exporters/report.hpp"
#include "messages/program.hpp"
#include "network/simulation.hpp"
#include "study/metrics.hpp"

namespace labansim::app {

/// The frames, BVH and report of a run, streamed into `outputs`; the BVH and report heads,
/// which count what follows, are written by `finish`.
class StreamedOutputs {
 public:
  /// `frame_rate`: the run's (nullopt: the score's, else 25); `policy`: the policy's label
  /// for the report's head (monitor::policy_label).
  StreamedOutputs(Outputs& outputs, const messages::Program& program,
                  const std::optional<messages::Rational>& frame_rate, const std::string& policy);

  /// The BVH writers, on each figure's standard position (bodies found from `score_dir`);
  /// false (with a message) when a body cannot be made.
  bool open(const std::string& score_dir);

  /// The sinks of `options`. A frame's events are written when the next frame comes (an event
  /// of a frame's time may come from the cycle that begins then).
  void attach(network::SimulationOptions& options);

  /// What came after the last frame, the report's close, the heads; false (with a message
  /// naming `out`) when a spool cannot be read back or an event came after its frame was
  /// written.
  bool finish(const network::SimulationResult& r, const std::string& out);

  std::size_t frame_count() const { return report_.frame_count(); }
  /// Collects the run's metrics too (`--metrics`); `metrics` must outlive the run.
  void collect(study::MetricsCollector* metrics) { metrics_ = metrics; }

 private:
  void add_events(std::vector<exporters::OrderedEvent> events);
  void add_first_actors(std::size_t figure, std::span<const monitor::FirstActor> actors);

  Outputs& outputs_;
  const messages::Program& program_;
  messages::Rational per_unit_, rate_;
  std::vector<std::string> names_;
  std::vector<exporters::BvhWriter> bvh_;
  exporters::ReportWriter report_;
  std::optional<ReportEvents> report_events_;
  study::MetricsCollector* metrics_ = nullptr;
};

}  // namespace labansim::app
