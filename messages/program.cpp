#include "messages/program.hpp"

#include <algorithm>

namespace labansim::messages {

Rational score_end(const Program& program) {
  Rational end(0);
  for (const auto& fig : program.figures) {
    for (const auto& s : fig.streams) end = std::max(end, total_duration(s.stream).value_or(end));
    for (const auto& p : fig.progression.instructions) {
      if (auto d = total_duration(p.action)) end = std::max(end, p.start + *d);
    }
    for (const auto& c : fig.contacts.signs) end = std::max(end, c.time);
  }
  return end;
}

namespace {

void compact(Substream& s) { s.instructions.shrink_to_fit(); }

void compact(Concurrency& c) {
  for (auto& s : c.substreams) compact(s);
  c.substreams.shrink_to_fit();
}

}  // namespace

void compact(Program& program) {
  for (auto& fig : program.figures) {
    for (auto& js : fig.streams) {
      for (auto& el : js.stream.elements) std::visit([](auto& e) { compact(e); }, el);
      js.stream.elements.shrink_to_fit();
    }
    fig.streams.shrink_to_fit();
    for (auto& p : fig.progression.instructions) compact(p.action);
    fig.progression.instructions.shrink_to_fit();
  }
}

}  // namespace labansim::messages
