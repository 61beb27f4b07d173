#include "exporters/records.hpp"

#include <utility>

namespace labansim::exporters {

Frame frame_of(std::span<const std::string> names,
               std::span<const messages::PoseRecord* const> poses,
               const messages::Rational& seconds_per_unit) {
  Frame f;
  f.time = poses.front()->time;
  f.seconds = messages::to_double(f.time * seconds_per_unit);
  for (std::size_t i = 0; i < poses.size(); ++i) f.figures.push_back({names[i], poses[i]});
  return f;
}

std::string_view kind_name(const ReportEvent& e) {
  struct Namer {
    std::string_view operator()(const InstructionStarted&) const { return "started"; }
    std::string_view operator()(const InstructionFinished&) const { return "finished"; }
    std::string_view operator()(const LimitEvent&) const { return "limit"; }
    std::string_view operator()(const CollisionEvent&) const { return "collision"; }
    std::string_view operator()(const ContactEvent&) const { return "contact"; }
    std::string_view operator()(const NoteEvent&) const { return "note"; }
  };
  return std::visit(Namer{}, e.what);
}

LimitReason reason_of(body::LimitKind k) {
  switch (k) {
    case body::LimitKind::stop:
      return LimitReason::stop;
    case body::LimitKind::twist:
      return LimitReason::twist;
    case body::LimitKind::forbidden:
      return LimitReason::forbidden;
    case body::LimitKind::reach:
      return LimitReason::reach;
  }
  return LimitReason::stop;
}

std::string_view name(LimitReason r) {
  switch (r) {
    case LimitReason::stop:
      return "stop function";
    case LimitReason::twist:
      return "twist limit";
    case LimitReason::forbidden:
      return "forbidden direction";
    case LimitReason::reach:
      return "out of reach";
    case LimitReason::collision:
      return "collision";
  }
  return "?";
}

LimitEvent limit_event_of(const body::LimitHit& hit, std::string processor, std::string instruction,
                          double residual) {
  LimitEvent e;
  e.processor = std::move(processor);
  e.instruction = std::move(instruction);
  e.joint = hit.joint;
  e.segment = hit.segment;
  e.reason = reason_of(hit.kind);
  e.residual = residual;
  return e;
}

}  // namespace labansim::exporters
