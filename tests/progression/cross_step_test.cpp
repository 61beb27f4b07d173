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

using testing::at;

using testing::pose_at;

// The crossing foot's toe sphere is checked every frame from its landing on: on the floor within
// 1 mm and within 1 mm of its landing floor point (issue #5's rule; docs/progression.md).
void expect_cross(const std::string& score, double sense) {
  SCOPED_TRACE(score);
  const auto r = testing::run_program(testing::read_example(score));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 60u);
  // The stance does not turn: forward is +X, left +Y throughout.
  const auto side = [&](const messages::PoseRecord& p) {
    return at(p, JointName::left_ankle).y - at(p, JointName::right_ankle).y;
  };
  const auto ahead = [&](const messages::PoseRecord& p) {
    return sense * (at(p, JointName::left_ankle).x - at(p, JointName::right_ankle).x);
  };
  // Before the cross (its foot lifts at 3/2) the left ankle is left of the right one by the
  // standing width.
  EXPECT_GT(side(pose_at(f, Rational(37, 25))), 0.15);
  // The left foot lands at 2 (the cross sign's start) across: its ankle right of the right
  // ankle, in front (behind) of it by more than 15 cm; so it stays.
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    EXPECT_LT(side(p), -0.02) << testing::to_double(p.time);
    EXPECT_GT(ahead(p), 0.15) << testing::to_double(p.time);
  }
  // The centre of gravity travels right and forward (backward) during the cross, over the
  // crossed foot at the end (§2.4: the last sign).
  const body::Vec3 c2 = at(pose_at(f, Rational(2)), JointName::center_of_gravity);
  const body::Vec3 c3 = at(f.poses.back(), JointName::center_of_gravity);
  EXPECT_LT(c3.y - c2.y, -0.1);
  EXPECT_GT(sense * (c3.x - c2.x), 0.1);
  const body::Vec3 over =
      testing::floor_centre({f.standard, f.poses.back()}, SegmentName::left_foot);
  EXPECT_LT(glm::length(body::Vec3(c3.x, c3.y, 0.0) - over), 0.02);
  // The left ankle goes round the right leg on the crossing side: while it is level with the
  // right ankle (within 5 cm sideways) it is ahead of it (behind it) by more than 10 cm.
  for (const auto& p : f.poses) {
    if (p.time > Rational(2) && std::abs(side(p)) < 0.05) {
      EXPECT_GT(ahead(p), 0.1) << testing::to_double(p.time);
    }
  }
  // The legs never meet (the report's collisions).
  testing::expect_legs_never_meet(f);
  // No supporting foot slides (issue #5: not by more than 1 mm) but the crossing foot from its
  // landing on: it lands on the ball of the foot and lowers its heel over its sign about its toe
  // sphere (docs/progression.md, "Cross steps"), checked below by its toe sphere.
  const auto crossing = [&](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t >= 2.0;
  };
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst, {}, crossing), 100u);
  // The crossing foot too, with every touching sphere (on its ball only the toe sphere, which it
  // rolls and pivots about; flat again at the end).
  double worst_all = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst_all), 100u);
  const testing::PoseGeometry land{f.standard, pose_at(f, Rational(2))};
  std::size_t toe = 0;
  for (std::size_t i = 0; i < land.spheres(SegmentName::left_foot); ++i) {
    const auto d = [&](std::size_t k) {
      return glm::length(land.sphere(SegmentName::left_foot, k) -
                         land.joint(JointName::left_ankle));
    };
    if (d(i) > d(toe)) toe = i;
  }
  const body::Vec3 toe0 = land.sphere(SegmentName::left_foot, toe);
  double toe_drift = 0, toe_lift = 0;
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    const body::Vec3 c = testing::PoseGeometry{f.standard, p}.sphere(SegmentName::left_foot, toe);
    toe_drift = std::max(toe_drift, glm::length(body::Vec3(c.x - toe0.x, c.y - toe0.y, 0.0)));
    toe_lift = std::max(toe_lift, std::abs(c.z - land.radius(SegmentName::left_foot, toe)));
  }
  // Issue #5's rule (in front 1.29 mm before the landing's foot turn; behind 19.0 mm before
  // the pivot on the ball of the foot).
  EXPECT_LT(toe_drift, 1e-3);
  EXPECT_LT(toe_lift, 1e-3);
  testing::expect_bone_lengths(f);
  const auto& end = f.poses.back();
  std::printf(
      "%s: at 2 the left ankle %.4f m right of the right one, at the end %.4f, %.4f m "
      "%s; worst slide %.6f m (%.6f m with the crossing foot), the crossing toe sphere moved %.6f "
      "m, "
      "off the floor %.6f m\n",
      score.c_str(), -side(pose_at(f, Rational(2))), -side(end), ahead(end),
      sense > 0 ? "ahead" : "behind", worst, worst_all, toe_drift, toe_lift);
}

TEST(CrossStep, TheLeftFootCrossesInFrontOfTheRight) { expect_cross("cross_front.score", 1.0); }

TEST(CrossStep, TheLeftFootCrossesBehindTheRight) { expect_cross("cross_behind.score", -1.0); }

}  // namespace
}  // namespace labansim
