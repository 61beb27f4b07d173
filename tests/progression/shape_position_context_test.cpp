// §6.1 whole-body shapes of the position kind in context (progression/shape_positions.cpp):
// after a whole-body turn, after a shape path with steps, after a twist of the hips, and
// refused with the reason when a whole-body turn overlaps it. In numbers: the ankles' places
// and the feet's yaw in the stance when the shape begins, the supports, the bones' lengths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "notation/score.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using messages::Rational;
using testing::at;
using testing::supports;
using testing::wrapped;

body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

network::FigureResult run_text(const std::string& blocks) {
  const std::string text =
      "seconds per time unit 1\nfigure d {\n  progression {\n" + blocks + "  }\n}\n";
  auto program = notation::read_score(text, "inline.score");
  EXPECT_TRUE(program) << (program ? "" : program.error().front().message);
  return testing::run_program(program.value()).figures[0];
}

const std::string kFirst =
    "      shape 2 proximal center hip path ((0, 0.06, 0), (0, -0.06, 0), (1, 1, 0), (1, -1, 0)) "
    "position\n";

std::string refusals(const network::FigureResult& f) {
  std::string why;
  for (const auto& e : f.events) {
    if (e.event.kind == messages::InstructionEvent::Kind::limit &&
        e.event.detail.find("is not assumed") != std::string::npos)
      why += e.event.detail + "\n";
  }
  return why;
}

// The turned-out first position reached at `end`, read in the stance whose forward heading is
// `facing` degrees: the right ankle 0.12 m to the right of the left within 1 mm, the feet
// turned out 45 degrees within 1 degree, both on the floor.
void expect_first_position(const network::FigureResult& f, const Rational& end, double facing,
                           bool legs_apart = true) {
  const auto& p = testing::pose_at(f, end);
  const double a = facing * body::kDegree;
  const body::Vec3 fwd(std::cos(a), std::sin(a), 0), left(-std::sin(a), std::cos(a), 0);
  const body::Vec3 d = flat(at(p, JointName::right_ankle) - at(p, JointName::left_ankle));
  EXPECT_NEAR(glm::dot(d, fwd), 0, 1e-3);
  EXPECT_NEAR(glm::dot(d, left), -0.12, 1e-3);
  const double ly = testing::foot_yaw(p, JointName::left_ankle, JointName::left_end_of_foot);
  const double ry = testing::foot_yaw(p, JointName::right_ankle, JointName::right_end_of_foot);
  EXPECT_NEAR(wrapped(ly - facing - 45), 0, 1);
  EXPECT_NEAR(wrapped(ry - facing + 45), 0, 1);
  EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"));
  EXPECT_EQ(refusals(f), "");
  testing::expect_bone_lengths(f);
  if (legs_apart) testing::expect_legs_never_meet(f);
}

// The deepest collision between the two legs in a frame (0 when apart).
double legs_depth(const messages::PoseRecord& p) {
  const auto leg = [](body::SegmentName s) {
    using body::SegmentName;
    return s == SegmentName::left_thigh || s == SegmentName::left_shank ||
                   s == SegmentName::left_foot
               ? 1
           : s == SegmentName::right_thigh || s == SegmentName::right_shank ||
                   s == SegmentName::right_foot
               ? 2
               : 0;
  };
  double depth = 0;
  for (const auto& c : p.collisions) {
    if (leg(c.a) * leg(c.b) == 2) depth = std::max(depth, c.depth);
  }
  return depth;
}

