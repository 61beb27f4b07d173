// A travelling jump (examples/travelling_jump.score) and the level of support signs
// (examples/support_levels.score, examples/low_walk.score) through the whole network, in
// numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "progression/progression_processor.hpp"
#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using body::SegmentName;
using messages::Rational;

using testing::at;
body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

using testing::pose_at;

double step_length(const network::FigureResult& f) {
  return progression::ProgressionOptions{}.step_fraction *
         f.standard.position(JointName::left_hip).z;
}

TEST(TravellingJump, TheCentreOfGravityFliesABallisticPathOneStepForward) {
  const auto r = testing::run_program(testing::read_example("travelling_jump.score"));
  const auto& f = r.figures[0];
  const auto& lift = pose_at(f, Rational(1));
  const auto& land = pose_at(f, Rational(2));
  const body::Vec3 c0 = at(lift, JointName::center_of_gravity);
  const double T = 0.25;  // seconds: one unit of 1/4 s
  const double L = step_length(f);
  for (const auto& p : f.poses) {
    const double t = testing::to_double(p.time);
    // Off the floor at the scored 1, on it again at the scored 2, no support in between.
    EXPECT_EQ(p.supports.empty(), p.time >= Rational(1) && p.time < Rational(2)) << t;
    if (p.time < Rational(1) || p.time > Rational(2)) continue;
    // Ballistic: horizontal displacement linear in time, height g tau (T - tau) / 2.
    const double tau = (t - 1) * T;
    const body::Vec3 c = at(p, JointName::center_of_gravity);
    EXPECT_NEAR(c.x - c0.x, L * tau / T, 1e-3) << t;
    EXPECT_NEAR(c.y - c0.y, 0.0, 1e-3) << t;
    EXPECT_NEAR(c.z - c0.z, 9.81 * tau * (T - tau) / 2, 1e-3) << t;
  }
  // The apex at 3/2: g T^2 / 8 = 7.66 cm.
  EXPECT_NEAR(at(pose_at(f, Rational(3, 2)), JointName::center_of_gravity).z - c0.z,
              9.81 * T * T / 8, 1e-3);
  // Both feet land one step length forward of where they took off, on the floor.
  for (JointName a : {JointName::left_ankle, JointName::right_ankle}) {
    const body::Vec3 d = at(land, a) - at(lift, a);
    EXPECT_NEAR(d.x, L, 1e-3) << body::name(a);
    EXPECT_NEAR(d.y, 0.0, 1e-3) << body::name(a);
    EXPECT_NEAR(d.z, 0.0, 1e-3) << body::name(a);
  }
  EXPECT_EQ(land.support_points.size(), lift.support_points.size() + 8);  // lift: none
  EXPECT_GT(testing::expect_no_slide(f), 50u);
  testing::expect_bone_lengths(f);
}

// The supporting legs' hip-to-ankle distance, relative to thigh + shank.
double reach_fraction(const network::FigureResult& f, const messages::PoseRecord& p, JointName hip,
                      JointName ankle) {
  const double reach = f.standard.segment(SegmentName::left_thigh).distance +
                       f.standard.segment(SegmentName::left_shank).distance;
  return glm::length(at(p, hip) - at(p, ankle)) / reach;
}

TEST(SupportLevels, HighLiftsTheHeelsLowBendsTheKnees) {
  const auto r = testing::run_program(testing::read_example("support_levels.score"));
  const auto& f = r.figures[0];
  const progression::ProgressionOptions options;
  const auto& p0 = pose_at(f, Rational(0));
  const auto& high = pose_at(f, Rational(1));
  const auto& middle = pose_at(f, Rational(2));
  const auto& low = pose_at(f, Rational(3));
  const testing::PoseGeometry g0{f.standard, p0}, gh{f.standard, high}, gm{f.standard, middle},
      gl{f.standard, low};
  for (auto [foot, ankle, hip] :
       {std::tuple{SegmentName::left_foot, JointName::left_ankle, JointName::left_hip},
        std::tuple{SegmentName::right_foot, JointName::right_ankle, JointName::right_hip}}) {
    const std::size_t toes = g0.spheres(foot) - 1, heel = 0;
    // High: on the balls of the feet: the toe sphere on the floor, the heel well off it, the
    // ankle where turning the flat foot about the toe sphere's centre by high_rise puts it.
    EXPECT_NEAR(gh.sphere(foot, toes).z - gh.radius(foot, toes), 0.0, 1e-3);
    EXPECT_GT(gh.sphere(foot, heel).z - gh.radius(foot, heel), 0.05);
    const body::Vec3 pivot = g0.sphere(foot, toes);
    const body::Vec3 fwd = glm::normalize(flat(pivot - at(p0, ankle)));
    const body::Vec3 expected =
        pivot + body::rotation_about(glm::cross(body::Vec3(0, 0, 1), fwd), options.high_rise) *
                    (at(p0, ankle) - pivot);
    EXPECT_LT(glm::length(at(high, ankle) - expected), 1e-3) << body::name(ankle);
    // The legs as straight on the balls of the feet as flat (middle level).
    EXPECT_NEAR(reach_fraction(f, high, hip, ankle), reach_fraction(f, p0, hip, ankle), 2e-3);
    // Middle again: every sphere on the floor, the ankle back where it stood.
    for (std::size_t i = 0; i < gm.spheres(foot); ++i) {
      EXPECT_NEAR(gm.sphere(foot, i).z - gm.radius(foot, i), 0.0, 1e-3) << i;
      EXPECT_NEAR(gl.sphere(foot, i).z - gl.radius(foot, i), 0.0, 1e-3) << i;  // low: flat
    }
    EXPECT_LT(glm::length(at(middle, ankle) - at(p0, ankle)), 1e-3);
    // Low: hip to ankle low_reach of thigh + shank; the knee bent to what that needs.
    EXPECT_NEAR(reach_fraction(f, low, hip, ankle), options.low_reach, 2e-3) << body::name(ankle);
  }
  const double rise =
      at(high, JointName::center_of_gravity).z - at(p0, JointName::center_of_gravity).z;
  const double ankle_rise = at(high, JointName::left_ankle).z - at(p0, JointName::left_ankle).z;
  EXPECT_GT(ankle_rise, 0.07);
  EXPECT_NEAR(rise, ankle_rise, 5e-3);
  EXPECT_NEAR(at(middle, JointName::center_of_gravity).z, at(p0, JointName::center_of_gravity).z,
              1e-3);
  const double a = f.standard.segment(SegmentName::left_thigh).distance;
  const double b = f.standard.segment(SegmentName::left_shank).distance;
  const double d0 =
      reach_fraction(f, middle, JointName::right_hip, JointName::right_ankle) * (a + b);
  const double d1 = options.low_reach * (a + b);
  // Hip over ankle: the hips drop by the shortening of the legs, the centre of gravity a
  // little less (the thighs and knees come forward and up relative to the hips).
  const double hips = at(middle, JointName::center_hip).z - at(low, JointName::center_hip).z;
  EXPECT_NEAR(hips, d0 - d1, 2e-3);
  const double drop =
      at(middle, JointName::center_of_gravity).z - at(low, JointName::center_of_gravity).z;
  EXPECT_GT(drop, 0.7 * hips);
  EXPECT_LT(drop, hips);
  const body::Vec3 knee = at(low, JointName::right_knee);
  const double flexion =
      body::kPi - std::acos(glm::dot(glm::normalize(at(low, JointName::right_hip) - knee),
                                     glm::normalize(at(low, JointName::right_ankle) - knee)));
  EXPECT_NEAR(flexion, body::kPi - std::acos((a * a + b * b - d1 * d1) / (2 * a * b)), 1e-3);
  EXPECT_GT(testing::expect_no_slide(f), 500u);
  testing::expect_bone_lengths(f);
}

