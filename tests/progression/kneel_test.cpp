// Kneeling (§6.2 "a new supporting joint"; docs/progression.md, "Kneeling"): examples/kneel.score
// (the left knee down over [0, 2], kneeling until 3, the left foot's sign rising over [3, 5]) and
// examples/kneel_both.score (left knee [0, 2], right knee [2, 4], right foot back [5, 7], left
// foot up [7, 9]), run through the whole network; and the validator's rule for knee agents.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "kneel_checks.hpp"
#include "notation/score.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;
using testing::at;
using testing::balanced;
using testing::expect_above_floor;
using testing::expect_knee_no_slide;
using testing::has_contact;
using testing::lowest;
using testing::pose_at;
using testing::PoseGeometry;
using testing::supports_with;

TEST(Kneel, OneKneeDownAndBackUp) {
  const auto r = testing::run_program(testing::read_example("kneel.score"));
  const auto& f = r.figures.front();
  using A = messages::GeneratedContact::Action;
  // The contacts: the left foot leaves at 0, the knee supports from 2 to 3, the foot from 5.
  EXPECT_TRUE(has_contact(f, A::release, JointName::left_ankle, Rational(0)));
  EXPECT_TRUE(has_contact(f, A::make, JointName::left_knee, Rational(2)));
  EXPECT_TRUE(has_contact(f, A::release, JointName::left_knee, Rational(3)));
  EXPECT_TRUE(has_contact(f, A::make, JointName::left_ankle, Rational(5)));
  EXPECT_TRUE(has_contact(f, A::make, JointName::left_ankle, Rational(2)));
  EXPECT_TRUE(has_contact(f, A::release, JointName::left_ankle, Rational(3)));
  // From the sign's end until the rise: the knee's lowest sphere point on the floor (1 mm), the
  // knee, the left foot's toes and the right foot the supports.
  double knee_worst = 0;
  for (const auto& p : f.poses) {
    if (p.time < Rational(2) || p.time > Rational(3)) continue;
    const PoseGeometry g{f.standard, p};
    const double knee = lowest(g, SegmentName::left_shank);
    knee_worst = std::max(knee_worst, std::abs(knee));
    EXPECT_NEAR(knee, 0.0, 1e-3) << messages::to_double(p.time);
    EXPECT_NEAR(lowest(g, SegmentName::left_foot), 0.0, 1e-3) << messages::to_double(p.time);
    EXPECT_TRUE(supports_with(p, "left_knee:knee")) << messages::to_double(p.time);
    EXPECT_TRUE(supports_with(p, "right_ankle:")) << messages::to_double(p.time);
    EXPECT_TRUE(supports_with(p, "left_ankle:")) << messages::to_double(p.time);
    EXPECT_TRUE(balanced(p)) << messages::to_double(p.time);
  }
  // Kneeling: the hips down near a thigh's length above the floor, the right foot where it was.
  const auto& p0 = pose_at(f, Rational(0));
  const auto& p2 = pose_at(f, Rational(2));
  const auto& p5 = f.poses.back();
  EXPECT_LT(at(p2, JointName::center_hip).z, 0.6 * at(p0, JointName::center_hip).z);
  EXPECT_LT(glm::length(at(p2, JointName::right_ankle) - at(p0, JointName::right_ankle)), 1e-3);
  // Standing again: the hips within 1 cm of the start's height, the left foot on its spot,
  // both feet supporting, the centre of gravity over them.
  EXPECT_EQ(p5.time, Rational(5));
  EXPECT_NEAR(at(p5, JointName::center_hip).z, at(p0, JointName::center_hip).z, 1e-2);
  EXPECT_LT(glm::length(at(p5, JointName::left_ankle) - at(p0, JointName::left_ankle)), 1e-2);
  EXPECT_TRUE(supports_with(p5, "left_ankle:"));
  EXPECT_TRUE(supports_with(p5, "right_ankle:"));
  EXPECT_FALSE(supports_with(p5, "left_knee:"));
  EXPECT_TRUE(balanced(p5));
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 100u);
  EXPECT_GT(
      expect_knee_no_slide(f, "left_knee:", SegmentName::left_shank, SegmentName::left_foot, worst),
      10u);
  expect_above_floor(f);
  testing::expect_bone_lengths(f);
}

