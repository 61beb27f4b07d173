// A jump landing at high level (examples/high_jump.score: both feet in place for one unit, a
// quarter-second flight, both land at 2 with `place high place` held for two units), in
// numbers: the feet land on the balls of the feet, heels lifted, toe spheres on the floor where
// they took off, and do not slide.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

const network::FigureResult& leaper() {
  static const auto r = testing::run_program(testing::read_example("high_jump.score"));
  return r.figures[0];
}

struct FootHeights {
  double toe = 0, heel = 0;   // the lowest points of the foremost and of the heel sphere
  body::Vec3 toe_floor{0.0};  // the toe sphere's floor point
};

// The heel sphere is the one whose centre is nearest the ankle, the toe sphere the one farthest
// from it.
FootHeights heights(const messages::PoseRecord& p, SegmentName foot, JointName ankle) {
  const testing::PoseGeometry g{leaper().standard, p};
  std::size_t heel = 0, toe = 0;
  for (std::size_t i = 0; i < g.spheres(foot); ++i) {
    const double d = glm::length(g.sphere(foot, i) - g.joint(ankle));
    if (d < glm::length(g.sphere(foot, heel) - g.joint(ankle))) heel = i;
    if (d > glm::length(g.sphere(foot, toe) - g.joint(ankle))) toe = i;
  }
  FootHeights h;
  h.toe = g.sphere(foot, toe).z - g.radius(foot, toe);
  h.heel = g.sphere(foot, heel).z - g.radius(foot, heel);
  h.toe_floor = g.sphere(foot, toe);
  h.toe_floor.z = 0;
  return h;
}

TEST(HighJump, LandsOnTheBallsOfTheFeetWhereItTookOff) {
  const auto& f = leaper();
  ASSERT_GT(f.poses.size(), 20u);
  const auto& p0 = f.poses.front();
  std::size_t after = 0;
  double lowest_heel = 1e9;
  for (const auto& p : f.poses) {
    const bool flying = p.time > Rational(1) && p.time < Rational(2);
    if (flying) {
      EXPECT_TRUE(p.supports.empty()) << testing::to_double(p.time);
    }
    if (p.time < Rational(2)) continue;
    ++after;
    EXPECT_FALSE(p.supports.empty()) << testing::to_double(p.time);
    for (auto [foot, ankle] : {std::pair{SegmentName::left_foot, JointName::left_ankle},
                               std::pair{SegmentName::right_foot, JointName::right_ankle}}) {
      const FootHeights h = heights(p, foot, ankle), h0 = heights(p0, foot, ankle);
      EXPECT_LT(std::abs(h.toe), 1e-3) << body::name(ankle) << " " << testing::to_double(p.time);
      EXPECT_GT(h.heel, 0.05) << body::name(ankle) << " " << testing::to_double(p.time);
      EXPECT_LT(glm::length(h.toe_floor - h0.toe_floor), 1e-3) << body::name(ankle);
      lowest_heel = std::min(lowest_heel, h.heel);
    }
  }
  EXPECT_GT(after, 10u);  // 2 units of 1/4 s at 25 frames a second
  std::printf("high jump: heels at least %.4f m up after the landing\n", lowest_heel);
}

TEST(HighJump, TakesOffFromTheBallsOfTheFeet) {
  // The heels lift over the preparation phase (the last half of the take-off sign, §6.1
  // assumption 2), the toe spheres staying on the floor where they stood, so that at the lift-off
  // (1) the feet stand on their toes.
  const auto& f = leaper();
  const auto& p0 = f.poses.front();
  std::size_t frames = 0;
  double previous = -1;
  for (const auto& p : f.poses) {
    if (p.time > Rational(1)) break;
    for (auto [foot, ankle] : {std::pair{SegmentName::left_foot, JointName::left_ankle},
                               std::pair{SegmentName::right_foot, JointName::right_ankle}}) {
      const FootHeights h = heights(p, foot, ankle), h0 = heights(p0, foot, ankle);
      const double t = testing::to_double(p.time);
      EXPECT_LT(std::abs(h.toe), 1e-3) << body::name(ankle) << " " << t;
      EXPECT_LT(glm::length(h.toe_floor - h0.toe_floor), 1e-3) << body::name(ankle) << " " << t;
      if (p.time <= Rational(1, 2)) {
        EXPECT_LT(std::abs(h.heel), 1e-3) << body::name(ankle) << " " << t;  // flat
      }
      if (ankle == JointName::left_ankle && p.time >= Rational(1, 2)) {
        EXPECT_GE(h.heel, previous - 1e-6) << t;  // rising steadily
        previous = h.heel;
        ++frames;
      }
    }
  }
  EXPECT_GT(frames, 2u);
  EXPECT_GT(previous, 0.05);  // at the lift-off, the heel well up
}

TEST(HighJump, TheToesComeDownFirstAndNothingSlides) {
  const auto& f = leaper();
  // In the last half of the flight the feet point: each heel above its toe sphere by 3 cm or
  // more, so that the toes meet the floor first.
  for (const auto& p : f.poses) {
    if (p.time <= Rational(3, 2) || p.time >= Rational(2)) continue;
    for (auto [foot, ankle] : {std::pair{SegmentName::left_foot, JointName::left_ankle},
                               std::pair{SegmentName::right_foot, JointName::right_ankle}}) {
      const FootHeights h = heights(p, foot, ankle);
      EXPECT_GT(h.heel - h.toe, 0.03) << body::name(ankle) << " " << testing::to_double(p.time);
      EXPECT_GT(h.toe, -1e-3) << body::name(ankle) << " " << testing::to_double(p.time);
    }
  }
  EXPECT_GT(testing::expect_no_slide(f), 40u);
  testing::expect_bone_lengths(f);
}

}  // namespace
}  // namespace labansim