// A walk score and the same walk with every support sign at middle level.
std::pair<network::SimulationResult, network::SimulationResult> walk_and_middle(
    const std::string& score) {
  auto program = testing::read_example(score);
  auto walk = testing::run_program(program);
  for (auto& pi : program.figures[0].progression.instructions) {
    for (auto& sub : pi.action.substreams) {
      for (auto& i : sub.instructions) {
        auto& d = std::get<messages::DirectionSign>(i);
        std::get<messages::CoordinateTriple>(d.direction).level = messages::Level::middle;
      }
    }
  }
  return {std::move(walk), testing::run_program(program)};
}

TEST(SupportLevels, AWalkAtLowLevelGoesOnBentLegs) {
  const auto [low, middle] = walk_and_middle("low_walk.score");
  const auto& fl = low.figures[0];
  const auto& fm = middle.figures[0];
  ASSERT_EQ(fl.poses.size(), fm.poses.size());
  const double reach = fl.standard.segment(SegmentName::left_thigh).distance +
                       fl.standard.segment(SegmentName::left_shank).distance;
  const progression::ProgressionOptions options;
  for (std::size_t k = 0; k < fl.poses.size(); ++k) {
    if (fl.poses[k].time < Rational(1)) continue;  // the first step goes down to low
    const double d = at(fm.poses[k], JointName::center_of_gravity).z -
                     at(fl.poses[k], JointName::center_of_gravity).z;
    EXPECT_GT(d, 0.02) << testing::to_double(fl.poses[k].time);
    EXPECT_LT(d, (options.support_reach - options.low_reach) * reach + 5e-3);
  }
  EXPECT_GT(testing::expect_no_slide(fl), 200u);
  testing::expect_bone_lengths(fl);
}

TEST(SupportLevels, AWalkAtHighLevelGoesOnTheBallsOfTheFeet) {
  const auto [high, middle] = walk_and_middle("high_walk.score");
  const auto& fh = high.figures[0];
  const auto& fm = middle.figures[0];
  ASSERT_EQ(fh.poses.size(), fm.poses.size());
  std::size_t checked = 0;
  for (std::size_t k = 0; k < fh.poses.size(); ++k) {
    const auto& p = fh.poses[k];
    if (p.time < Rational(1)) continue;  // the first step rises from the flat feet
    const double t = testing::to_double(p.time);
    // Every supporting foot stands on its toe sphere, its heel well off the floor.
    const testing::PoseGeometry g{fh.standard, p};
    for (auto [foot, name] : {std::pair{SegmentName::left_foot, "left_ankle:"},
                              std::pair{SegmentName::right_foot, "right_ankle:"}}) {
      bool supports = false;
      for (const auto& s : p.supports) supports = supports || s.rfind(name, 0) == 0;
      if (!supports) continue;
      const std::size_t toes = g.spheres(foot) - 1;
      EXPECT_NEAR(g.sphere(foot, toes).z - g.radius(foot, toes), 0.0, 1e-3) << name << t;
      EXPECT_GT(g.sphere(foot, 0).z - g.radius(foot, 0), 0.05) << name << t;
      ++checked;
    }
    // The centre of gravity runs higher than at middle level, by about the ankle's rise.
    const double d =
        at(p, JointName::center_of_gravity).z - at(fm.poses[k], JointName::center_of_gravity).z;
    EXPECT_GT(d, 0.05) << t;
    EXPECT_LT(d, 0.1) << t;
  }
  EXPECT_GT(checked, 60u);
  EXPECT_GT(testing::expect_no_slide(fh), 100u);
  testing::expect_bone_lengths(fh);
}

}  // namespace
}  // namespace labansim
