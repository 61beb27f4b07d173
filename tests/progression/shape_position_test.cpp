// §6.1 whole-body shapes of the position kind (progression/shape_positions.cpp): the feet's
// relative places (examples/foot_positions.score: second, fourth, first position;
// examples/walk_to_position.score: the walk's freed foot closed into first position), in
// numbers: the ankles' places at the end of each shape, the supports not sliding, the centre
// of gravity over the support polygon, one foot lifted at a time, the bones' lengths.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "notation/score.hpp"
#include "progression/support_geometry.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;
using messages::to_double;
using testing::at;
using testing::supports;

body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

const network::FigureResult& dancer() {
  static const auto r = testing::run_program(testing::read_example("foot_positions.score"));
  return r.figures[0];
}
const network::FigureResult& walker() {
  static const auto r = testing::run_program(testing::read_example("walk_to_position.score"));
  return r.figures[0];
}

// The right ankle's place from the left one's in the pelvis's cross (x forward, y left).
body::Vec3 right_from_left(const messages::PoseRecord& p) {
  const body::Mat3& pelvis = p.crosses[static_cast<std::size_t>(body::index(SegmentName::pelvis))];
  const body::Vec3 fwd = glm::normalize(flat(pelvis[0]));
  const body::Vec3 left(-fwd.y, fwd.x, 0);
  const body::Vec3 d = flat(at(p, JointName::right_ankle) - at(p, JointName::left_ankle));
  return {glm::dot(d, fwd), glm::dot(d, left), 0};
}

TEST(ShapePosition, TheAnklesReachEachPositionsPlaces) {
  const auto& f = dancer();
  // The paths' differences: right ankle minus left ankle (second, fourth, first position).
  const struct {
    int end;
    double x, y;
  } positions[] = {{2, 0, -0.26}, {4, 0.25, -0.168}, {6, 0, -0.12}};
  for (const auto& q : positions) {
    const auto& p = testing::pose_at(f, Rational(q.end));
    const body::Vec3 d = right_from_left(p);
    EXPECT_NEAR(d.x, q.x, 0.01) << "at " << q.end;
    EXPECT_NEAR(d.y, q.y, 0.01) << "at " << q.end;
    // Both feet flat on the floor: the ankles at one height.
    EXPECT_NEAR(at(p, JointName::right_ankle).z, at(p, JointName::left_ankle).z, 1e-3);
    EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle")) << "at " << q.end;
  }
  // No limit met and nothing reported as not reached.
  for (const auto& e : f.events)
    EXPECT_NE(e.event.kind, messages::InstructionEvent::Kind::limit) << e.event.detail;
}

TEST(ShapePosition, OneFootStepsWhileTheOtherSupportsAndNothingSlides) {
  const auto& f = dancer();
  // Evenly weighted, the right foot moves each time; the left never moves (its ankle within
  // 1 mm of where it stood at the start, every frame).
  const body::Vec3 left0 = at(f.poses.front(), JointName::left_ankle);
  double left_moved = 0;
  for (const auto& p : f.poses) {
    left_moved = std::max(left_moved, glm::length(at(p, JointName::left_ankle) - left0));
    const double t = to_double(p.time);
    // The right foot is off the floor in the middle half of each shape, only then.
    for (int k = 0; k < 3; ++k) {
      const double s = 2.0 * k;
      if (t > s + 0.5 + 1e-9 && t < s + 1.5 - 1e-9) {
        EXPECT_FALSE(supports(p, "right_ankle")) << "at " << t;
        EXPECT_TRUE(supports(p, "left_ankle")) << "at " << t;
      }
      if (t > s + 1.5 + 1e-9 && t < s + 2 - 1e-9) {
        EXPECT_TRUE(supports(p, "right_ankle")) << "at " << t;
      }
    }
  }
  EXPECT_LT(left_moved, 1e-3);
  // Mid-swing the foot clears the floor (the swings' clearance, 0.05 leg length).
  for (int k = 0; k < 3; ++k) {
    const auto& p = testing::pose_at(f, Rational(2 * k + 1));
    EXPECT_GT(at(p, JointName::right_ankle).z - at(p, JointName::left_ankle).z, 0.03);
  }
  double worst = 0;
  const std::size_t compared = testing::expect_no_slide(f, &worst);
  EXPECT_GT(compared, 500u);
  EXPECT_LT(worst, 1e-3);
  testing::expect_bone_lengths(f);
  testing::expect_legs_never_meet(f);
}

