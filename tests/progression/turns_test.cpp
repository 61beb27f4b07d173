// §6.1 whole-body orientation changes through the whole network: a facing sign of the whole
// body (examples/facing_turn.score) and a revolution of a support joint, a pivot
// (examples/pivot.score).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::pelvis_yaw;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;

// The centre of a foot's contact area as the processor reads it: the mean of the floor points
// below its spheres.
body::Vec3 contact_centre(const network::FigureResult& f, const messages::PoseRecord& p,
                          SegmentName foot) {
  const testing::PoseGeometry g{f.standard, p};
  body::Vec3 sum(0.0);
  for (std::size_t k = 0; k < g.spheres(foot); ++k) {
    const body::Vec3 c = g.sphere(foot, k);
    sum += body::Vec3(c.x, c.y, 0.0);
  }
  return sum / static_cast<double>(g.spheres(foot));
}

TEST(FacingTurn, TheFrontOfTheBodyComesToFaceTheRightAQuarterTurnClockwise) {
  const auto r = testing::run_program(testing::read_example("facing_turn.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 2u);
  EXPECT_NEAR(pelvis_yaw(f.poses.front()), 0.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(f.poses.back()), -90.0, 1.0);
  // Over the sign's two units: half way at 1.
  for (const auto& p : f.poses) {
    if (p.time == Rational(1)) {
      EXPECT_NEAR(pelvis_yaw(p), -45.0, 1.0);
    }
  }
  // The feet swivel on the spot, flat on the floor.
  for (JointName a : {JointName::left_ankle, JointName::right_ankle}) {
    EXPECT_LT(glm::length(at(f.poses.back(), a) - at(f.poses.front(), a)), 0.25) << body::name(a);
    EXPECT_NEAR(at(f.poses.back(), a).z, at(f.poses.front(), a).z, 2e-3);
  }
  for (SegmentName foot : {SegmentName::left_foot, SegmentName::right_foot}) {
    const body::Vec3 c0 = contact_centre(f, f.poses.front(), foot);
    const body::Vec3 c1 = contact_centre(f, f.poses.back(), foot);
    EXPECT_LT(glm::length(c1 - c0), 0.01) << body::name(foot);
  }
  EXPECT_EQ(f.poses.back().supports.size(), f.poses.front().supports.size());
  testing::expect_bone_lengths(f);
}

TEST(Pivot, TheBodyTurnsAboutTheSupportingFootsContactCentre) {
  const auto r = testing::run_program(testing::read_example("pivot.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 2u);
  const body::Vec3 pivot = contact_centre(f, f.poses.front(), SegmentName::right_foot);
  const body::Vec3 left0 = contact_centre(f, f.poses.front(), SegmentName::left_foot);
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    EXPECT_LT(glm::length(contact_centre(f, p, SegmentName::right_foot) - pivot), 1e-3) << t;
    // The left foot is carried round the pivot at its distance.
    EXPECT_NEAR(glm::length(contact_centre(f, p, SegmentName::left_foot) - pivot),
                glm::length(left0 - pivot), 1e-3)
        << t;
    EXPECT_NEAR(at(p, JointName::right_ankle).z, at(f.poses.front(), JointName::right_ankle).z,
                1e-6)
        << t;
  }
  EXPECT_NEAR(pelvis_yaw(f.poses.back()) - pelvis_yaw(f.poses.front()), -90.0, 1.0);
  // The left foot ends a quarter turn round the pivot: from the body's left to its front.
  const body::Vec3 l1 = contact_centre(f, f.poses.back(), SegmentName::left_foot) - pivot;
  const body::Vec3 l0 = left0 - pivot;
  EXPECT_NEAR(std::atan2(l1.y, l1.x) - std::atan2(l0.y, l0.x), -body::kPi / 2, 1e-2);
  testing::expect_bone_lengths(f);
}

}  // namespace
}  // namespace labansim
