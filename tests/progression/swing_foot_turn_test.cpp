// A revolution of a lifted foot during its step's swing (examples/swing_foot_turn.score; docs/
// progression.md, "Revolution of a lifted foot"): the walk's first step with the right foot
// turned a sixteenth clockwise while it swings; it lands turned, where the walk's lands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::pelvis_yaw;
using testing::yaw_of;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;
using testing::pose_at;

double right_foot_yaw(const messages::PoseRecord& p) {
  return yaw_of(at(p, JointName::right_end_of_foot) - at(p, JointName::right_ankle));
}

TEST(SwingFootTurn, TheSwingingFootTurnsBySignsAmountAndLandsWherePlanned) {
  const auto r = testing::run_program(testing::read_example("swing_foot_turn.score"));
  const auto& f = r.figures[0];
  const auto w = testing::run_program(testing::read_example("walk.score"));
  const auto& walk = w.figures[0];
  ASSERT_GT(f.poses.size(), 40u);
  const double y0 = right_foot_yaw(f.poses.front());
  double worst = 0;
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    EXPECT_NEAR(pelvis_yaw(p), 0.0, 0.1) << t;  // the body does not turn
    // -22.5 degrees over the swing [1/2, 1), evenly, then held.
    const double want = -22.5 * std::clamp((t - 0.5) / 0.5, 0.0, 1.0);
    worst = std::max(worst, std::abs(right_foot_yaw(p) - y0 - want));
    EXPECT_NEAR(right_foot_yaw(p) - y0, want, 1.0) << t;
  }
  // It lands where the walk's right foot lands (the same plan) within 1 cm, on the floor.
  const body::Vec3 a = at(pose_at(f, Rational(1)), JointName::right_ankle);
  const body::Vec3 b = at(pose_at(walk, Rational(1)), JointName::right_ankle);
  EXPECT_LT(glm::length(a - b), 0.01);
  testing::expect_legs_never_meet(f);
  double slide = 0;
  EXPECT_GT(testing::expect_no_slide(f, &slide), 50u);
  testing::expect_bone_lengths(f);
  std::printf(
      "swing_foot_turn: right foot %.3f deg at the landing (worst %.3f deg off the even turn); "
      "landed %.4f m from the walk's landing; worst slide %.6f m\n",
      right_foot_yaw(pose_at(f, Rational(1))) - y0, worst, glm::length(a - b), slide);
}

}  // namespace
}  // namespace labansim
