// Turns that are not the whole body's turn on the floor: a revolution of a lifted foot
// (examples/lifted_foot_turn.score: a leg gesture, the body does not turn) and a whole-body
// revolution during a jump's flight (examples/jump_turn.score: the body turns in the air and
// lands facing the new direction). docs/progression.md, "Revolution of a lifted foot" and
// "Turns in the air".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;
using testing::pose_at;

double yaw_of(const messages::PoseRecord& p, SegmentName s, int axis) {
  const body::Mat3& m = p.crosses[static_cast<std::size_t>(body::index(s))];
  return std::atan2(m[axis].y, m[axis].x) / body::kDegree;
}
double pelvis_yaw(const messages::PoseRecord& p) { return yaw_of(p, SegmentName::pelvis, 0); }
// A foot's Z runs from the ankle toward the toes.
double foot_yaw(const messages::PoseRecord& p, SegmentName foot) { return yaw_of(p, foot, 2); }

// The first recorded pose at or after t (frames fall on the frame rate, not on every unit).
const messages::PoseRecord& pose_from(const network::FigureResult& f, const Rational& t) {
  for (const auto& p : f.poses) {
    if (p.time >= t) return p;
  }
  return f.poses.back();
}

std::string slurp_example(const std::string& name) {
  std::ifstream in(std::string(LABANSIM_SOURCE_DIR) + "/examples/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_lifted_foot_turns(const network::FigureResult& f, const char* where) {
  SCOPED_TRACE(where);
  const auto& p2 = pose_at(f, Rational(2));
  const auto& p3 = pose_at(f, Rational(3));
  // The left foot turns counterclockwise a sixteenth of a turn (22.5°) over [2, 3]...
  const double turned = foot_yaw(p3, SegmentName::left_foot) - foot_yaw(p2, SegmentName::left_foot);
  EXPECT_NEAR(turned, 22.5, 1.0);
  // ... the body does not turn, the right foot (supporting) does not turn and does not slide,
  // the left foot stays in the air.
  EXPECT_NEAR(pelvis_yaw(p3), pelvis_yaw(p2), 0.1);
  EXPECT_NEAR(foot_yaw(p3, SegmentName::right_foot), foot_yaw(p2, SegmentName::right_foot), 0.1);
  const double stand = at(f.poses.front(), JointName::left_ankle).z;  // flat, in front at 0
  double lowest = 1e9;
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    lowest = std::min(lowest, at(p, JointName::left_ankle).z - stand);
    for (const auto& s : p.supports) EXPECT_EQ(s.rfind("left_ankle", 0), std::string::npos);
  }
  EXPECT_GT(lowest, 0.02);
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 50u);
  testing::expect_bone_lengths(f);
  std::printf(
      "%s: the left foot turned %.3f deg, the pelvis %.4f deg; left ankle >= %.4f m up; "
      "worst slide %.6f m\n",
      where, turned, pelvis_yaw(p3) - pelvis_yaw(p2), lowest, worst);
}

TEST(LiftedFootTurn, ARevolutionOfALiftedFootInTheProgressionTurnsTheLegNotTheBody) {
  const auto r = testing::run_program(testing::read_example("lifted_foot_turn.score"));
  ASSERT_EQ(r.figures.size(), 1u);
  expect_lifted_foot_turns(r.figures[0], "progression");
}

TEST(LiftedFootTurn, TheSameRevolutionInTheLegsStreamDoesTheSame) {
  // The revolution moved from the progression stream to the left ankle's own stream (after a
  // rest of two units): the same gesture.
  std::string text = slurp_example("lifted_foot_turn.score");
  const std::string rev =
      "revolution 1 proximal left hip axis place high place counterclockwise 1/16 from current "
      "rotate";
  const auto block = text.find("    agent left ankle start 2 {");
  ASSERT_NE(block, std::string::npos);
  const auto close = text.find("    }\n", block);
  text.erase(block, close + 6 - block);
  text.insert(text.find("  progression {"),
              "  stream left ankle {\n    null 2\n    " + rev + "\n  }\n\n");
  auto p = notation::read_score(text, "lifted_foot_turn (leg's stream)");
  ASSERT_TRUE(p.has_value());
  const auto r = testing::run_program(p.value());
  ASSERT_EQ(r.figures.size(), 1u);
  expect_lifted_foot_turns(r.figures[0], "leg's stream");
}

TEST(JumpTurn, TheBodyTurnsAQuarterInTheAirAndLandsFacingRight) {
  const auto r = testing::run_program(testing::read_example("jump_turn.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 10u);
  // No turn before the take-off at 1; the whole quarter turn (clockwise: -90°) in the air.
  for (const auto& p : f.poses) {
    if (p.time <= Rational(1)) {  // the take-off
      EXPECT_NEAR(pelvis_yaw(p), 0.0, 0.1) << testing::to_double(p.time);
    }
    if (p.time > Rational(1) && p.time < Rational(2)) {
      EXPECT_TRUE(p.supports.empty());
    }
  }
  const auto& land = pose_from(f, Rational(2));
  EXPECT_NEAR(pelvis_yaw(land), -90.0, 1.0);
  EXPECT_NEAR(pelvis_yaw(f.poses.back()), -90.0, 1.0);
  // Half way through the flight, half the turn (the cycles in the air share it evenly).
  const auto& mid = pose_from(f, Rational(3, 2));
  EXPECT_NEAR(pelvis_yaw(mid), -90.0 * testing::to_double(mid.time - Rational(1)), 1.0);
  // The feet land turned with the body, flat, both supporting, the centre of gravity over
  // where it took off (the turn is about its vertical).
  for (SegmentName foot : {SegmentName::left_foot, SegmentName::right_foot}) {
    EXPECT_NEAR(foot_yaw(land, foot), -90.0, 1.0) << body::name(foot);
    EXPECT_NEAR(foot_yaw(f.poses.back(), foot), -90.0, 1.0) << body::name(foot);
  }
  EXPECT_EQ(f.poses.back().supports.size(), f.poses.front().supports.size());
  // In the air the centre of gravity keeps its vertical (a jump in place; the turn is about it).
  const body::Vec3 c1 = at(pose_from(f, Rational(1)), JointName::center_of_gravity);
  double drift = 0;
  for (const auto& p : f.poses) {
    if (p.time <= Rational(1) || p.time >= Rational(2)) continue;
    const body::Vec3 c = at(p, JointName::center_of_gravity);
    drift = std::max(drift, glm::length(body::Vec3(c.x - c1.x, c.y - c1.y, 0.0)));
  }
  EXPECT_LT(drift, 1e-3);
  // The left foot lands at the body's left, now +X (facing -Y).
  EXPECT_GT(at(land, JointName::left_ankle).x - at(land, JointName::right_ankle).x, 0.1);
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 20u);
  testing::expect_bone_lengths(f);
  std::printf(
      "jump_turn: pelvis %.3f deg at the landing, %.3f at the end; feet %.3f / %.3f deg; "
      "centre of gravity within %.6f m of its vertical in the air; worst slide %.6f m\n",
      pelvis_yaw(land), pelvis_yaw(f.poses.back()), foot_yaw(land, SegmentName::left_foot),
      foot_yaw(land, SegmentName::right_foot), drift, worst);
}

}  // namespace
}  // namespace labansim
