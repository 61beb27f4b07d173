#include "app/progress_bar.hpp"

#include <algorithm>
#include <cstdio>

namespace labansim::app {

using messages::Rational;

namespace {

constexpr int kWidth = 30;
// Chosen: a run is "long" once it has taken half a second; redraw at most ten times a second.
constexpr auto kShowAfter = std::chrono::milliseconds(500);
constexpr auto kRedraw = std::chrono::milliseconds(100);

double fraction_of(const Rational& now, const Rational& end) {
  if (end <= Rational(0)) return 1.0;
  return messages::to_double(std::min(now / end, Rational(1)));
}

}  // namespace

ProgressBar::ProgressBar(std::ostream& err, ProgressMode mode, bool err_is_terminal, Rational end)
    : err_(err),
      enabled_(mode == ProgressMode::always ||
               (mode == ProgressMode::automatic && err_is_terminal)),
      always_(mode == ProgressMode::always),
      end_(end),
      start_(std::chrono::steady_clock::now()),
      drawn_(start_) {}

std::string ProgressBar::render(double fraction, const Rational& now, const Rational& end) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth + 1e-9);
  char percent[8];
  std::snprintf(percent, sizeof percent, "%3d%%", static_cast<int>(fraction * 100 + 1e-9));
  return "[" + std::string(static_cast<std::size_t>(filled), '#') +
         std::string(static_cast<std::size_t>(kWidth - filled), '.') + "] " + percent +
         "  t = " + messages::to_string(now) + " of " + messages::to_string(end);
}

void ProgressBar::draw(const Rational& now) {
  err_ << '\r' << render(fraction_of(now, end_), now, end_) << std::flush;
  shown_ = true;
}

void ProgressBar::update(const Rational& now) {
  last_ = now;
  if (!enabled_) return;
  const auto t = std::chrono::steady_clock::now();
  if (!always_ && t - start_ < kShowAfter) return;
  if (shown_ && t - drawn_ < kRedraw) return;
  drawn_ = t;
  draw(now);
}

void ProgressBar::finish() {
  if (!enabled_ || (!shown_ && !always_)) return;
  draw(std::max(last_, end_));
  err_ << '\n';
}

}  // namespace labansim::app
