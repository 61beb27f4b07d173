#pragma once
// The textual report of §2.3 ("a textual report of the model's position, contacts, and
// collisions"): for every output frame the joint positions of every figure, its supports and
// contacts, then the events since the previous frame (instructions started and finished,
// limits hit, collisions, contacts, notes); a summary closes it. Layout in docs/outputs.md,
// "Report".
#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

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

/// Where an event stands among the events of its time: the report lists events by time, then
/// by figure (score order), then by source, then in the order each source reported them.
struct EventOrder {
  std::size_t figure = 0;
  int source = 0;
  std::uint64_t sequence = 0;
};
struct OrderedEvent {
  ReportEvent event;
  EventOrder order;
};
/// The report's order: by time, then by EventOrder.
bool before(const OrderedEvent& a, const OrderedEvent& b);

/// Writes the report's body as the simulation produces the frames and events, so that neither
/// is kept: a frame's line and tables when the frame comes, its events (those of a time up to
/// its own and after the previous frame's) when the next frame comes or the report closes;
/// events after the last frame close the report, then the summary. The head, which counts
/// frames and events, is written last, before the body (SpooledFile).
class ReportWriter {
 public:
  explicit ReportWriter(ReportOptions options = {}) : options_(std::move(options)) {}

  /// Events reported so far, in any order. Every event of a time up to a frame's must have
  /// come before the frame after it (else it is listed with a later frame: late_events()).
  void add_events(std::vector<OrderedEvent> events);
  /// The next frame, in time order: the previous frame's events, then its line and tables.
  void add_frame(const Frame& frame, std::ostream& body);
  /// The last frame's events, those after it, the summary.
  void close(std::ostream& body);
  /// "labansim report[: title]" and the counts of frames and events.
  void write_head(std::ostream& out) const;
  std::size_t frame_count() const { return frames_; }
  /// Events that came after the frame they belong to was closed (none in a sound run).
  std::size_t late_events() const { return late_; }

 private:
  // Writes the pending events of a time up to `until` (all when null), in order.
  void write_events(std::ostream& body, const messages::Rational* until);

  ReportOptions options_;
  std::vector<OrderedEvent> pending_;
  std::optional<messages::Rational> last_frame_;  // the last frame's time
  std::optional<messages::Rational> closed_;      // events up to this time are written
  std::size_t frames_ = 0, events_ = 0, late_ = 0;
  std::array<std::size_t, 6> counts_{};  // per kind, in the summary's order
  std::string tables_;                   // a frame's tables (scratch)
};

/// The whole report of `frames` and `events` at once (ReportWriter's layout).
void write_report(std::ostream& out, std::span<const Frame> frames,
                  std::span<const ReportEvent> events, const ReportOptions& options = {});

}  // namespace labansim::exporters