TEST(ShapePosition, TheCentreOfGravityStaysOverTheSupports) {
  for (const auto* f : {&dancer(), &walker()}) {
    double worst = 0;
    for (const auto& p : f->poses) {
      if (p.time < Rational(2) && f == &walker()) continue;  // the walk's own steps
      std::vector<body::Vec3> points;
      for (const auto& s : p.support_points) points.push_back(s.point);
      ASSERT_FALSE(points.empty()) << "at " << to_double(p.time);
      const auto hull = progression::convex_hull(points);
      const body::Vec3 c = flat(at(p, JointName::center_of_gravity));
      if (progression::inside(hull, c, 1e-6)) continue;
      worst = std::max(worst, glm::length(progression::nearest_inside(hull, c, 0) - c));
    }
    EXPECT_LT(worst, 1e-3);
  }
  // At the end of each shape the centre of gravity is between the feet (within 1 cm of the
  // ankles' middle sideways, between them along the front).
  for (int end : {2, 4, 6}) {
    const auto& p = testing::pose_at(dancer(), Rational(end));
    const body::Vec3 l = flat(at(p, JointName::left_ankle)),
                     r = flat(at(p, JointName::right_ankle));
    const body::Vec3 c = flat(at(p, JointName::center_of_gravity));
    EXPECT_NEAR(c.y, (l.y + r.y) / 2, 0.01) << "at " << end;
    EXPECT_GT(c.x, std::min(l.x, r.x) - 0.01) << "at " << end;
    EXPECT_LT(c.x, std::max(l.x, r.x) + 0.02) << "at " << end;
  }
}

TEST(ShapePosition, AFreedFootIsTheOneThatMoves) {
  const auto& f = walker();
  const auto& p2 = testing::pose_at(f, Rational(2));
  const auto& p4 = testing::pose_at(f, Rational(4));
  // The walk ends with the left foot lifted beside the right (§2.4); the shape sets it down
  // 0.12 m to the left of the right ankle, the right foot standing still.
  EXPECT_FALSE(supports(p2, "left_ankle"));
  EXPECT_LT(glm::length(at(p4, JointName::right_ankle) - at(p2, JointName::right_ankle)), 1e-3);
  const body::Vec3 d = right_from_left(p4);
  EXPECT_NEAR(d.x, 0, 0.01);
  EXPECT_NEAR(d.y, -0.12, 0.01);
  EXPECT_NEAR(at(p4, JointName::left_ankle).z, at(p4, JointName::right_ankle).z, 1e-3);
  EXPECT_TRUE(supports(testing::pose_at(f, Rational(89, 25)), "left_ankle"));
  EXPECT_FALSE(supports(testing::pose_at(f, Rational(86, 25)), "left_ankle"));
  double worst = 0;
  EXPECT_GT(testing::expect_no_slide(f, &worst), 400u);
  EXPECT_LT(worst, 1e-3);
  testing::expect_bone_lengths(f);
}

TEST(ShapePosition, APlaceOutOfReachIsReportedAndTheFootLandsShort) {
  const std::string text =
      "seconds per time unit 1\nfigure d {\n  progression {\n    agent whole body start 0 {\n"
      "      shape 2 proximal center hip path ((0, 0.6, 0), (0, -0.6, 0)) position\n"
      "    }\n  }\n}\n";
  auto program = notation::read_score(text, "inline.score");
  ASSERT_TRUE(program);
  const auto r = testing::run_program(program.value());
  const auto& f = r.figures[0];
  int reported = 0;
  for (const auto& e : f.events) {
    if (e.event.kind == messages::InstructionEvent::Kind::limit &&
        e.event.processor == JointName::right_ankle) {
      ++reported;
      EXPECT_EQ(e.time, Rational(3, 2));
      EXPECT_GT(e.event.residual, 0.1);  // metres short of the place
    }
  }
  EXPECT_EQ(reported, 1);
  const auto& p = testing::pose_at(f, Rational(2));
  const double apart = -right_from_left(p).y;
  EXPECT_GT(apart, 0.3);   // it went as far as the leg reaches
  EXPECT_LT(apart, 1.19);  // short of the 1.2 m asked
  EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"));
  testing::expect_bone_lengths(f);
}

