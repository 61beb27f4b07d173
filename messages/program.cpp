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

}  // namespace labansim::messages
