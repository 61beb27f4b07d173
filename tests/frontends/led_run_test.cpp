// Our LED scores (examples/led/) run through the whole network: steps land where their
// direction says, no supporting foot slides more than 1 mm, arm signs reach their direction
// within 2 degrees, turns end within 1 degree of their amount.
#include <gtest/gtest.h>

#include "../progression/score_run.hpp"
#include "actors/direction_vector.hpp"
#include "monitor/contact_processor.hpp"
#include "frontends/led_compile.hpp"
#include "frontends/led_score.hpp"
#include "frontends_support.hpp"

namespace labansim::frontends {
namespace {

using body::JointName;
using messages::Rational;

struct LedRunResult {
  messages::Program program;
  network::SimulationResult result;
};

/// An LED example run with a frame every pixel (the time unit).
LedRunResult run_led(const std::string& name) {
  const auto path = fe_testing::led_examples() / name;
  const std::string text = fe_testing::file_text(path);
  auto reading = read_program(path.string(), text);
  if (!reading) throw std::runtime_error(reading.error().render(text));
  LedRunResult r;
  r.program = reading.value().program;
  const Rational per_pixel = *r.program.settings.seconds_per_time_unit;
  r.result = fe_testing::simulate(r.program, Rational(1) / per_pixel);
  return r;
}

/// No foot that supports in two successive frames slides: each of its spheres on the floor
/// keeps its place within 1 mm (a foot that lands or lifts between them is not supporting in
/// both). `swivels`: a foot may turn on the spot instead, its spheres' centre kept within 1 mm.
struct Slide {
  double time;
  double metres;
};
/// The slides above 1 mm (none expected but where a test names them).
std::vector<Slide> slides(const network::FigureResult& f, bool swivels = false) {
  std::vector<Slide> out;
  std::size_t compared = 0;
  for (std::size_t k = 1; k < f.poses.size(); ++k) {
    const testing::PoseGeometry g0{f.standard, f.poses[k - 1]}, g1{f.standard, f.poses[k]};
    for (auto [foot, name] : {std::pair{body::SegmentName::left_foot, "left_ankle"},
                              std::pair{body::SegmentName::right_foot, "right_ankle"}}) {
      if (!testing::supports(f.poses[k - 1], name) || !testing::supports(f.poses[k], name)) continue;
      const double t = messages::to_double(f.poses[k].time);
      if (swivels) {
        ++compared;
        const double d = glm::length(testing::floor_centre(g1, foot) - testing::floor_centre(g0, foot));
        if (d >= 1e-3) out.push_back({t, d});
        continue;
      }
      double worst = 0;
      for (std::size_t i = 0; i < g1.spheres(foot); ++i) {
        const body::Vec3 a = g0.sphere(foot, i), b = g1.sphere(foot, i);
        const double r = g1.radius(foot, i);
        if (a.z - r > 1e-3 || b.z - r > 1e-3) continue;
        ++compared;
        worst = std::max(worst, glm::length(body::Vec3(b.x - a.x, b.y - a.y, 0.0)));
      }
      if (worst >= 1e-3) out.push_back({t, worst});
    }
  }
  EXPECT_GT(compared, 0u);
  return out;
}

void expect_no_slide(const network::FigureResult& f, bool swivels = false) {
  for (const Slide& s : slides(f, swivels)) {
    ADD_FAILURE() << f.name << ": a supporting foot slides " << s.metres * 1000 << " mm at " << s.time;
  }
}

const messages::PoseRecord& last(const network::FigureResult& f) { return f.poses.back(); }

body::Vec3 cog(const messages::PoseRecord& p) { return fe_testing::joint(p, JointName::center_of_gravity); }

double heading_degrees(const messages::PoseRecord& p) {
  return fe_testing::heading(p) / body::kDegree;
}

TEST(LedRun, WalkForwardMovesTheCentreOfGravityForward) {
  const LedRunResult r = run_led("walk_forward.lbn");
  const auto& f = r.result.figures.front();
  const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
  EXPECT_GT(moved.x, 0.5);
  EXPECT_LT(std::abs(moved.y), 0.1);
  expect_no_slide(f);
}

TEST(LedRun, WalkBackwardMovesItBackward) {
  const LedRunResult r = run_led("walk_backward.lbn");
  const auto& f = r.result.figures.front();
  const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
  EXPECT_LT(moved.x, -0.4);
  EXPECT_LT(std::abs(moved.y), 0.1);
  // Each step lands on the ball of the foot (Hutchinson), its toe sphere on the floor and its
  // heel more than 2 cm up, and its toe sphere keeps its place as the heel lowers.
  expect_no_slide(f);
  int balls = 0;
  for (std::size_t k = 1; k < f.poses.size(); ++k) {
    for (auto [foot, name] : {std::pair{body::SegmentName::left_foot, "left_ankle"},
                              std::pair{body::SegmentName::right_foot, "right_ankle"}}) {
      if (testing::supports(f.poses[k - 1], name) || !testing::supports(f.poses[k], name)) continue;
      const testing::PoseGeometry g{f.standard, f.poses[k]};
      const std::size_t toe = g.spheres(foot) - 1;
      EXPECT_NEAR(g.sphere(foot, toe).z - g.radius(foot, toe), 0.0, 1e-3) << name;
      EXPECT_GT(g.sphere(foot, 0).z - g.radius(foot, 0), 0.02) << name;
      ++balls;
    }
  }
  EXPECT_EQ(balls, 3);  // the right, left and right foot's landings (the first step is in place)
}

TEST(LedRun, SideStepsMoveItSideways) {
  for (const auto& [name, sense] : {std::pair{"side_right.lbn", -1.0}, std::pair{"side_left.lbn", 1.0}}) {
    const LedRunResult r = run_led(name);
    const auto& f = r.result.figures.front();
    const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
    EXPECT_GT(sense * moved.y, 0.15) << name;
    EXPECT_LT(std::abs(moved.x), 0.1) << name;
    expect_no_slide(f);
  }
}

TEST(LedRun, DiagonalStepsMoveItForward) {
  const LedRunResult r = run_led("diagonal_forward.lbn");
  const auto& f = r.result.figures.front();
  const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
  EXPECT_GT(moved.x, 0.4);
  expect_no_slide(f);
}

TEST(LedRun, LevelsAndLegGesturesDoNotSlide) {
  for (const char* name : {"support_levels.lbn", "leg_gestures.lbn"}) {
    const LedRunResult r = run_led(name);
    expect_no_slide(r.result.figures.front());
  }
}

TEST(LedRun, APivotTurnsAQuarterClockwise) {
  const LedRunResult r = run_led("pivot_quarter.lbn");
  const auto& f = r.result.figures.front();
  EXPECT_NEAR(testing::wrapped(heading_degrees(last(f)) - heading_degrees(f.poses.front())), -90, 1);
  // The pivoting foot turns on the spot.
  expect_no_slide(f, true);
}

TEST(LedRun, AHalfTurnTurnsAHalfCounterclockwise) {
  const LedRunResult r = run_led("turn_half.lbn");
  const auto& f = r.result.figures.front();
  EXPECT_NEAR(std::abs(testing::wrapped(heading_degrees(last(f)) - heading_degrees(f.poses.front()))),
              180, 1);
  expect_no_slide(f, true);
}

TEST(LedRun, ASpotTurnTurnsAQuarterClockwiseOnTheRightFoot) {
  const LedRunResult r = run_led("spot_turn.lbn");
  const auto& f = r.result.figures.front();
  EXPECT_NEAR(testing::wrapped(heading_degrees(last(f)) - heading_degrees(f.poses.front())), -90, 1);
  expect_no_slide(f, true);
}

TEST(LedRun, TheStartingFacingTurnsTheWalk) {
  const LedRunResult r = run_led("facing_start.lbn");
  const auto& f = r.result.figures.front();
  // A starting facing, not a turn: the figure faces the room's right in the first frame.
  EXPECT_NEAR(testing::wrapped(heading_degrees(f.poses.front())), -90, 1);
  EXPECT_NEAR(testing::wrapped(heading_degrees(last(f))), -90, 1);
  const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
  EXPECT_LT(moved.y, -0.2);  // toward the room's right
}

/// Whether the standard body's shoulder admits a straight arm along `v` (the figure's cross:
/// the collarbone is at rest in our scores).
bool reachable(const body::BodyDataBase& db, JointName wrist, const body::Vec3& v) {
  const auto upper = wrist == JointName::left_wrist ? body::SegmentName::left_upper_arm
                                                    : body::SegmentName::right_upper_arm;
  const auto& seg = db.segment(upper);
  return seg.stop(glm::transpose(db.segment(seg.reference).frame) * v);
}

/// Every arm direction sign of a program: at its end, shoulder -> wrist within 2 degrees of
/// its direction (sphere convention) in the figure's cross, where the shoulder admits it.
void expect_arms_reach(const LedRunResult& r, int expected_unreachable = 0) {
  const auto& f = r.result.figures.front();
  int checked = 0, unreachable = 0;
  for (const auto& js : r.program.figures.front().streams) {
    if (js.joint != JointName::left_wrist && js.joint != JointName::right_wrist) continue;
    const JointName shoulder =
        js.joint == JointName::left_wrist ? JointName::left_shoulder : JointName::right_shoulder;
    Rational t{0};
    for (const auto& in : std::get<messages::Substream>(js.stream.elements.front()).instructions) {
      t += messages::duration_of(in);
      const auto* d = std::get_if<messages::DirectionSign>(&in);
      if (d == nullptr) continue;
      const auto goal = actors::resolve_direction(d->direction, messages::CoordinateConvention::sphere,
                                                  std::nullopt);
      ASSERT_TRUE(goal.unit);
      if (std::holds_alternative<messages::CoordinateTriple>(d->direction) &&
          !reachable(f.standard, js.joint, *goal.unit)) {
        ++unreachable;
        continue;
      }
      const auto& pose = fe_testing::pose_at(f, t);
      const body::Vec3 arm = fe_testing::in_figure(
          pose, fe_testing::joint(pose, js.joint) - fe_testing::joint(pose, shoulder));
      EXPECT_LT(fe_testing::degrees_between(arm, *goal.unit), 2.0)
          << body::name(js.joint) << " at " << messages::to_double(t);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_EQ(unreachable, expected_unreachable);
}

TEST(LedRun, ArmSignsReachTheirDirection) {
  for (const auto& [name, unreachable] : {std::pair{"arms_sequence.lbn", 0},
                                           std::pair{"arms_diagonals.lbn", 2},
                                           std::pair{"arms_bent.lbn", 0}}) {
    SCOPED_TRACE(name);
    expect_arms_reach(run_led(name), unreachable);
  }
}

TEST(LedRun, TwoStavesAreTwoFiguresWhoseHandsJoin) {
  const LedRunResult r = run_led("two_figures.lbn");
  ASSERT_EQ(r.result.figures.size(), 2u);
  for (const auto& f : r.result.figures) {
    const body::Vec3 moved = cog(last(f)) - cog(f.poses.front());
    EXPECT_GT(moved.x, 0.5) << f.name;
  }
  for (const auto& f : r.result.figures) expect_no_slide(f);
  // The hold is made and kept until the release.
  bool made = false, maintained = false;
  for (const auto& c : r.result.figures.front().contacts) {
    made = made || c.status == monitor::ContactRecord::Status::made;
    maintained = maintained || c.status == monitor::ContactRecord::Status::maintained;
  }
  EXPECT_TRUE(made);
  EXPECT_TRUE(maintained);
}

/// The turning scores' feet turn on the spot: their floor centres are compared.
bool turns_on_the_spot(const std::string& name) {
  return name == "pivot_quarter.lbn" || name == "turn_half.lbn" || name == "spot_turn.lbn";
}

class EveryLedScore : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryLedScore, NoSupportingFootSlidesMoreThanAMillimetre) {
  const LedRunResult r = run_led(GetParam());
  for (const auto& f : r.result.figures) expect_no_slide(f, turns_on_the_spot(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(LedRun, EveryLedScore,
                         ::testing::ValuesIn(fe_testing::files_in(fe_testing::led_examples(),
                                                                  ".lbn")),
                         [](const auto& info) { return fe_testing::test_name(info.param); });

TEST(LedRun, ThereAreSixteenScores) {
  EXPECT_EQ(fe_testing::files_in(fe_testing::led_examples(), ".lbn").size(), 16u);
}

}  // namespace
}  // namespace labansim::frontends
