#include "progression/due_cursor.hpp"

#include <algorithm>
#include <numeric>

namespace labansim::progression {

using messages::Rational;

DueCursor::DueCursor(std::vector<Rational> times) : times_(std::move(times)), order_(times_.size()) {
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return times_[a] < times_[b]; });
}

std::vector<std::size_t> DueCursor::take(const Rational& t) {
  std::vector<std::size_t> due;
  while (next_ < order_.size() && times_[order_[next_]] <= t) due.push_back(order_[next_++]);
  std::sort(due.begin(), due.end());
  return due;
}

TimeSet::TimeSet(std::vector<Rational> times) : times_(std::move(times)) {
  std::sort(times_.begin(), times_.end());
  times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
  times_.shrink_to_fit();
}

std::optional<Rational> TimeSet::after(const Rational& t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  if (it == times_.end()) return std::nullopt;
  return *it;
}

}  // namespace labansim::progression
