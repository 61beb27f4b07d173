// A pivot of the supporting foot while the other foot steps (examples/pivot_step.score; docs/
// progression.md, "Turns during a step"): the walk's two steps with a revolution of the left
// ankle, an eighth clockwise, beside its support sign over the right foot's swing [1/2, 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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

TEST(PivotStep, TheSupportingFootPivotsAnEighthWhileTheOtherSwingsAndLandsTurned) {
  const auto r = testing::run_program(testing::read_example("pivot_step.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 40u);
  const auto& first = f.poses.front();
  const auto& landed = pose_at(f, Rational(1));
  // No turn before the swing; -45 degrees, evenly over the swing; held after.
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    EXPECT_NEAR(pelvis_yaw(p), -45.0 * std::clamp((t - 0.5) / 0.5, 0.0, 1.0), 1.0) << t;
  }
  EXPECT_NEAR(pelvis_yaw(f.poses.back()), -45.0, 1.0);
  // The left foot pivoted on its contact centre (within 1 mm from the start to the landing),
  // turned -45; the right foot landed turned -45.
  const testing::PoseGeometry g0{f.standard, first}, g1{f.standard, landed};
  const double drift = glm::length(testing::floor_centre(g1, SegmentName::left_foot) -
                                   testing::floor_centre(g0, SegmentName::left_foot));
  EXPECT_LT(drift, 1e-3);
  const double l0 = foot_yaw(first, JointName::left_ankle, JointName::left_end_of_foot);
  const double r0 = foot_yaw(first, JointName::right_ankle, JointName::right_end_of_foot);
  const double dl = foot_yaw(landed, JointName::left_ankle, JointName::left_end_of_foot) - l0;
  const double dr = foot_yaw(landed, JointName::right_ankle, JointName::right_end_of_foot) - r0;
  EXPECT_NEAR(dl, -45.0, 1.0);
  EXPECT_NEAR(dr, -45.0, 1.0);
  // The right foot lands where the walk's would, turned with the body about the left foot's
  // contact centre: half a step ahead of the centre of gravity in the new facing, at its own
  // side (right of the left foot across the new facing by the standing width, within 2 cm).
  const body::Vec3 fwd(std::cos(-body::kPi / 4), std::sin(-body::kPi / 4), 0.0);
  const body::Vec3 left(-fwd.y, fwd.x, 0.0);
  const body::Vec3 d = at(landed, JointName::right_ankle) - at(landed, JointName::left_ankle);
  EXPECT_GT(glm::dot(d, fwd), 0.15);
  EXPECT_LT(glm::dot(d, left), -0.13);
  // The second step goes forward in the new facing.
  const body::Vec3 c1 = at(landed, JointName::center_of_gravity);
  const body::Vec3 c2 = at(f.poses.back(), JointName::center_of_gravity);
  EXPECT_GT(glm::dot(c2 - c1, fwd), 0.1);
  testing::expect_legs_never_meet(f);
  // The pivoting foot keeps its contact centre within 1 mm between frames, the others slide no
  // sphere.
  const auto pivots = [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t > 0.5 && t <= 1.0;
  };
  double slide = 0;
  EXPECT_GT(testing::expect_no_slide(f, &slide, pivots), 50u);
  testing::expect_bone_lengths(f);
  std::printf(
      "pivot_step: pelvis %.3f deg at 1; left foot %.3f deg, contact centre %.6f m from its "
      "start; right foot landed %.3f deg, %.4f m ahead of the left ankle and %.4f m right in "
      "the new facing; worst slide %.6f m\n",
      pelvis_yaw(landed), dl, drift, dr, glm::dot(d, fwd), -glm::dot(d, left), slide);
}

}  // namespace
}  // namespace labansim
