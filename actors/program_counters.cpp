#include "actors/program_counters.hpp"

#include <cassert>

namespace labansim::actors {

// Boost 1.74's rational compared with a plain int recurses forever under C++20's rewritten
// comparison operators: always compare with a Rational.
const messages::Rational kZero(0);

ProgramCounters::ProgramCounters(const messages::Stream& stream) : elements_(&stream.elements) {
  dormant_ = !open_next_element();
}

ProgramCounters::ProgramCounters(const messages::Concurrency& only) : only_(&only) {
  dormant_ = !open_next_element();
}

void ProgramCounters::open(const messages::Concurrency& c) {
  for (const auto& s : c.substreams) {
    if (!s.instructions.empty()) counters_.push_back({messages::Rational(0), &s, 0});
  }
}

bool ProgramCounters::open_next_element() {
  counters_.clear();
  if (only_) {
    if (element_++ == 0) open(*only_);
    return !counters_.empty();
  }
  while (element_ < elements_->size()) {
    const auto& el = (*elements_)[element_++];
    if (const auto* sub = std::get_if<messages::Substream>(&el)) {
      if (!sub->instructions.empty()) counters_.push_back({messages::Rational(0), sub, 0});
    } else {
      open(std::get<messages::Concurrency>(el));
    }
    if (!counters_.empty()) return true;
  }
  return false;
}

void ProgramCounters::advance(const messages::Rational& interval) {
  for (Counter& c : counters_) {
    c.delay -= interval;
    assert(c.delay >= kZero);
  }
}

std::vector<const messages::Instruction*> ProgramCounters::fetch() {
  std::vector<const messages::Instruction*> out;
  while (!dormant_) {
    bool all_used_up = true;
    for (Counter& c : counters_) {
      // Steps 1-3, repeated until the delay is non-zero.
      while (c.delay == kZero && c.next < c.substream->instructions.size()) {
        const messages::Instruction& i = c.substream->instructions[c.next++];
        out.push_back(&i);
        c.delay += messages::duration_of(i);
      }
      if (c.delay != kZero || c.next < c.substream->instructions.size()) all_used_up = false;
    }
    if (!all_used_up) break;
    // 1.1: the end of a substream or concurrency: a new set of counters.
    if (!open_next_element()) dormant_ = true;  // 1.2
  }
  return out;
}

std::optional<messages::Rational> ProgramCounters::shortest_delay() const {
  std::optional<messages::Rational> best;
  for (const Counter& c : counters_) {
    if (c.delay > kZero && (!best || c.delay < *best)) best = c.delay;
  }
  return best;
}

}  // namespace labansim::actors
