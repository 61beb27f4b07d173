// §4.2.1 the twist of the hips between fixed feet (progression/hip_twist.cpp): a revolution of
// the agent center hip in the progression stream turns the hip line over the feet, the knees
// recomputed from hip and ankle; with one foot supporting, the body turns over that foot.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "actors/execution.hpp"
#include "notation/score.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using testing::yaw_of;

using body::JointName;
using body::SegmentName;
using messages::Rational;

using messages::to_double;
using testing::at;

// The hip line's yaw: the direction from the right hip to the left hip, turned to the front.
double hip_line(const messages::PoseRecord& p) {
  return yaw_of(at(p, JointName::left_hip) - at(p, JointName::right_hip)) - 90.0;
}
double shoulder_line(const messages::PoseRecord& p) {
  return yaw_of(at(p, JointName::left_shoulder) - at(p, JointName::right_shoulder)) - 90.0;
}

const body::Mat3& cross_of(const messages::PoseRecord& p, SegmentName s) {
  return p.crosses[static_cast<std::size_t>(body::index(s))];
}

// The angle (degrees) of the rotation from one cross to another.
double turned(const body::Mat3& a, const body::Mat3& b) {
  body::Vec3 axis;
  return body::axis_angle(b * glm::transpose(a), axis) / body::kDegree;
}

messages::Program read_text(const std::string& text) {
  auto p = notation::read_score(text, "inline.score");
  if (!p) throw std::runtime_error("inline score does not read");
  return p.value();
}

std::string twist_score(const std::string& amount) {
  return "seconds per time unit 1\nconvention cube\nfigure twister {\n  progression {\n"
         "    agent center hip start 0 {\n"
         "      revolution 1 proximal center hip axis place high place clockwise " +
         amount + " from current rotate\n    }\n  }\n}\n";
}

struct Leg {
  JointName hip, knee, ankle;
  SegmentName thigh, shank, foot;
};
const Leg kLegs[] = {{JointName::left_hip, JointName::left_knee, JointName::left_ankle,
                      SegmentName::left_thigh, SegmentName::left_shank, SegmentName::left_foot},
                     {JointName::right_hip, JointName::right_knee, JointName::right_ankle,
                      SegmentName::right_thigh, SegmentName::right_shank, SegmentName::right_foot}};

// Every frame: both feet where they stood at the start (ankle within 1 mm, frame within 1°),
// each knee at its thigh's length from the hip and its shank's from the ankle (on the circle
// that hip and ankle leave it). Returns the worst ankle drift (m) and foot turn (degrees).
std::pair<double, double> expect_feet_fixed(const network::FigureResult& f) {
  double drift = 0, turn = 0;
  const auto& p0 = f.poses.front();
  for (const auto& p : f.poses) {
    for (const Leg& l : kLegs) {
      const double d = glm::length(at(p, l.ankle) - at(p0, l.ankle));
      const double a = turned(cross_of(p0, l.foot), cross_of(p, l.foot));
      drift = std::max(drift, d);
      turn = std::max(turn, a);
      EXPECT_LT(d, 1e-3) << body::name(l.ankle) << " at " << to_double(p.time);
      EXPECT_LT(a, 1.0) << body::name(l.foot) << " at " << to_double(p.time);
      const double thigh = f.standard.segment(l.thigh).distance;
      const double shank = f.standard.segment(l.shank).distance;
      EXPECT_NEAR(glm::length(at(p, l.knee) - at(p, l.hip)) / thigh, 1.0, 1e-9);
      EXPECT_NEAR(glm::length(at(p, l.knee) - at(p, l.ankle)) / shank, 1.0, 1e-9);
    }
  }
  return {drift, turn};
}

std::size_t limits_of(const network::FigureResult& f) {
  std::size_t n = 0;
  for (const auto& e : f.events) {
    if (e.event.kind == messages::InstructionEvent::Kind::limit &&
        e.event.processor == JointName::center_hip)
      ++n;
  }
  return n;
}

