// The step after a cross behind (examples/uncross_behind.score: after cross_behind.score's cross,
// the right foot steps right-backward back to its own side). docs/progression.md, "Cross steps".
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

TEST(UncrossBehind, AfterACrossBehindTheRightFootGoesRoundInFrontToItsOwnSide) {
  const auto r = testing::run_program(testing::read_example("uncross_behind.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 80u);
  for (const auto& p : f.poses) {
    // Crossed behind from the landing at 2 until the right foot lifts at 5/2: the left ankle
    // right of the right one and behind it by more than 15 cm.
    if (p.time >= Rational(2) && p.time <= Rational(5, 2)) {
      EXPECT_LT(side(p), -0.02) << testing::to_double(p.time);
      EXPECT_LT(ahead(p), -0.15) << testing::to_double(p.time);
    }
    // Open again from the right foot's landing at 3 on: the left ankle left of the right one
    // by more than 10 cm.
    if (p.time >= Rational(3)) {
      EXPECT_GT(side(p), 0.10) << testing::to_double(p.time);
    }
    // Going round the crossed foot in front of it: while level with it sideways (within 5 cm)
    // the right ankle is ahead of the left one by more than 10 cm.
    if (p.time > Rational(5, 2) && p.time < Rational(3) && std::abs(side(p)) < 0.05) {
      EXPECT_LT(ahead(p), -0.10) << testing::to_double(p.time);
    }
  }
  testing::expect_legs_never_meet(f);
  // The last sign brings the centre of gravity over the right foot (§2.4).
  const body::Vec3 c = at(f.poses.back(), JointName::center_of_gravity);
  const body::Vec3 over =
      testing::floor_centre({f.standard, f.poses.back()}, SegmentName::right_foot);
  const double off = glm::length(body::Vec3(c.x, c.y, 0.0) - over);
  EXPECT_LT(off, 0.02);
  // No supporting foot slides by more than 1 mm between frames, the crossed one included (it
  // pivots and rolls on its toe sphere, the only one on the floor, then stands flat).
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 150u);
  testing::expect_bone_lengths(f);
  const auto& end = f.poses.back();
  std::printf(
      "uncross_behind: at 2.48 the left ankle %.4f m right of the right one, %.4f m behind; at "
      "the end %.4f m left of it, %.4f m ahead; centre of gravity %.4f m off the right foot's "
      "contact centre; worst slide %.6f m\n",
      -side(pose_at(f, Rational(62, 25))), -ahead(pose_at(f, Rational(62, 25))), side(end),
      ahead(end), off, worst);
}

}  // namespace
}  // namespace labansim
