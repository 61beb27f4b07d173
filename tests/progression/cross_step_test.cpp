// Cross steps (examples/cross_front.score, cross_behind.score): after two steps forward
// (backward), the left foot steps right-forward (right-backward) across the right foot. The
// ankles change sides, the crossing foot passes in front of (behind) the supporting one, the legs
// never meet, no supporting foot slides.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

body::Vec3 at(const monitor::PoseRecord& p, JointName j) {
  return p.joints[static_cast<std::size_t>(body::index(j))];
}

const monitor::PoseRecord& pose_at(const monitor::FigureResult& f, const Rational& t) {
  for (const auto& p : f.poses) {
    if (p.time == t) return p;
  }
  throw std::runtime_error("no pose");
}

bool left_leg(SegmentName s) {
  return s == SegmentName::left_thigh || s == SegmentName::left_shank ||
         s == SegmentName::left_foot;
}
bool right_leg(SegmentName s) {
  return s == SegmentName::right_thigh || s == SegmentName::right_shank ||
         s == SegmentName::right_foot;
}

void expect_cross(const std::string& score, double sense) {
  SCOPED_TRACE(score);
  const auto r = testing::run_program(testing::read_example(score));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 60u);
  // The stance does not turn: forward is +X, left +Y throughout.
  const auto side = [&](const monitor::PoseRecord& p) {
    return at(p, JointName::left_ankle).y - at(p, JointName::right_ankle).y;
  };
  const auto ahead = [&](const monitor::PoseRecord& p) {
    return sense * (at(p, JointName::left_ankle).x - at(p, JointName::right_ankle).x);
  };
  // Before the cross the left ankle is left of the right one by the standing width.
  EXPECT_GT(side(pose_at(f, Rational(2))), 0.15);
  // The left foot lands at 3 across: its ankle right of the right ankle, in front (behind).
  const auto& landed = pose_at(f, Rational(3));
  EXPECT_LT(side(landed), -0.02);
  EXPECT_GT(ahead(landed), 0.15);
  // The centre of gravity travelled right and forward (backward) during the cross.
  const body::Vec3 c2 = at(pose_at(f, Rational(2)), JointName::center_of_gravity);
  const body::Vec3 c3 = at(f.poses.back(), JointName::center_of_gravity);
  EXPECT_LT(c3.y - c2.y, -0.05);
  EXPECT_GT(sense * (c3.x - c2.x), 0.1);
  // The left ankle goes round the right leg on the crossing side: while it is level with the
  // right ankle (within 5 cm sideways) it is ahead of it (behind it) by more than 10 cm.
  for (const auto& p : f.poses) {
    if (p.time > Rational(2) && std::abs(side(p)) < 0.05) {
      EXPECT_GT(ahead(p), 0.1) << testing::to_double(p.time);
    }
  }
  // The legs never meet (the report's collisions).
  std::size_t leg_collisions = 0;
  for (const auto& p : f.poses) {
    for (const auto& c : p.collisions) {
      if ((left_leg(c.a) && right_leg(c.b)) || (right_leg(c.a) && left_leg(c.b))) {
        ++leg_collisions;
        ADD_FAILURE() << "legs collide at " << testing::to_double(p.time) << " depth " << c.depth;
      }
    }
  }
  EXPECT_EQ(leg_collisions, 0u);
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 100u);
  testing::expect_bone_lengths(f);
}

TEST(CrossStep, TheLeftFootCrossesInFrontOfTheRight) { expect_cross("cross_front.score", 1.0); }

TEST(CrossStep, TheLeftFootCrossesBehindTheRight) { expect_cross("cross_behind.score", -1.0); }

}  // namespace
}  // namespace labansim
