#pragma once
// The progress bar of `labansim run` (issue #4): on stderr, only when stderr is a terminal
// and the run is long (more than half a second of wall time), or when asked for. The wall
// clock here only paces the display; it never reaches an output file.
#include <chrono>
#include <ostream>
#include <string>

#include "messages/rational.hpp"

namespace labansim::app {

enum class ProgressMode { never, automatic, always };

class ProgressBar {
 public:
  /// `end`: the score's expected end in time units (messages::score_end).
  ProgressBar(std::ostream& err, ProgressMode mode, bool err_is_terminal, messages::Rational end);

  /// The simulation reached time `now`.
  void update(const messages::Rational& now);
  /// Draws 100% (if the bar was shown) and ends the line.
  void finish();

  /// "[#####.....]  50%  t = 1/2 of 1": the bar for `fraction` in [0, 1].
  static std::string render(double fraction, const messages::Rational& now,
                            const messages::Rational& end);

 private:
  void draw(const messages::Rational& now);

  std::ostream& err_;
  bool enabled_;
  bool always_;
  bool shown_ = false;
  messages::Rational end_;
  messages::Rational last_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point drawn_;
};

}  // namespace labansim::app
