// The step after a cross (examples/uncross.score: after cross_front.score's cross, the right
// foot steps right-forward back to its own side) and a cross at the start of a score
// (examples/cross_start.score: §2.4 "in the midst of the walk" with the left foot across).
// docs/progression.md, "Cross steps".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;
using testing::pose_at;

// The left ankle's offset from the right one (score_run.hpp).
using testing::ahead;
using testing::side;

// `crossed_from`..`uncross_land`: the left foot stands across (right of the right foot); the
// right foot lifts at `lift` and lands at `uncross_land` at its own side.
void expect_uncross(const network::FigureResult& f, const Rational& crossed_from,
                    const Rational& lift, const Rational& uncross_land) {
  for (const auto& p : f.poses) {
    if (p.time >= crossed_from && p.time <= lift) {
      EXPECT_LT(side(p), -0.02) << testing::to_double(p.time);
      EXPECT_GT(ahead(p), 0.15) << testing::to_double(p.time);
    }
    // Back at its own side from the landing on, the left ankle left of the right by more
    // than 10 cm (an open stance).
    if (p.time >= uncross_land) {
      EXPECT_GT(side(p), 0.10) << testing::to_double(p.time);
    }
    // Going round the crossed foot: while level with it sideways (within 5 cm) the right
    // ankle is behind the left one by more than 10 cm.
    if (p.time > lift && p.time < uncross_land && std::abs(side(p)) < 0.05) {
      EXPECT_GT(ahead(p), 0.10) << testing::to_double(p.time);
    }
  }
  testing::expect_legs_never_meet(f);
  // The last sign brings the centre of gravity over the right foot (§2.4).
  const body::Vec3 c = at(f.poses.back(), JointName::center_of_gravity);
  const body::Vec3 over =
      testing::floor_centre({f.standard, f.poses.back()}, SegmentName::right_foot);
  EXPECT_LT(glm::length(body::Vec3(c.x, c.y, 0.0) - over), 0.02);
  testing::expect_bone_lengths(f);
}

TEST(Uncross, AfterACrossInFrontTheRightFootGoesRoundBehindToItsOwnSide) {
  const auto r = testing::run_program(testing::read_example("uncross.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 80u);
  expect_uncross(f, Rational(2), Rational(5, 2), Rational(3));
  // No supporting foot slides but the crossed one while it lowers its heel over its sign (the
  // cross step's rolling landing: cross_step_test.cpp checks its toe sphere).
  double worst = 0;
  const auto rolling = [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t >= 2.0 && t <= 3.0;
  };
  EXPECT_GT(testing::expect_no_slide(f, &worst, {}, rolling), 100u);
  const auto& end = f.poses.back();
  std::printf(
      "uncross: at 2.48 the left ankle %.4f m right of the right one; at the end %.4f m "
      "left of it, %.4f m ahead; worst slide %.6f m\n",
      -side(pose_at(f, Rational(62, 25))), side(end), ahead(end), worst);
}

TEST(Uncross, ACrossAtTheStartPutsTheLeftFootAcrossAndTheRightOneAtItsSide) {
  const auto r = testing::run_program(testing::read_example("cross_start.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 40u);
  expect_uncross(f, Rational(0), Rational(1, 2), Rational(1));
  double worst = 0;
  const auto rolling = [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t <= 1.0;
  };
  EXPECT_GT(testing::expect_no_slide(f, &worst, {}, rolling), 50u);
  const auto& p0 = f.poses.front();
  std::printf(
      "cross_start: at 0 the left ankle %.4f m right of the right one, %.4f m ahead; at "
      "the end %.4f m left of it; worst slide %.6f m\n",
      -side(p0), ahead(p0), side(f.poses.back()), worst);
}

}  // namespace
}  // namespace labansim
