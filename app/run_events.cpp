#include "app/run_events.hpp"

#include <algorithm>

namespace labansim::app {

using messages::Rational;

std::optional<exporters::ReportEvent> ReportEvents::event_of(const monitor::TimedEvent& e,
                                                             const std::string& figure) {
  using K = messages::InstructionEvent::Kind;
  const std::string processor(body::name(e.event.processor));
  switch (e.event.kind) {
    case K::started:
      return exporters::ReportEvent{
          e.time, figure,
          exporters::InstructionStarted{processor, e.event.instruction, "", Rational(0)}};
    case K::finished:
      return exporters::ReportEvent{
          e.time, figure,
          exporters::InstructionFinished{processor, e.event.instruction, "", true}};
    case K::limit:
      if (e.event.limit) {
        return exporters::ReportEvent{
            e.time, figure,
            exporters::limit_event_of(*e.event.limit, processor, e.event.instruction,
                                      e.event.residual)};
      }
      [[fallthrough]];
    case K::refused:
      return exporters::ReportEvent{
          e.time, figure,
          exporters::NoteEvent{(e.event.kind == K::limit ? "limit: " : "refused: ") +
                               processor + " " + e.event.instruction + ": " + e.event.detail}};
}
  return std::nullopt;
}

std::vector<exporters::ReportEvent> events_of(const network::SimulationResult& r) {
  std::vector<std::string> names;
  for (const auto& fig : r.figures) names.push_back(fig.name);
  ReportEvents events(names);
  std::vector<exporters::OrderedEvent> all;
  for (std::size_t f = 0; f < r.figures.size(); ++f) {
    const auto& fig = r.figures[f];
    for (const auto& p : fig.poses) {
      for (auto& e : events.collisions(f, p)) all.push_back(std::move(e));
    }
    for (auto& e :
         events.reported(f, network::FigureEvents{fig.events, fig.contacts, fig.contact_notes, {}}))
      all.push_back(std::move(e));
  }
  std::stable_sort(all.begin(), all.end(), exporters::before);
  std::vector<exporters::ReportEvent> out;
  for (auto& e : all) out.push_back(std::move(e.event));
  return out;
}

}  // namespace labansim::app