TEST(ShapePositionContext, AfterAWholeBodyTurn) {
  // A quarter turn clockwise on the spot over [0, 2), then the position over [2, 4): read in
  // the stance after the turn (facing the room's -Y).
  const auto f = run_text(
      "    agent whole body start 0 {\n"
      "      revolution 2 proximal center hip axis place high place clockwise 1/4 from current "
      "rotate\n" +
      kFirst + "    }\n");
  EXPECT_NEAR(testing::pelvis_yaw(testing::pose_at(f, Rational(2))), -90, 1);
  expect_first_position(f, Rational(4), testing::pelvis_yaw(testing::pose_at(f, Rational(2))),
                        false);
  // The quarter turn alone brings the legs together from 1.76 to its end (1.1 cm deep at 2: the
  // turn's, not the position's); the position's first quarter (the left foot's pivot on its
  // heel, the weight going over it) parts them: never deeper than in the turn, apart from 2.2.
  double in_turn = 0;
  for (const auto& p : f.poses) {
    if (p.time <= Rational(2)) in_turn = std::max(in_turn, legs_depth(p));
  }
  EXPECT_GT(in_turn, 0.005);
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    EXPECT_LE(legs_depth(p), in_turn + 1e-4) << "at " << messages::to_double(p.time);
    if (p.time >= Rational(11, 5)) {
      EXPECT_EQ(legs_depth(p), 0) << "at " << messages::to_double(p.time);
    }
  }
}
TEST(ShapePositionContext, AfterAShapePath) {
  // Two steps under a straight shape path of the centre of gravity over [0, 2), then the
  // position over [2, 4): the walk's freed foot is the one that moves.
  const auto f = run_text(
      "    agent whole body start 0 {\n"
      "      shape 2 proximal center hip path ((0, 0, 0), (0.3, 0, 0), (0.6, 0, 0)) movement\n" +
      kFirst +
      "    }\n"
      "    agent left ankle start 0 {\n"
      "      direction 1 place middle forward proximal left hip movement\n    }\n"
      "    agent right ankle start 1 {\n"
      "      direction 1 place middle forward proximal right hip movement\n    }\n");
  EXPECT_GT(at(testing::pose_at(f, Rational(2)), JointName::center_of_gravity).x, 0.3);
  expect_first_position(f, Rational(4), testing::pelvis_yaw(testing::pose_at(f, Rational(2))));
}

TEST(ShapePositionContext, AfterATwistOfTheHipsItIsRefusedWithTheReason) {
  // The hips twist 1/8 clockwise over [0, 1) and stay so; the position over [1, 3) is not
  // assumed (the whole body's cross is off the feet): reported once at 1, the feet stay.
  const auto f = run_text(
      "    agent center hip start 0 {\n"
      "      revolution 1 proximal center hip axis place high place clockwise 1/8 from current "
      "rotate\n    }\n"
      "    agent whole body start 1 {\n" +
      kFirst + "    }\n");
  EXPECT_NEAR(testing::pelvis_yaw(testing::pose_at(f, Rational(1))), -45, 1);
  const std::string why = refusals(f);
  EXPECT_NE(why.find("not assumed: a twist of the hips before it"), std::string::npos) << why;
  int reported = 0;
  for (const auto& e : f.events) {
    if (e.event.detail.find("is not assumed") == std::string::npos) continue;
    ++reported;
    EXPECT_EQ(e.time, Rational(1));
  }
  EXPECT_EQ(reported, 1);
  const auto& p0 = f.poses.front();
  for (const auto& p : f.poses) {
    EXPECT_LT(glm::length(at(p, JointName::left_ankle) - at(p0, JointName::left_ankle)), 1e-3);
    EXPECT_LT(glm::length(at(p, JointName::right_ankle) - at(p0, JointName::right_ankle)), 1e-3);
    EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"));
  }
  testing::expect_bone_lengths(f);
}

TEST(ShapePositionContext, DuringAWholeBodyTurnTheValidatorRefusesIt) {
  // The whole body's turn and its position shape are instructions of one agent: overlapping,
  // they are refused with the place of the later one.
  const std::string text =
      "seconds per time unit 1\nfigure d {\n  progression {\n"
      "    agent whole body start 0 {\n"
      "      revolution 2 proximal center hip axis place high place clockwise 1/4 from current "
      "rotate\n    }\n"
      "    agent whole body start 1 {\n" +
      kFirst + "    }\n  }\n}\n";
  auto program = notation::read_score(text, "inline.score");
  ASSERT_FALSE(program);
  const auto& d = program.error().front();
  EXPECT_EQ(d.message, "progression instructions of one agent overlap");
  EXPECT_EQ(d.file, "inline.score");
  EXPECT_GT(d.position.line, 0);
  EXPECT_GT(d.position.column, 0);
}

}  // namespace
}  // namespace labansim
