// §6.2 balance while kneeling (docs/progression.md, "Kneeling", "Balance"): how far the centre
// of gravity's projection lies outside the polygon (or line) of each frame's support points,
// going down, kneeling and rising, for examples/kneel.score, kneel_both.score and
// kneel_after_walk.score. Kneeling it is over the polygon; going down and rising it is not
// (a controlled fall onto the knee: the standing foot's 20° dorsiflexion and the knee's 135°
// flexion leave no balanced way down with the trunk upright, see the docs): the measured
// excursions are bounded here so that a change shows.
#include <gtest/gtest.h>

#include <cstdio>

#include "kneel_checks.hpp"

namespace labansim {
namespace {

using messages::Rational;

struct Excursion {
  double down = 0, kneeling = 0, up = 0;
};

Excursion excursion(const std::string& example, const Rational& start, const Rational& end,
                    const Rational& rise_start, const Rational& rise_end) {
  const auto r = testing::run_program(testing::read_example(example));
  Excursion e;
  for (const auto& p : r.figures.front().poses) {
    const double out = testing::outside_support(p);
    if (p.time > start && p.time < end) e.down = std::max(e.down, out);
    if (p.time >= end && p.time <= rise_start) e.kneeling = std::max(e.kneeling, out);
    if (p.time > rise_start && p.time < rise_end) e.up = std::max(e.up, out);
  }
  std::printf(
      "%s: centre of gravity outside its support by at most %.1f mm going down, %.1f mm "
      "kneeling, %.1f mm rising\n",
      example.c_str(), e.down * 1e3, e.kneeling * 1e3, e.up * 1e3);
  return e;
}

TEST(KneelBalance, OverTheSupportWhileKneelingMeasuredGoingDownAndUp) {
  const Excursion one =
      excursion("kneel.score", Rational(0), Rational(2), Rational(3), Rational(5));
  const Excursion both =
      excursion("kneel_both.score", Rational(0), Rational(2), Rational(3), Rational(5));
  const Excursion walk =
      excursion("kneel_after_walk.score", Rational(3), Rational(5), Rational(6), Rational(8));
  for (const Excursion& e : {one, both, walk}) EXPECT_LT(e.kneeling, 1e-3);
  EXPECT_LT(one.down, 0.33);
  EXPECT_LT(both.down, 0.43);
  EXPECT_LT(walk.down, 0.33);
}

}  // namespace
}  // namespace labansim