TEST(HipTwist, AnEighthTurnsTheHipLineBetweenTheFixedFeet) {
  const auto r = testing::run_program(testing::read_example("hip_twist.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 10u);
  const auto& p0 = f.poses.front();
  const auto& p1 = testing::pose_at(f, Rational(1));
  const auto& p2 = testing::pose_at(f, Rational(2));
  EXPECT_NEAR(hip_line(p0), 0.0, 0.1);
  // Clockwise 1/8 over the first unit, evenly; back to the room's front over the second.
  EXPECT_NEAR(hip_line(testing::pose_at(f, Rational(2, 5))), -18.0, 1.0);
  EXPECT_NEAR(hip_line(p1), -45.0, 1.0);
  EXPECT_NEAR(hip_line(p2), 0.0, 1.0);
  // The upper body turns with the hips; the feet apart do not move.
  EXPECT_NEAR(shoulder_line(p1), -45.0, 1.0);
  EXPECT_GT(glm::length(at(p0, JointName::left_ankle) - at(p0, JointName::right_ankle)), 0.15);
  const auto [drift, turn] = expect_feet_fixed(f);
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(turn, 1.0);
  // The centre hip stays over its place (the hips turn about its vertical).
  const body::Vec3 c = at(p1, JointName::center_hip) - at(p0, JointName::center_hip);
  EXPECT_LT(std::hypot(c.x, c.y), 1e-3);
  // The legs take it: each thigh twisted against the pelvis, no limit met.
  EXPECT_EQ(limits_of(f), 0u);
  // The hips' twist is taken at the hip joints: each thigh turns against the pelvis by most of
  // the eighth, while in the room it turns little (its knee stays over the toes).
  for (const Leg& l : kLegs) {
    auto relative = [&](const messages::PoseRecord& p) {
      return glm::transpose(cross_of(p, SegmentName::pelvis)) * cross_of(p, l.thigh);
    };
    EXPECT_GT(turned(relative(p0), relative(p1)), 30.0) << body::name(l.thigh);
    EXPECT_LT(turned(cross_of(p0, l.thigh), cross_of(p1, l.thigh)), 15.0) << body::name(l.thigh);
  }
  testing::expect_bone_lengths(f);
}

TEST(HipTwist, ATwistBeyondTheLegsLimitsIsReportedWithTimeAndJoint) {
  const auto r = testing::run_program(read_text(twist_score("3/8")));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 10u);
  // Reported once, during the sign, by the centre hip, with the limit that binds.
  std::size_t n = 0;
  for (const auto& e : f.events) {
    if (e.event.kind != messages::InstructionEvent::Kind::limit ||
        e.event.processor != JointName::center_hip)
      continue;
    ++n;
    EXPECT_GT(e.time, Rational(0));
    EXPECT_LT(e.time, Rational(1));
    ASSERT_TRUE(e.event.limit.has_value());
    const auto s = e.event.limit->segment;
    EXPECT_TRUE(s == SegmentName::left_thigh || s == SegmentName::right_thigh ||
                s == SegmentName::left_shank || s == SegmentName::right_shank ||
                s == SegmentName::left_foot || s == SegmentName::right_foot)
        << body::name(s);
    EXPECT_GT(e.event.residual, 0.0);
    EXPECT_NE(e.event.detail.find("twist of the hips"), std::string::npos) << e.event.detail;
  }
  EXPECT_EQ(n, 1u);
  // The hips turn as far as the legs let them, and the feet still do not move.
  const double end = hip_line(f.poses.back());
  EXPECT_LT(end, -10.0);
  EXPECT_GT(end, -3.0 / 8.0 * 360.0 + 1.0);
  expect_feet_fixed(f);
  testing::expect_bone_lengths(f);
}

TEST(HipTwist, OnOneFootTheBodyTwistsOverTheSupportingFootAndTheFreeLegFollows) {
  // Two forward steps (the left foot freed at the end, §2.4), then an eighth counterclockwise
  // twist of the hips on the right foot.
  const auto r = testing::run_program(
      read_text("seconds per time unit 1\nconvention cube\nfigure one {\n  progression {\n"
                "    agent left ankle start 0 {\n"
                "      direction 1 place middle forward proximal left hip movement\n    }\n"
                "    agent right ankle start 1 {\n"
                "      direction 1 place middle forward proximal right hip movement\n    }\n"
                "    agent center hip start 2 {\n"
                "      revolution 1 proximal center hip axis place high place counterclockwise 1/8 "
                "from current rotate\n    }\n  }\n}\n"));
  const auto& f = r.figures[0];
  const auto& p2 = testing::pose_at(f, Rational(2));
  const auto& p3 = testing::pose_at(f, Rational(3));
  EXPECT_NEAR(hip_line(p2), 0.0, 1.0);
  EXPECT_NEAR(hip_line(p3), 45.0, 1.0);
  std::size_t frames = 0;
  for (const auto& p : f.poses) {
    if (p.time < Rational(2)) continue;
    ++frames;
    ASSERT_EQ(p.supports.size(), 1u);
    EXPECT_EQ(p.supports[0].rfind("right_ankle:", 0), 0u) << p.supports[0];
    EXPECT_LT(glm::length(at(p, JointName::right_ankle) - at(p2, JointName::right_ankle)), 1e-3);
    EXPECT_LT(turned(cross_of(p2, SegmentName::right_foot), cross_of(p, SegmentName::right_foot)),
              1.0);
  }
  EXPECT_GT(frames, 20u);
  // The free leg turns with the hips: its hip-to-ankle vector turned by the twist.
  const body::Vec3 v2 = at(p2, JointName::left_ankle) - at(p2, JointName::left_hip);
  const body::Vec3 v3 = at(p3, JointName::left_ankle) - at(p3, JointName::left_hip);
  EXPECT_NEAR(std::remainder(yaw_of(v3) - yaw_of(v2), 360.0), 45.0, 1.0);
  EXPECT_NEAR(v3.z, v2.z, 1e-6);
  EXPECT_EQ(limits_of(f), 0u);
  testing::expect_bone_lengths(f);
}

TEST(HipTwist, AFacingSignOfTheCenterHipTwistsTheHipsToFaceItsDirection) {
  // examples/hip_facing.score: the torso's front to the right-forward diagonal over [0, 1],
  // then to the front over [1, 2], both feet standing.
  const auto r = testing::run_program(testing::read_example("hip_facing.score"));
  const auto& f = r.figures[0];
  ASSERT_GT(f.poses.size(), 40u);
  // Evenly over each sign: a fifth of the eighth at 1/5, the whole at 1, back at 2.
  EXPECT_NEAR(hip_line(testing::pose_at(f, Rational(1, 5))), -9.0, 1.0);
  EXPECT_NEAR(hip_line(testing::pose_at(f, Rational(1))), -45.0, 1.0);
  EXPECT_NEAR(shoulder_line(testing::pose_at(f, Rational(1))), -45.0, 1.0);
  EXPECT_NEAR(hip_line(testing::pose_at(f, Rational(8, 5))), -18.0, 1.0);
  EXPECT_NEAR(hip_line(f.poses.back()), 0.0, 1.0);
  const auto [drift, turn] = expect_feet_fixed(f);
  EXPECT_LT(drift, 1e-3);
  EXPECT_LT(turn, 1.0);
  EXPECT_EQ(limits_of(f), 0u);
  testing::expect_bone_lengths(f);
}

TEST(HipTwist, AFacingSignBeyondTheLegsLimitsIsReportedAsAFacing) {
  // The torso's front to face backward: a half turn of the hips over standing feet.
  const auto r = testing::run_program(
      read_text("seconds per time unit 1\nconvention cube\nfigure twister {\n  progression {\n"
                "    agent center hip start 0 {\n      facing 1 surface from center hip to neck "
                "displacement 1/2 point 0 toward right middle backward\n    }\n  }\n}\n"));
  const auto& f = r.figures[0];
  std::size_t n = 0;
  for (const auto& e : f.events) {
    if (e.event.kind != messages::InstructionEvent::Kind::limit ||
        e.event.processor != JointName::center_hip)
      continue;
    ++n;
    EXPECT_EQ(e.event.instruction, "facing 1");
    EXPECT_GT(e.event.residual, 0.0);
  }
  EXPECT_EQ(n, 1u);
  // Turned clockwise (the diagonal behind on the right is nearer that way) as far as it goes.
  EXPECT_LT(hip_line(f.poses.back()), -10.0);
  expect_feet_fixed(f);
  testing::expect_bone_lengths(f);
}

}  // namespace
}  // namespace labansim
