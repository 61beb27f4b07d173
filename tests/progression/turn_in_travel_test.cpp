// Turns during travelling and stepping (docs/progression.md, "Turns in the air", "Revolution of a
// lifted foot", "Turns during a step"): a quarter turn in the air during a travelling jump
// (examples/jump_turn_travel.score).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "progression/progression_processor.hpp"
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

TEST(TurnInTravel, AQuarterTurnInTheAirOfATravellingJumpLandsFacingRightOneStepAhead) {
  const auto r = testing::run_program(testing::read_example("jump_turn_travel.score"));
  const auto& f = r.figures[0];
  const auto& lift = pose_at(f, Rational(1));
  const auto& land = pose_at(f, Rational(2));
  const body::Vec3 c0 = at(lift, JointName::center_of_gravity);
  const double T = 0.25;  // seconds: one unit of 1/4 s
  const double L =
      progression::ProgressionOptions{}.step_fraction * f.standard.position(JointName::left_hip).z;
  double worst_path = 0, worst_yaw = 0;
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    EXPECT_EQ(p.supports.empty(), p.time >= Rational(1) && p.time < Rational(2)) << t;
    if (p.time <= Rational(1)) {
      EXPECT_NEAR(pelvis_yaw(p), 0.0, 0.1) << t;
      continue;
    }
    if (p.time > Rational(2)) continue;
    // The centre of gravity on its ballistic path, the turn notwithstanding: forward (the
    // stance at the take-off) L tau / T, up g tau (T - tau) / 2.
    const double tau = (t - 1) * T;
    const body::Vec3 c = at(p, JointName::center_of_gravity);
    const body::Vec3 want = c0 + body::Vec3(L * tau / T, 0.0, 9.81 * tau * (T - tau) / 2);
    worst_path = std::max(worst_path, glm::length(c - want));
    EXPECT_LT(glm::length(c - want), 1e-3) << t;
    // The turn in proportion to the time flown.
    const double yaw_err = std::abs(pelvis_yaw(p) - (-90.0 * (t - 1)));
    worst_yaw = std::max(worst_yaw, yaw_err);
    EXPECT_LT(yaw_err, 1.0) << t;
  }
  // Landed facing right (-Y) within 1 degree, and so at the end.
  EXPECT_NEAR(pelvis_yaw(land), -90.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(f.poses.back()), -90.0, 1.0);
  // Each foot lands where the travel says: its take-off offset from the centre of gravity
  // turned a quarter clockwise, from the centre of gravity carried L forward; on the floor.
  const body::Mat3 q = body::rotation_about(body::Vec3(0, 0, 1), -body::kPi / 2);
  double worst_foot = 0;
  for (JointName a : {JointName::left_ankle, JointName::right_ankle}) {
    const body::Vec3 off = at(lift, a) - c0;
    const body::Vec3 want = c0 + body::Vec3(L, 0, 0) + q * body::Vec3(off.x, off.y, 0.0);
    const body::Vec3 got = at(land, a);
    const double d = glm::length(body::Vec3(got.x - want.x, got.y - want.y, 0.0));
    worst_foot = std::max(worst_foot, d);
    EXPECT_LT(d, 1e-3) << body::name(a);
    EXPECT_NEAR(got.z, at(lift, a).z, 1e-3) << body::name(a);
  }
  // The left foot at the body's new left (+X).
  EXPECT_GT(at(land, JointName::left_ankle).x - at(land, JointName::right_ankle).x, 0.1);
  EXPECT_GT(testing::expect_no_slide(f), 50u);
  testing::expect_bone_lengths(f);
  std::printf(
      "jump_turn_travel: pelvis %.3f deg at the landing; centre of gravity off its ballistic "
      "path %.6f m at worst, yaw off %.3f deg; feet off their landing %.6f m\n",
      pelvis_yaw(land), worst_path, worst_yaw, worst_foot);
}

}  // namespace
}  // namespace labansim
