#pragma once
// Look-ups of the plan by time that cost the same at any length of score (issue #22): the
// plan is fixed when the processor is built, so its times are sorted once and each cycle
// reads on from where the last stopped, never scanning the whole plan.
#include <cstddef>
#include <optional>
#include <vector>

#include "messages/rational.hpp"

namespace labansim::progression {

/// Items of a fixed list, item i due from time times[i], each taken once.
class DueCursor {
 public:
  DueCursor() = default;
  explicit DueCursor(std::vector<messages::Rational> times);

  /// The items due by t and not taken yet, in index order, now taken. Calls come with times
  /// that never decrease.
  std::vector<std::size_t> take(const messages::Rational& t);
  bool done() const { return next_ == order_.size(); }

 private:
  std::vector<messages::Rational> times_;
  std::vector<std::size_t> order_;  // indices by (time, index)
  std::size_t next_ = 0;
};

/// A fixed set of times.
class TimeSet {
 public:
  TimeSet() = default;
  explicit TimeSet(std::vector<messages::Rational> times);
  /// The first time after t, if any.
  std::optional<messages::Rational> after(const messages::Rational& t) const;

 private:
  std::vector<messages::Rational> times_;  // sorted, each once
};

}  // namespace labansim::progression
