// §6.1 whole-body shapes of the position kind with the feet turned (progression/
// shape_positions.cpp; examples/turned_out_positions.score: turned-out first, second and third
// position), in numbers: each foot's yaw, the ankles' places, the staying foot's pivot on its
// heel, the centre of gravity over the supports, the legs apart, the bones' lengths; and the
// feet's places checked against each other (colliding places are refused with the reason).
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
using testing::wrapped;

body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

const network::FigureResult& dancer() {
  static const auto r = testing::run_program(testing::read_example("turned_out_positions.score"));
  return r.figures[0];
}

// A foot's yaw from the whole body's forward at the start (the room's X: the figure does not
// turn), in degrees.
double left_yaw(const messages::PoseRecord& p) {
  return testing::foot_yaw(p, JointName::left_ankle, JointName::left_end_of_foot);
}
double right_yaw(const messages::PoseRecord& p) {
  return testing::foot_yaw(p, JointName::right_ankle, JointName::right_end_of_foot);
}

// The heel sphere's floor point of a foot (its first sphere, the one farthest back).
body::Vec3 heel(const network::FigureResult& f, const messages::PoseRecord& p, SegmentName foot) {
  const testing::PoseGeometry g{f.standard, p};
  std::size_t back = 0;
  const auto& surface = f.standard.segment(foot).surface;
  for (std::size_t k = 1; k < surface.size(); ++k)
    if (surface[k].origin.z < surface[back].origin.z) back = k;
  return flat(g.sphere(foot, back));
}

TEST(ShapePositionTurnOut, EachFootHasItsYawAndEachAnkleItsPlace) {
  const auto& f = dancer();
  // The starting feet are parallel, facing the room's X.
  EXPECT_NEAR(left_yaw(f.poses.front()), 0, 1e-6);
  EXPECT_NEAR(right_yaw(f.poses.front()), 0, 1e-6);
  // The paths' differences (right ankle minus left ankle, the stance being the room's axes).
  const struct {
    int end;
    double x, y;
  } positions[] = {{2, 0, -0.12}, {4, 0, -0.24}, {6, 0.13, -0.02}};
  for (const auto& q : positions) {
    const auto& p = testing::pose_at(f, Rational(q.end));
    EXPECT_NEAR(wrapped(left_yaw(p) - 45), 0, 1) << "at " << q.end;
    EXPECT_NEAR(wrapped(right_yaw(p) + 45), 0, 1) << "at " << q.end;
    const body::Vec3 d = flat(at(p, JointName::right_ankle) - at(p, JointName::left_ankle));
    EXPECT_NEAR(d.x, q.x, 1e-3) << "at " << q.end;
    EXPECT_NEAR(d.y, q.y, 1e-3) << "at " << q.end;
    EXPECT_NEAR(at(p, JointName::right_ankle).z, at(p, JointName::left_ankle).z, 1e-3);
    EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle")) << "at " << q.end;
  }
  for (const auto& e : f.events)
    EXPECT_NE(e.event.kind, messages::InstructionEvent::Kind::limit) << e.event.detail;
}

TEST(ShapePositionTurnOut, TheStayingFootPivotsOnItsHeelAndNothingElseSlides) {
  const auto& f = dancer();
  // The left foot stays each time (evenly weighted, the right one moves). Over the first
  // quarter of the first shape it turns 45 degrees on its heel: its heel sphere's floor point
  // stays within 1 mm in every frame, and so do its ankle's after the pivot.
  const body::Vec3 heel0 = heel(f, f.poses.front(), SegmentName::left_foot);
  const body::Vec3 ankle1 = at(testing::pose_at(f, Rational(13, 25)), JointName::left_ankle);
  double heel_moved = 0, ankle_moved = 0;
  for (const auto& p : f.poses) {
    heel_moved = std::max(heel_moved, glm::length(heel(f, p, SegmentName::left_foot) - heel0));
    if (p.time >= Rational(13, 25))
      ankle_moved = std::max(ankle_moved, glm::length(at(p, JointName::left_ankle) - ankle1));
  }
  EXPECT_LT(heel_moved, 1e-3);
  EXPECT_LT(ankle_moved, 1e-3);
  // Halfway through the pivot the foot has turned part of the way (it turns, not jumps).
  const double mid = left_yaw(testing::pose_at(f, Rational(6, 25)));
  EXPECT_GT(mid, 5);
  EXPECT_LT(mid, 40);
  // The right foot is off the floor only in the middle half of each shape.
  for (const auto& p : f.poses) {
    const double t = to_double(p.time);
    for (int k = 0; k < 3; ++k) {
      const double s = 2.0 * k;
      if (t > s + 0.5 + 1e-9 && t < s + 1.5 - 1e-9) {
        EXPECT_FALSE(supports(p, "right_ankle")) << "at " << t;
      }
      if (t > s + 1.5 + 1e-9 && t < s + 2 - 1e-9) {
        EXPECT_TRUE(supports(p, "right_ankle")) << "at " << t;
      }
    }
  }
  // Every other support keeps its spheres' floor points (the left foot's pivot compared by
  // the centre of its floor points would move: it is checked above by its heel instead).
  double worst = 0;
  const auto rolls = [](SegmentName foot, double t) {
    return foot == SegmentName::left_foot && t <= 0.5 + 1e-9;
  };
  EXPECT_GT(testing::expect_no_slide(f, &worst, {}, rolls), 500u);
  EXPECT_LT(worst, 1e-3);
  testing::expect_bone_lengths(f);
  testing::expect_legs_never_meet(f);
}