TEST(Kneel, BothKneesDownAndBackUp) {
  const auto r = testing::run_program(testing::read_example("kneel_both.score"));
  const auto& f = r.figures.front();
  using A = messages::GeneratedContact::Action;
  EXPECT_TRUE(has_contact(f, A::make, JointName::left_knee, Rational(2)));
  EXPECT_TRUE(has_contact(f, A::make, JointName::right_knee, Rational(2)));
  EXPECT_TRUE(has_contact(f, A::release, JointName::left_knee, Rational(3)));
  EXPECT_TRUE(has_contact(f, A::release, JointName::right_knee, Rational(3)));
  for (const auto& p : f.poses) {
    const PoseGeometry g{f.standard, p};
    // The toes stay on the floor throughout (the feet support on them).
    EXPECT_NEAR(lowest(g, SegmentName::left_foot), 0.0, 1e-3) << messages::to_double(p.time);
    EXPECT_NEAR(lowest(g, SegmentName::right_foot), 0.0, 1e-3) << messages::to_double(p.time);
    EXPECT_TRUE(supports_with(p, "left_ankle:")) << messages::to_double(p.time);
    EXPECT_TRUE(supports_with(p, "right_ankle:")) << messages::to_double(p.time);
    if (p.time >= Rational(2) && p.time <= Rational(3)) {
      EXPECT_NEAR(lowest(g, SegmentName::left_shank), 0.0, 1e-3) << messages::to_double(p.time);
      EXPECT_NEAR(lowest(g, SegmentName::right_shank), 0.0, 1e-3) << messages::to_double(p.time);
      EXPECT_TRUE(supports_with(p, "left_knee:knee")) << messages::to_double(p.time);
      EXPECT_TRUE(supports_with(p, "right_knee:knee")) << messages::to_double(p.time);
      EXPECT_TRUE(balanced(p)) << messages::to_double(p.time);
    }
  }
  const auto& p0 = pose_at(f, Rational(0));
  const auto& p2 = pose_at(f, Rational(2));
  const auto& p5 = f.poses.back();
  EXPECT_LT(at(p2, JointName::center_hip).z, 0.6 * at(p0, JointName::center_hip).z);
  EXPECT_EQ(p5.time, Rational(5));
  EXPECT_NEAR(at(p5, JointName::center_hip).z, at(p0, JointName::center_hip).z, 1e-2);
  EXPECT_LT(glm::length(at(p5, JointName::left_ankle) - at(p0, JointName::left_ankle)), 1e-2);
  EXPECT_LT(glm::length(at(p5, JointName::right_ankle) - at(p0, JointName::right_ankle)), 1e-2);
  EXPECT_TRUE(balanced(p5));
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 100u);
  EXPECT_GT(
      expect_knee_no_slide(f, "left_knee:", SegmentName::left_shank, SegmentName::left_foot, worst),
      10u);
  EXPECT_GT(expect_knee_no_slide(f, "right_knee:", SegmentName::right_shank,
                                 SegmentName::right_foot, worst),
            10u);
  expect_above_floor(f);
  testing::expect_bone_lengths(f);
}

// The validator accepts exactly the kneel the processor does; the rest is a located error.
std::string first_error(const std::string& progression) {
  const std::string text = "figure k {\n  progression {\n" + progression + "  }\n}\n";
  auto r = notation::read_score(text, "k.score");
  if (r) return "accepted";
  const auto& d = r.error().front();
  return std::to_string(d.position.line) + ":" + std::to_string(d.position.column) + ": " +
         d.message;
}

TEST(Kneel, ValidatorRule) {
  EXPECT_EQ(first_error("    agent left knee start 0 {\n"
                        "      direction 2 place low place proximal left hip movement\n    }\n"),
            "accepted");
  EXPECT_EQ(first_error("    agent left knee start 0 {\n"
                        "      direction 2 place low forward proximal left hip movement\n    }\n"),
            "4:19: a kneel is written 'place low place'");
  EXPECT_EQ(first_error("    agent right knee start 0 {\n"
                        "      direction 2 place low place proximal right hip position\n    }\n"),
            "4:7: a kneel is a direction sign of kind movement");
  EXPECT_EQ(first_error("    agent left knee start 0 {\n"
                        "      null 2\n    }\n"),
            "4:7: a knee in the progression block kneels: only direction signs");
  EXPECT_EQ(first_error("    agent left knee start 0 {\n"
                        "      direction 2 place low place proximal left hip movement\n    }\n"
                        "    agent right knee start 1 {\n"
                        "      direction 2 place low place proximal right hip movement\n    }\n"),
            "6:28: a kneel while the other knee is down is not done");
  EXPECT_EQ(first_error("    agent right ankle start 0 {\n"
                        "      direction 1 place middle forward proximal right hip movement\n"
                        "    }\n"
                        "    agent left knee start 0 {\n"
                        "      direction 2 place low place proximal left hip movement\n    }\n"),
            "6:27: a kneel overlaps an instruction of an ankle");
  // Both knees at once and rising on both feet at once is accepted (kneel_both.score); a step of
  // the other foot while a knee is down is not.
  EXPECT_EQ(first_error("    agent left knee start 0 {\n"
                        "      direction 2 place low place proximal left hip movement\n    }\n"
                        "    agent right ankle start 2 {\n"
                        "      direction 1 place middle forward proximal right hip movement\n"
                        "    }\n"),
            "6:29: an ankle's instruction while a knee is down is not done");
}

}  // namespace
}  // namespace labansim
