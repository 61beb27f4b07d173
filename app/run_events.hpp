#pragma once
// The report's events of a run (§2.3: instructions started and finished, limits, collisions,
// contacts): `ReportEvents` makes them from what the figures' networks report as the run goes
// (`labansim run` streams them into the report); `events_of` makes them from a whole result
// (`labansim serve` sends the same report).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exporters/report.hpp"
#include "network/simulation.hpp"

namespace labansim::app {

/// The report's events of what the figures' networks report as the run goes, each with its
/// place among the events of its time (exporters::EventOrder): per figure, its frames'
/// collisions, then the monitor's events, then the §5.2 contact judgements, then the §6.1
/// generated contacts, each in the order reported.
class ReportEvents {
 public:
  explicit ReportEvents(std::vector<std::string> names)
      : names_(std::move(names)), sequence_(names_.size()) {}

  std::vector<exporters::OrderedEvent> collisions(std::size_t f, const messages::PoseRecord& p) {
    std::vector<exporters::OrderedEvent> out;
    for (const auto& c : p.collisions)
      out.push_back({{p.time, names_[f], exporters::CollisionEvent{c}}, next(f, kCollision)});
    return out;
  }

  std::vector<exporters::OrderedEvent> reported(std::size_t f, const network::FigureEvents& r) {
    std::vector<exporters::OrderedEvent> out;
    for (const auto& e : r.events) {
      if (auto event = event_of(e, names_[f])) out.push_back({*event, next(f, kEvent)});
    }
    // §5.2: contacts made, maintained, broken and failed, with their distances.
    for (const auto& c : r.contacts) {
      exporters::ContactEvent ce;
      ce.point = c.place_1;
      ce.with = c.place_2;
      ce.made = c.status != monitor::ContactRecord::Status::failed;
      ce.status = std::string(monitor::name(c.status));
      ce.distance = c.distance;
      ce.angle = c.angle;
      ce.limit = c.limit;
      out.push_back({{c.time, names_[f], ce}, next(f, kJudgement)});
    }
    // §6.1: the contacts the progression processor generated, made and broken.
    for (const auto& c : r.contact_notes) {
      static constexpr const char* kParts[] = {"heel", "sole", "toe"};
      exporters::ContactEvent ce;
      // A kneel's knee (progression/kneel.cpp) is named as the frames' supports name it.
      const bool knee =
          c.joint == body::JointName::left_knee || c.joint == body::JointName::right_knee;
      ce.point = std::string(body::name(c.joint)) + ":" +
                 (knee ? "knee" : kParts[static_cast<int>(c.part)]);
      ce.with = "floor";
      ce.made = c.action == messages::GeneratedContact::Action::make;
      out.push_back({{c.at, names_[f], ce}, next(f, kGenerated)});
    }
    return out;
  }

 private:
  enum Source { kCollision, kEvent, kJudgement, kGenerated, kSources };

  static std::optional<exporters::ReportEvent> event_of(const monitor::TimedEvent& e,
                                                        const std::string& figure);

  exporters::EventOrder next(std::size_t f, Source s) {
    return {f, static_cast<int>(s), sequence_[f][static_cast<std::size_t>(s)]++};
  }

  std::vector<std::string> names_;
  std::vector<std::array<std::uint64_t, kSources>> sequence_;
};

/// Every event of `r` (a run that kept its poses and events), in the report's order.
std::vector<exporters::ReportEvent> events_of(const network::SimulationResult& r);

}  // namespace labansim::app
