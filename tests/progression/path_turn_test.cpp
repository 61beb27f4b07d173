// A whole-body turn during a step under a shape path (examples/path_turn.score): chosen, the turn
// adds to the path's facing (docs/progression.md, "Turns during a step"). Four forward steps along
// a straight path with a sixteenth turn clockwise over the first unit (the right foot in the air
// from 1/2 to 1): the figure ends facing 22.5 degrees right of the path, the centre of gravity
// keeps to the path, the supporting foot pivots on its contact and no foot slides.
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
  // sixteenth turn reached at its landing, and the facing kept after it to the end.
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(12, 25))), 0.0, 0.1);
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(1))), -22.5, 1.0);
  EXPECT_NEAR(pelvis_yaw(pose_at(f, Rational(2))), -22.5, 1.0);
  EXPECT_NEAR(pelvis_yaw(last), -22.5, 1.0);
  // Both feet turned by the sixteenth when the last step begins (the left pivoted, the right landed
  // so; the left foot lands at 2 in the body's facing).
  const double l0 = foot_yaw(first, JointName::left_ankle, JointName::left_end_of_foot);
  const double r0 = foot_yaw(first, JointName::right_ankle, JointName::right_end_of_foot);
  const auto& third = pose_at(f, Rational(3));
  const double lt = foot_yaw(third, JointName::left_ankle, JointName::left_end_of_foot) - l0;
  const double rt = foot_yaw(third, JointName::right_ankle, JointName::right_end_of_foot) - r0;
  EXPECT_NEAR(lt, -22.5, 1.0);
  EXPECT_NEAR(rt, -22.5, 1.0);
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
  // The left foot, supporting while the body turns over it (1/2 to 1), turns on the spot: flat,
  // the centre of its spheres' floor points stays; rolled onto its toes (at the end of the step),
  // its toe sphere's floor point. No sphere of a supporting foot slides more than 1 mm otherwise.
  auto pivoting = [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t > 0.5 && t <= 1.0;
  };
  double worst = 0, worst_pivot = 0;
  std::size_t pivots = 0;
  for (std::size_t k = 1; k < f.poses.size(); ++k) {
    if (!pivoting(SegmentName::left_foot, testing::to_double(f.poses[k].time))) continue;
    const testing::PoseGeometry g0{f.standard, f.poses[k - 1]}, g1{f.standard, f.poses[k]};
    bool flat = true;
    std::size_t toe = 0;
    for (std::size_t i = 0; i < g1.spheres(SegmentName::left_foot); ++i) {
      flat = flat &&
             g1.sphere(SegmentName::left_foot, i).z - g1.radius(SegmentName::left_foot, i) < 1e-3;
      if (f.standard.segment(SegmentName::left_foot).surface[i].origin.z >
          f.standard.segment(SegmentName::left_foot).surface[toe].origin.z)
        toe = i;
    }
    auto floor = [](body::Vec3 v) { return body::Vec3(v.x, v.y, 0.0); };
    const double moved = flat ? glm::length(testing::floor_centre(g1, SegmentName::left_foot) -
                                            testing::floor_centre(g0, SegmentName::left_foot))
                              : glm::length(floor(g1.sphere(SegmentName::left_foot, toe)) -
                                            floor(g0.sphere(SegmentName::left_foot, toe)));
    EXPECT_LT(moved, 1e-3) << (flat ? "flat" : "on its toes") << " at "
                           << testing::to_double(f.poses[k].time);
    worst_pivot = std::max(worst_pivot, moved);
    ++pivots;
  }
  EXPECT_GT(pivots, 10u);
  const std::size_t compared = testing::expect_no_slide(f, &worst, {}, pivoting);
  EXPECT_GT(compared, 200u);
  testing::expect_bone_lengths(f);
  std::printf(
      "path turn: pelvis %.3f deg at 1, %.3f at the end; feet turned %.3f / %.3f deg; centre of "
      "gravity within %.4f m of the path, %.3f m along it at 3; pivot drift %.6f m; worst slide "
      "%.6f m over %zu\n",
      pelvis_yaw(pose_at(f, Rational(1))), pelvis_yaw(last), lt, rt, off, gone, worst_pivot, worst,
      compared);
}

}  // namespace
}  // namespace labansim