TEST(ShapePositionTurnOut, TheCentreOfGravityStaysInsideTheSupportEveryFrame) {
  const auto& f = dancer();
  double worst = 0;
  for (const auto& p : f.poses) {
    std::vector<body::Vec3> points;
    for (const auto& s : p.support_points) points.push_back(s.point);
    ASSERT_FALSE(points.empty()) << "at " << to_double(p.time);
    const auto hull = progression::convex_hull(points);
    const body::Vec3 c = flat(at(p, JointName::center_of_gravity));
    if (progression::inside(hull, c, 1e-6)) continue;
    const double out = glm::length(progression::nearest_inside(hull, c, 0) - c);
    if (out > 1e-3) ADD_FAILURE() << "outside by " << out << " at " << to_double(p.time);
    worst = std::max(worst, out);
  }
  EXPECT_LT(worst, 1e-3);
}

network::FigureResult run_text(const std::string& path) {
  const std::string text =
      "seconds per time unit 1\nfigure d {\n  progression {\n    agent whole body start 0 {\n"
      "      shape 2 proximal center hip path " +
      path + " position\n    }\n  }\n}\n";
  auto program = notation::read_score(text, "inline.score");
  EXPECT_TRUE(program);
  return testing::run_program(program.value()).figures[0];
}

std::string refusal(const network::FigureResult& f) {
  std::string why;
  for (const auto& e : f.events) {
    if (e.event.kind == messages::InstructionEvent::Kind::limit &&
        e.event.detail.find("is not assumed") != std::string::npos)
      why += e.event.detail + "\n";
  }
  return why;
}

TEST(ShapePositionTurnOut, PlacesWhoseFeetWouldCollideAreRefusedWithTheReason) {
  // Turned out, ankles 8 cm apart: the heels would overlap (they need about 12 cm).
  const auto f = run_text("((0, 0.04, 0), (0, -0.04, 0), (1, 1, 0), (1, -1, 0))");
  const std::string why = refusal(f);
  EXPECT_NE(why.find("the feet would collide at their places"), std::string::npos) << why;
  // Parallel, ankles 4 cm apart: the soles overlap.
  const auto g = run_text("((0, 0.02, 0), (0, -0.02, 0))");
  EXPECT_NE(refusal(g).find("the feet would collide"), std::string::npos) << refusal(g);
  // Not assumed: the feet stay where they stood (0.167 m apart, parallel), both on the floor.
  for (const auto* r : {&f, &g}) {
    const auto& p = testing::pose_at(*r, Rational(2));
    EXPECT_NEAR(testing::side(p), 0.167, 0.005);
    EXPECT_NEAR(left_yaw(p), 0, 1e-6);
    EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"));
  }
  // Turned out, ankles 12 cm apart (the example's first position): assumed, no refusal.
  EXPECT_EQ(refusal(run_text("((0, 0.06, 0), (0, -0.06, 0), (1, 1, 0), (1, -1, 0))")), "");
}

TEST(ShapePositionTurnOut, CrossedPlacesAreRefusedWithTheReason) {
  // A fifth position (the right heel before the left toes, the right ankle's place 6 cm left
  // of the left ankle's): refused at its start; the feet stay in the stance.
  const auto f = run_text("((0, 0, 0), (0.19, 0.06, 0), (1, 1, 0), (1, -1, 0))");
  const std::string why = refusal(f);
  EXPECT_NE(why.find("not assumed: its places are crossed"), std::string::npos) << why;
  const auto& p = testing::pose_at(f, Rational(2));
  EXPECT_NEAR(testing::side(p), 0.167, 0.005);
  EXPECT_TRUE(supports(p, "left_ankle") && supports(p, "right_ankle"));
  testing::expect_legs_never_meet(f);
  // One foot straight ahead of the other (in line) is refused too.
  EXPECT_NE(refusal(run_text("((0, 0, 0), (0.3, 0, 0))")).find("crossed"), std::string::npos);
}

}  // namespace
}  // namespace labansim
