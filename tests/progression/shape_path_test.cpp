// §6.1 a shape description of the movement kind as the path of the centre of gravity
// (examples/circle_walk.score: six forward steps on a clockwise circle of radius 1.5 m), in
// numbers: every step's centre of gravity path has its midpoint on the circle (Figure 6.1's
// rule), the front follows the circle's tangent, the supporting feet do not slide.
#include <gtest/gtest.h>

#include <cmath>

#include "progression/shape_paths.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

constexpr double kRadius = 1.5;

using testing::at;
body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

double pelvis_yaw(const messages::PoseRecord& p) {
  const body::Mat3& pelvis = p.crosses[static_cast<std::size_t>(body::index(SegmentName::pelvis))];
  return std::atan2(pelvis[0].y, pelvis[0].x);
}

const network::FigureResult& circler() {
  static const auto r = testing::run_program(testing::read_example("circle_walk.score"));
  return r.figures[0];
}

// The circle's centre: 1.5 m to the right of the centre of gravity at the start.
body::Vec3 centre() {
  const auto& p0 = circler().poses.front();
  const double y = pelvis_yaw(p0);
  return flat(at(p0, JointName::center_of_gravity)) +
         kRadius * body::Vec3(std::sin(y), -std::cos(y), 0);
}

// The midpoint (by arc length) of the centre of gravity's path over [t0, t1].
body::Vec3 midpoint(const Rational& t0, const Rational& t1) {
  std::vector<body::Vec3> trace;
  for (const auto& p : circler().poses) {
    if (p.time >= t0 && p.time <= t1) trace.push_back(flat(at(p, JointName::center_of_gravity)));
  }
  double total = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) total += glm::length(trace[i] - trace[i - 1]);
  double run = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const double l = glm::length(trace[i] - trace[i - 1]);
    if (run + l >= total / 2)
      return trace[i - 1] + (total / 2 - run) / l * (trace[i] - trace[i - 1]);
    run += l;
  }
  return trace.back();
}

TEST(ShapePath, EachStepsCentreOfGravityMidpointLiesOnTheCircle) {
  const body::Vec3 o = centre();
  // Every step but the last (§2.4: the last one ends balanced over its foot, off the path).
  for (int k = 0; k < 5; ++k) {
    const body::Vec3 m = midpoint(Rational(k), Rational(k + 1));
    const double off = glm::length(m - o) - kRadius;
    EXPECT_LT(std::abs(off), 1e-3) << k;
  }
  // Between midpoints the centre of gravity oscillates about the path: outside the circle at
  // the step boundaries, by at most L^2 / (4 R) (the first step starts on the circle, so its
  // end, as far again beyond its midpoint, lies outside by that; later ends come closer).
  const double step = 0.45 * circler().standard.position(JointName::left_hip).z;
  double far = 0;
  for (const auto& p : circler().poses) {
    if (p.time > Rational(5)) break;
    far = std::max(far,
                   std::abs(glm::length(flat(at(p, JointName::center_of_gravity)) - o) - kRadius));
  }
  EXPECT_LT(far, step * step / (4 * kRadius) + 1e-3);
  // It goes round: after five steps about 75 degrees of the circle.
  const body::Vec3 s0 = flat(at(circler().poses.front(), JointName::center_of_gravity)) - o;
  const body::Vec3 m4 = midpoint(Rational(4), Rational(5)) - o;
  const double swept = std::atan2(glm::cross(s0, m4).z, glm::dot(s0, m4)) / body::kDegree;
  EXPECT_LT(swept, -50);
}

TEST(ShapePath, TheFrontFollowsTheCirclesTangent) {
  const body::Vec3 o = centre();
  for (const auto& p : circler().poses) {
    for (int k = 1; k < 5; ++k) {
      if (p.time != Rational(25 * k + 12, 25)) continue;  // the frame before the middle
      const body::Vec3 r = midpoint(Rational(k), Rational(k + 1)) - o;
      const double tangent = std::atan2(r.y, r.x) - body::kPi / 2;  // clockwise travel
      const double d = std::remainder(pelvis_yaw(p) - tangent, 2 * body::kPi) / body::kDegree;
      EXPECT_LT(std::abs(d), 1.0) << k;
    }
  }
}

TEST(ShapePath, NoSupportingFootSlidesAndEveryBoneKeepsItsLength) {
  EXPECT_GT(testing::expect_no_slide(circler()), 500u);
  testing::expect_bone_lengths(circler());
}

}  // namespace
}  // namespace labansim

namespace labansim {
namespace {

TEST(ShapePath, TheSameForOneAndTwoThreads) {
  const auto program = testing::read_example("circle_walk.score");
  const auto one = testing::run_program(program, 1);
  const auto two = testing::run_program(program, 2);
  ASSERT_EQ(one.figures[0].poses.size(), two.figures[0].poses.size());
  for (std::size_t k = 0; k < one.figures[0].poses.size(); ++k) {
    EXPECT_EQ(one.figures[0].poses[k].joints, two.figures[0].poses[k].joints);
    EXPECT_EQ(one.figures[0].poses[k].supports, two.figures[0].poses[k].supports);
  }
}

}  // namespace
}  // namespace labansim

namespace labansim::progression {
namespace {

messages::ShapeDescription straight(double x, double y) {
  messages::ShapeDescription s;
  s.duration = Rational(2);
  s.kind = messages::DescriptionKind::movement;
  s.path = {{0, 0, 0}, {x, y, 0}};
  return s;
}

TEST(LaidPath, AStraightPathInTheStanceAndItsMidpoints) {
  // The stance turned a quarter counterclockwise: the path's forward is the room's +Y.
  const Mat3 stance = body::rotation_about(Vec3(0, 0, 1), body::kPi / 2);
  const LaidPath p = lay_path(straight(2, 0), Rational(1), Vec3(1, 1, 0.9), stance);
  ASSERT_FALSE(p.samples.empty());
  EXPECT_EQ(p.end, Rational(3));
  EXPECT_NEAR(p.length(), 2.0, 1e-9);
  EXPECT_LT(glm::length(p.point(0.5) - Vec3(1, 1.5, 0)), 1e-9);
  EXPECT_LT(glm::length(p.point(3.0) - Vec3(1, 4, 0)), 1e-9);  // beyond the end: its tangent
  // From the start, half a step of 0.4 m is 0.2 m along; from the end of that step (0.4 m
  // along, as far beyond the midpoint) the next midpoint is at 0.6 m.
  const auto m0 = midpoint_arc(p, Vec3(1, 1, 0), 0.2, 0);
  ASSERT_TRUE(m0);
  EXPECT_NEAR(*m0, 0.2, 1e-9);
  const auto m1 = midpoint_arc(p, Vec3(1, 1.4, 0), 0.2, *m0);
  ASSERT_TRUE(m1);
  EXPECT_NEAR(*m1, 0.6, 1e-9);
}

TEST(LaidPath, APathOutOfReachOrOfOnePointIsNotLaid) {
  EXPECT_TRUE(lay_path(straight(2e4, 0), Rational(0), Vec3(0.0), Mat3(1.0)).samples.empty());
  EXPECT_TRUE(lay_path(straight(0, 0), Rational(0), Vec3(0.0), Mat3(1.0)).samples.empty());
  EXPECT_FALSE(midpoint_arc(LaidPath{}, Vec3(0.0), 0.2, 0));
}

}  // namespace
}  // namespace labansim::progression
