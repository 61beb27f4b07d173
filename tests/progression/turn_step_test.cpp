// §6.1 a whole-body turn during a step (examples/turn_step.score): "swivels (with friction)
// unless a simultaneous step is called for". The step takes the quarter turn: the body turns
// over the supporting left foot while the right foot is in the air, the right foot lands turned.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::foot_yaw;
using testing::pelvis_yaw;
using testing::yaw_of;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;

using testing::pose_at;

TEST(TurnStep, AQuarterTurnDuringAForwardStepIsTakenByTheStep) {
  const auto r = testing::run_program(testing::read_example("turn_step.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 40u);
  const auto& first = f.poses.front();
  const auto& last = f.poses.back();
  // The scored facing: a quarter clockwise, within 1 degree, reached when the right foot lands.
  EXPECT_NEAR(pelvis_yaw(first), 0.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(1))), -90.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(last), -90.0, 1.0);
  // In double support (before the right foot lifts at 1/2) the body has not turned.
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(12, 25))), 0.0, 0.1);
  // Both feet end turned a quarter: the left pivoted on its contact, the right landed turned.
  const double l0 = foot_yaw(first, JointName::left_ankle, JointName::left_end_of_foot);
  const double r0 = foot_yaw(first, JointName::right_ankle, JointName::right_end_of_foot);
  const auto& landed = pose_at(f, Rational(1));
  EXPECT_NEAR(foot_yaw(landed, JointName::left_ankle, JointName::left_end_of_foot) - l0, -90.0,
              1.0);
  EXPECT_NEAR(foot_yaw(landed, JointName::right_ankle, JointName::right_end_of_foot) - r0, -90.0,
              1.0);
  // The left foot's contact centre stays where it was from the start to the landing.
  const testing::PoseGeometry g0{f.standard, first}, g1{f.standard, landed};
  EXPECT_LT(glm::length(testing::floor_centre(g1, SegmentName::left_foot) -
                        testing::floor_centre(g0, SegmentName::left_foot)),
            1e-3);
  // The second step goes forward in the new facing: toward -Y (the room's right), by more than
  // half a step length, and ends (§2.4, the last sign) over the right foot's contact area.
  const body::Vec3 c1 = at(landed, JointName::center_of_gravity);
  const body::Vec3 c2 = at(last, JointName::center_of_gravity);
  EXPECT_LT(c2.y - c1.y, -0.2);
  const body::Vec3 over = testing::floor_centre({f.standard, last}, SegmentName::right_foot);
  EXPECT_LT(glm::length(body::Vec3(c2.x, c2.y, 0.0) - over), 0.02);
  // No supporting foot slides; the left foot, while the body turns over it (1/2 to 1), turns
  // on the spot.
  double worst = 0;
  const std::size_t compared = testing::expect_no_slide(f, &worst, [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t > 0.5 && t <= 1.0;
  });
  EXPECT_GT(compared, 100u);
  testing::expect_bone_lengths(f);
  std::printf(
      "turn step: pelvis %.2f deg at 1, %.2f at the end; feet turned %.2f / %.2f deg; "
      "worst slide or pivot drift %.6f m over %zu comparisons\n",
      pelvis_yaw(landed), pelvis_yaw(last),
      foot_yaw(landed, JointName::left_ankle, JointName::left_end_of_foot) - l0,
      foot_yaw(landed, JointName::right_ankle, JointName::right_end_of_foot) - r0, worst, compared);
}

}  // namespace
}  // namespace labansim
