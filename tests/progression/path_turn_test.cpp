// A whole-body turn during a step under a shape path (examples/path_turn.score): chosen, the turn
// adds to the path's facing (docs/progression.md, "Turns during a step"). Four forward steps along
// a straight path with an eighth turn clockwise over the first unit (the right foot in the air
// from 1/2 to 1): the figure ends facing 45 degrees right of the path, the centre of gravity keeps
// to the path, the supporting foot pivots on its contact and no foot slides.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;
using testing::at;
using testing::foot_yaw;
using testing::pelvis_yaw;
using testing::pose_at;

TEST(PathTurn, ATurnDuringAStepUnderAPathAddsToThePathsFacing) {
  const auto r = testing::run_program(testing::read_example("path_turn.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 80u);
  const auto& first = f.poses.front();
  const auto& last = f.poses.back();
  // The path runs straight ahead (facing 0): no turn before the right foot lifts at 1/2, the
  // eighth turn reached at its landing, and the facing kept after it to the end.
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(12, 25))), 0.0, 0.1);
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(1))), -45.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(2))), -45.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(last), -45.0, 1.0);
  // Both feet end turned by the eighth (the left pivoted, the right landed so and the later
  // steps land in the body's facing).
  const double l0 = foot_yaw(first, JointName::left_ankle, JointName::left_end_of_foot);
  const double r0 = foot_yaw(first, JointName::right_ankle, JointName::right_end_of_foot);
  EXPECT_NEAR(foot_yaw(last, JointName::left_ankle, JointName::left_end_of_foot) - l0, -45.0, 1.0);
  EXPECT_NEAR(foot_yaw(last, JointName::right_ankle, JointName::right_end_of_foot) - r0, -45.0,
              1.0);
  // The centre of gravity keeps to the path (the room's X axis from its start) up to the last
  // step (§2.4: that one ends over its foot), and goes along it.
  const body::Vec3 c0 = at(first, JointName::center_of_gravity);
  double off = 0;
  for (const auto& p : f.poses) {
    if (p.time > Rational(3)) break;
    off = std::max(off, std::abs(at(p, JointName::center_of_gravity).y - c0.y));
  }
  EXPECT_LT(off, 0.02);
  const double gone = at(pose_at(f, Rational(3)), JointName::center_of_gravity).x - c0.x;
  EXPECT_GT(gone, 0.8);
  // The left foot, supporting while the body turns over it (1/2 to 1), turns on the spot; no
  // sphere of a supporting foot slides more than 1 mm otherwise.
  double worst = 0;
  const std::size_t compared = testing::expect_no_slide(f, &worst, [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t > 0.5 && t <= 1.0;
  });
  EXPECT_GT(compared, 200u);
  testing::expect_bone_lengths(f);
  std::printf(
      "path turn: pelvis %.3f deg at 1, %.3f at the end; feet turned %.3f / %.3f deg; centre of "
      "gravity within %.4f m of the path, %.3f m along it at 3; worst slide %.6f m over %zu\n",
      pelvis_yaw(pose_at(f, Rational(1))), pelvis_yaw(last),
      foot_yaw(last, JointName::left_ankle, JointName::left_end_of_foot) - l0,
      foot_yaw(last, JointName::right_ankle, JointName::right_end_of_foot) - r0, off, gone, worst,
      compared);
}

}  // namespace
}  // namespace labansim
