// A quarter turn in the air during a jump landing at high level (examples/high_jump_turn.score:
// high_jump.score with a quarter turn clockwise over the flight [1, 2)), in numbers: the figure
// lands facing -90 degrees, on the balls of the feet (toe spheres on the floor, heels lifted), its
// toe spheres where the take-off's stood turned a quarter about the centre of gravity's vertical;
// nothing slides after the landing; the bones keep their lengths.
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

struct Toe {
  double toe = 0, heel = 0;  // the lowest points of the toe and of the heel sphere
  body::Vec3 floor{0.0};     // the toe sphere's floor point
};

// The heel sphere is the one nearest the ankle, the toe sphere the one farthest from it.
Toe toe_of(const network::FigureResult& f, const messages::PoseRecord& p, SegmentName foot,
           JointName ankle) {
  const testing::PoseGeometry g{f.standard, p};
  std::size_t heel = 0, toe = 0;
  for (std::size_t i = 0; i < g.spheres(foot); ++i) {
    const double d = glm::length(g.sphere(foot, i) - g.joint(ankle));
    if (d < glm::length(g.sphere(foot, heel) - g.joint(ankle))) heel = i;
    if (d > glm::length(g.sphere(foot, toe) - g.joint(ankle))) toe = i;
  }
  Toe t;
  t.toe = g.sphere(foot, toe).z - g.radius(foot, toe);
  t.heel = g.sphere(foot, heel).z - g.radius(foot, heel);
  t.floor = g.sphere(foot, toe);
  t.floor.z = 0;
  return t;
}

TEST(HighJumpTurn, TurnsAQuarterInTheAirAndLandsOnTheBallsOfTheFeet) {
  const auto r = testing::run_program(testing::read_example("high_jump_turn.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 20u);
  const auto& first = f.poses.front();
  const auto& last = f.poses.back();
  // The frames (25 a second) fall between the score's quarter seconds: the last before the
  // lift-off at 1 and the first after the landing at 2.
  const messages::PoseRecord* lift_p = &first;
  const messages::PoseRecord* landed_p = &last;
  for (const auto& p : f.poses) {
    if (p.time <= Rational(1)) lift_p = &p;
  }
  for (auto it = f.poses.rbegin(); it != f.poses.rend(); ++it) {
    if (it->time >= Rational(2)) landed_p = &*it;
  }
  const auto& lift = *lift_p;
  const auto& landed = *landed_p;
  // The facing: none up to the take-off, a quarter clockwise at the landing and after.
  EXPECT_NEAR(pelvis_yaw(lift), 0.0, 0.1);
  EXPECT_NEAR(pelvis_yaw(landed), -90.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(last), -90.0, 1.0);
  // The turn about the vertical through the centre of gravity at the lift-off: each toe sphere
  // lands where it stood turned a quarter about it.
  const body::Vec3 c = at(lift, JointName::center_of_gravity);
  const body::Mat3 q = body::rotation_about(body::Vec3(0, 0, 1), -body::kPi / 2);
  double worst_place = 0, lowest_heel = 1e9, worst_toe = 0;
  std::size_t after = 0;
  for (auto [foot, ankle, end] :
       {std::tuple{SegmentName::left_foot, JointName::left_ankle, JointName::left_end_of_foot},
        std::tuple{SegmentName::right_foot, JointName::right_ankle,
                   JointName::right_end_of_foot}}) {
    EXPECT_NEAR(foot_yaw(landed, ankle, end) - foot_yaw(first, ankle, end), -90.0, 1.0)
        << body::name(ankle);
    const body::Vec3 t0 = toe_of(f, first, foot, ankle).floor;
    const body::Vec3 expected = body::Vec3(c.x, c.y, 0) + q * (t0 - body::Vec3(c.x, c.y, 0));
    for (const auto& p : f.poses) {
      if (p.time < Rational(2)) continue;
      ++after;
      const Toe t = toe_of(f, p, foot, ankle);
      EXPECT_LT(std::abs(t.toe), 1e-3) << body::name(ankle) << " " << testing::to_double(p.time);
      EXPECT_GT(t.heel, 0.05) << body::name(ankle) << " " << testing::to_double(p.time);
      EXPECT_LT(glm::length(t.floor - expected), 1e-3)
          << body::name(ankle) << " " << testing::to_double(p.time);
      worst_place = std::max(worst_place, glm::length(t.floor - expected));
      worst_toe = std::max(worst_toe, std::abs(t.toe));
      lowest_heel = std::min(lowest_heel, t.heel);
    }
  }
  EXPECT_GT(after, 20u);  // 2 units of 1/4 s at 25 frames a second, two feet
  EXPECT_GT(testing::expect_no_slide(f), 40u);
  testing::expect_bone_lengths(f);
  std::printf(
      "high jump turn: pelvis %.3f deg at the landing, %.3f at the end; toe spheres within %.5f m "
      "of the floor and %.5f m of their turned take-off places; heels at least %.4f m up\n",
      pelvis_yaw(landed), pelvis_yaw(last), worst_toe, worst_place, lowest_heel);
}

}  // namespace
}  // namespace labansim
