#pragma once
// Metrics of one run (docs/metrics.md), computed from what the outputs are made of: the frames
// (step 6's pose records, exporters::Frame) and the report's events. `labansim run --metrics
// FILE.json` writes them; `labansim study` gathers them per score, policy and seed.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "exporters/records.hpp"
#include "exporters/report.hpp"

namespace labansim::study {

/// One metric: its name (snake_case, the unit as suffix: `_m`, `_s`, `_rad_s2`, `_count`),
/// its value, and where and when its extreme happened (empty when it is a count or sum).
struct Metric {
  std::string name;
  double value = 0;
  std::string where;
  std::string when;
};

/// Accumulates the metrics of a run as its frames and events come (the order the run
/// produces them); `metrics()` gives them in a fixed order (docs/metrics.md's table).
class MetricsCollector {
 public:
  /// One output frame; frames come in time order.
  void add_frame(const exporters::Frame& frame);
  /// Report events, in any order.
  void add_events(std::span<const exporters::OrderedEvent> events);
  /// The run's cycle count and, when the message record was kept, its message count.
  void set_cycles(std::uint64_t cycles) { cycles_ = cycles; }
  /// The messages every figure's routing point passed (sends; docs/record.md).
  void set_messages(std::uint64_t messages) { messages_ = messages; }
  /// §2.3 step 2: the processor a cycle's priority order served first, in cycle order (the
  /// figures' cycles interleaved as their frames come).
  void add_first_actor(std::string time, std::string figure, std::string processor) {
    first_actors_.push_back({std::move(time), std::move(figure), std::move(processor)});
  }
  struct FirstActor {
    std::string time, figure, processor;
  };
  const std::vector<FirstActor>& first_actors() const { return first_actors_; }

  std::vector<Metric> metrics() const;

 private:
  struct Extreme {
    double value = 0;
    std::string where, when;
    void offer(double v, const std::string& w, const std::string& t);
  };
  struct FigureState {
    bool has_previous = false;
    double previous_seconds = 0;
    std::vector<body::Vec3> previous_joints;
    std::vector<body::Mat3> previous_crosses;
    std::vector<body::Vec3> previous_omega;  // empty until two frames were seen
    std::vector<std::string> previous_supports;
  };
  void add_figure(const exporters::Frame& frame, const exporters::Frame::Figure& figure);

  std::map<std::string, FigureState> figures_;
  std::uint64_t cycles_ = 0, messages_ = 0, frames_ = 0;
  std::uint64_t finished_ = 0, cut_short_ = 0, limits_ = 0, collisions_ = 0;
  std::uint64_t contacts_made_ = 0, contacts_failed_ = 0, contacts_maintained_ = 0;
  Extreme deepest_collision_, worst_contact_, peak_angular_acceleration_, balance_distance_;
  double unbalanced_seconds_ = 0, slip_m_ = 0;
  std::vector<FirstActor> first_actors_;
};

/// The metrics as a JSON object, {"metrics": [{"name", "value", "where", "when"}...]} with the
/// run's header fields first (`header`: score, policy, parameters), numbers written as the
/// outputs write them (docs/outputs.md "Numbers").
std::string metrics_json(const std::map<std::string, std::string>& header,
                         std::span<const Metric> metrics,
                         std::span<const MetricsCollector::FirstActor> first_actors = {});

}  // namespace labansim::study