std::string steps_after(const std::string& shape_start, const std::string& before) {
  return "seconds per time unit 1\nfigure d {\n  progression {\n" + before +
         "    agent whole body start " + shape_start +
         " {\n"
         "      shape 2 proximal center hip path ((0, 0.13, 0), (0, -0.13, 0)) position\n"
         "    }\n"
         "    agent left ankle start 4 {\n"
         "      direction 1 place middle forward proximal left hip movement\n    }\n"
         "    agent right ankle start 5 {\n"
         "      direction 1 place middle forward proximal right hip movement\n    }\n"
         "  }\n}\n";
}

int refusals(const network::FigureResult& f) {
  int n = 0;
  for (const auto& e : f.events) {
    if (e.event.kind == messages::InstructionEvent::Kind::limit &&
        e.event.detail.find("is not assumed") != std::string::npos)
      ++n;
  }
  return n;
}

TEST(ShapePosition, StepsAfterAPositionStartFromIt) {
  // The plan of steps starts at the shape's end: before it both feet stand (no jump from 0).
  auto program = notation::read_score(steps_after("2", ""), "inline.score");
  ASSERT_TRUE(program);
  const auto r = testing::run_program(program.value());
  const auto& f = r.figures[0];
  EXPECT_EQ(refusals(f), 0);
  // Both feet on the floor until the shape's swing; the shape's place reached at 4.
  for (const auto& p : f.poses) {
    if (p.time <= Rational(5, 2)) {
      EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"))
          << "at " << to_double(p.time);
    }
  }
  const body::Vec3 d = right_from_left(testing::pose_at(f, Rational(4)));
  EXPECT_NEAR(d.x, 0, 0.01);
  EXPECT_NEAR(d.y, -0.26, 0.01);
  // Then the steps: the right foot lands ahead of the left at 5.
  const auto& p5 = testing::pose_at(f, Rational(5));
  EXPECT_GT(at(p5, JointName::right_ankle).x - at(p5, JointName::left_ankle).x, 0.2);
  testing::expect_bone_lengths(f);
}

TEST(ShapePosition, APositionBetweenStepsIsReportedNotAssumed) {
  // Steps before and after: the plan lifts the left foot from 7/2 to land at 4, during the
  // shape: it is reported once at its start, and the feet stay as the steps put them.
  const std::string before =
      "    agent left ankle start 0 {\n"
      "      direction 1 place middle forward proximal left hip movement\n    }\n"
      "    agent right ankle start 1 {\n"
      "      direction 1 place middle forward proximal right hip movement\n    }\n";
  auto program = notation::read_score(steps_after("2", before), "inline.score");
  ASSERT_TRUE(program);
  const auto r = testing::run_program(program.value());
  const auto& f = r.figures[0];
  EXPECT_EQ(refusals(f), 1);
  for (const auto& e : f.events) {
    if (e.event.detail.find("is not assumed") != std::string::npos) {
      EXPECT_EQ(e.time, Rational(2));
    }
  }
  const body::Vec3 d = right_from_left(testing::pose_at(f, Rational(4)));
  EXPECT_GT(std::abs(d.y + 0.26), 0.05);  // not in second position
  // A jump planned over the shape (the left foot's gap with no other sign in it): reported too.
  const std::string jump =
      "seconds per time unit 1\nfigure d {\n  progression {\n"
      "    agent left ankle start 0 {\n"
      "      direction 1 place middle forward proximal left hip movement\n    }\n"
      "    agent whole body start 1 {\n"
      "      shape 2 proximal center hip path ((0, 0.13, 0), (0, -0.13, 0)) position\n    }\n"
      "    agent left ankle start 3 {\n"
      "      direction 1 place middle forward proximal left hip movement\n    }\n  }\n}\n";
  auto jumping = notation::read_score(jump, "inline.score");
  ASSERT_TRUE(jumping);
  EXPECT_EQ(refusals(testing::run_program(jumping.value()).figures[0]), 1);
}

}  // namespace
}  // namespace labansim
