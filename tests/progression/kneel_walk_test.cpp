// Kneeling in context (docs/progression.md, "Kneeling"): examples/kneel_after_walk.score (two
// steps of the §2.4 walk over [0, 2], a closing step of the left foot in place over [2, 3] that
// leaves the right foot free beside it, the right knee down over [3, 5], kneeling until 6, the
// right foot's sign rising over [6, 8]), run through the whole network.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kneel_checks.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;
using testing::at;
using testing::pose_at;
using testing::PoseGeometry;

TEST(KneelInContext, AfterAWalkDownAndBackUp) {
  const auto r = testing::run_program(testing::read_example("kneel_after_walk.score"));
  ASSERT_EQ(r.figures.size(), 1u);
  const auto& f = r.figures.front();
  using A = messages::GeneratedContact::Action;
  EXPECT_TRUE(testing::has_contact(f, A::make, JointName::right_knee, Rational(5)));
  EXPECT_TRUE(testing::has_contact(f, A::release, JointName::right_knee, Rational(6)));
  EXPECT_TRUE(testing::has_contact(f, A::make, JointName::right_ankle, Rational(8)));
  const auto& p3 = pose_at(f, Rational(3));
  const auto& p5 = pose_at(f, Rational(5));
  const auto& p8 = f.poses.back();
  // The walk carried the figure forward before the kneel (two steps of about 0.4 m or more).
  const auto& p0 = pose_at(f, Rational(0));
  EXPECT_GT(at(p3, JointName::center_hip).x - at(p0, JointName::center_hip).x, 0.4);
  // Kneeling, from 5 to 6: the left knee's and foot's lowest points on the floor (1 mm), the
  // knee under its hip (horizontally within 1 cm), the hips low, the right foot where the
  // closing step left it, the knee, the toes and the right foot supporting, the centre of
  // gravity over their polygon.
  double under = 0;
  for (const auto& p : f.poses) {
    if (p.time < Rational(5) || p.time > Rational(6)) continue;
    const PoseGeometry g{f.standard, p};
    const double time = messages::to_double(p.time);
    EXPECT_NEAR(testing::lowest(g, SegmentName::right_shank), 0.0, 1e-3) << time;
    EXPECT_NEAR(testing::lowest(g, SegmentName::right_foot), 0.0, 1e-3) << time;
    const body::Vec3 d = at(p, JointName::right_hip) - at(p, JointName::right_knee);
    under = std::max(under, std::hypot(d.x, d.y));
    EXPECT_LT(std::hypot(d.x, d.y), 1e-2) << time;
    EXPECT_TRUE(testing::supports_with(p, "right_knee:knee")) << time;
    EXPECT_TRUE(testing::supports_with(p, "right_ankle:")) << time;
    EXPECT_TRUE(testing::supports_with(p, "left_ankle:")) << time;
    EXPECT_TRUE(testing::balanced(p)) << time;
  }
  EXPECT_LT(at(p5, JointName::center_hip).z, 0.6 * at(p3, JointName::center_hip).z);
  EXPECT_LT(glm::length(at(p5, JointName::left_ankle) - at(p3, JointName::left_ankle)), 1e-3);
  // Standing again at 8 where the closing step stood: the hips at their height (1 cm), the
  // right foot set down flat beside the left one (as far forward, 1 cm), under its hip (1 cm),
  // at the left ankle's height (1 mm), both feet supporting, the centre of gravity over them
  // within 1 cm (it was over the left foot after the closing step).
  EXPECT_EQ(p8.time, Rational(8));
  EXPECT_NEAR(at(p8, JointName::center_hip).z, at(p3, JointName::center_hip).z, 1e-2);
  EXPECT_NEAR(at(p8, JointName::right_ankle).x, at(p8, JointName::left_ankle).x, 1e-2);
  EXPECT_NEAR(at(p8, JointName::right_ankle).y, at(p8, JointName::right_hip).y, 1e-2);
  EXPECT_NEAR(at(p8, JointName::right_ankle).z, at(p8, JointName::left_ankle).z, 1e-3);
  EXPECT_LT(glm::length(at(p8, JointName::left_ankle) - at(p3, JointName::left_ankle)), 1e-3);
  EXPECT_TRUE(testing::supports_with(p8, "right_ankle:"));
  EXPECT_TRUE(testing::supports_with(p8, "left_ankle:"));
  EXPECT_FALSE(testing::supports_with(p8, "right_knee:"));
  EXPECT_LT(testing::outside_support(p8), 1e-2);
  // No supporting sphere slides more than 1 mm between frames (the feet's, the kneeling shank's
  // and foot's), nothing below the floor, the bones constant.
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 100u);
  EXPECT_GT(testing::expect_knee_no_slide(f, "right_knee:", SegmentName::right_shank,
                                          SegmentName::right_foot, worst),
            10u);
  // From the kneel's start (the closing step's free foot dips 4 mm below the floor at 2.52,
  // before it: support_movements.cpp, not the kneel's).
  const double floor = testing::expect_above_floor(f, Rational(3));
  testing::expect_legs_never_meet(f);
  testing::expect_bone_lengths(f);
  std::printf(
      "kneel after a walk: hips %.3f m -> %.3f m high, knee %.4f m off its hip, worst "
      "slide %.3f mm, lowest point %.4f mm, centre of gravity off its support %.1f mm at 5\n",
      at(p3, JointName::center_hip).z, at(p5, JointName::center_hip).z, under, worst * 1e3,
      floor * 1e3, testing::outside_support(p5) * 1e3);
}

}  // namespace
}  // namespace labansim
