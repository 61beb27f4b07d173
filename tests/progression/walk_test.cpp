// The paper's walk (§2.4, examples/walk.score) through the whole network, in numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using messages::Rational;

const network::SimulationResult& walk() {
  static const auto r = testing::run_program(testing::read_example("walk.score"));
  return r;
}

using testing::at;

const messages::PoseRecord& pose_at(const Rational& t) {
  for (const auto& p : walk().figures[0].poses) {
    if (p.time == t) return p;
  }
  throw std::runtime_error("no pose");
}

TEST(Walk, TheRightFootBreaksContactAtHalfAndItsHeelStrikesAtOne) {
  // Frames come every 1/25, the simulation interval here.
  // 1/2 is a cycle boundary between the frames 12/25 and 13/25.
  EXPECT_TRUE(testing::supports(pose_at(Rational(12, 25)), "right_ankle"));
  EXPECT_FALSE(testing::supports(pose_at(Rational(13, 25)), "right_ankle"));
  EXPECT_FALSE(testing::supports(pose_at(Rational(24, 25)), "right_ankle"));
  EXPECT_TRUE(testing::supports(pose_at(Rational(1)), "right_ankle"));
  // The left foot supports throughout its sign and is freed at 3/2.
  for (const auto& p : walk().figures[0].poses) {
    if (p.time <= Rational(1)) {
      EXPECT_TRUE(testing::supports(p, "left_ankle")) << testing::to_double(p.time);
    }
    if (p.time > Rational(3, 2)) {
      EXPECT_FALSE(testing::supports(p, "left_ankle"));
    }
  }
}

TEST(Walk, TheSupportingAnkleDoesNotMoveWhileItCarriesTheSign) {
  // §2.4: "the feet do not move with respect to the floor during a forward direction sign".
  const auto& poses = walk().figures[0].poses;
  const body::Vec3 left = at(pose_at(Rational(0)), JointName::left_ankle);
  const body::Vec3 right = at(pose_at(Rational(1)), JointName::right_ankle);
  for (const auto& p : poses) {
    if (p.time <= Rational(1)) {
      EXPECT_LT(glm::length(at(p, JointName::left_ankle) - left), 1e-3)
          << testing::to_double(p.time);
    }
    if (p.time >= Rational(1)) {
      EXPECT_LT(glm::length(at(p, JointName::right_ankle) - right), 1e-3)
          << testing::to_double(p.time);
    }
  }
  // The right heel lands about one step ahead of the left ankle: the default step length is
  // 0.45 leg lengths (hip height), and a landing is shortened to the leg's reach.
  const double step = right.x - left.x;
  const double length = 0.45 * walk().figures[0].standard.position(JointName::left_hip).z;
  EXPECT_GT(step, 0.85 * length);
  EXPECT_LT(step, 1.05 * length);
}

TEST(Walk, NoSupportingFootMovesOnTheFloor) {
  // Each support point of a foot (the floor point below a sphere touching the floor) stays
  // within 1 mm of where that point was in the previous frame while the foot supports.
  const auto& poses = walk().figures[0].poses;
  std::size_t compared = 0;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    for (const auto& s : poses[k].support_points) {
      double nearest = 1e9;
      bool before = false;
      for (const auto& q : poses[k - 1].support_points) {
        if (q.joint != s.joint) continue;
        before = true;
        nearest = std::min(nearest, glm::length(q.point - s.point));
      }
      if (!before) continue;  // it has just landed
      ++compared;
      EXPECT_LT(nearest, 1e-3) << body::name(s.joint) << " at "
                               << testing::to_double(poses[k].time);
    }
  }
  EXPECT_GT(compared, 100u);
}

TEST(Walk, ItEndsBalancedOverTheRightFoot) {
  const auto& end = walk().figures[0].poses.back();
  std::vector<body::Vec3> right;
  for (const auto& s : end.support_points) {
    EXPECT_EQ(s.joint, JointName::right_ankle);
    right.push_back(s.point);
  }
  ASSERT_GE(right.size(), 3u);
  // Inside the contact area: within the bounding box of the right foot's floor points (the
  // foot points forward, so the box is its area).
  const body::Vec3 c = at(end, JointName::center_of_gravity);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& p : right) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  EXPECT_GE(c.x, x0);
  EXPECT_LE(c.x, x1);
  EXPECT_NEAR(c.y, (y0 + y1) / 2, 0.03);
}

TEST(Walk, TheCentreOfGravityAdvancesMonotonicallyByAboutTwoSteps) {
  const auto& poses = walk().figures[0].poses;
  double previous = -1e9;
  for (const auto& p : poses) {
    const double x = at(p, JointName::center_of_gravity).x;
    EXPECT_GE(x, previous - 1e-9) << testing::to_double(p.time);
    previous = x;
  }
  const double step = at(pose_at(Rational(1)), JointName::right_ankle).x -
                      at(pose_at(Rational(0)), JointName::left_ankle).x;
  const double advance = at(poses.back(), JointName::center_of_gravity).x -
                         at(poses.front(), JointName::center_of_gravity).x;
  // §2.4 reading (docs/progression.md): 1.5 steps plus the offset of the right foot's contact
  // centre ahead of its ankle, since the walk ends balanced over the right foot.
  EXPECT_GT(advance, 1.5 * step);
  EXPECT_LT(advance, 2.0 * step);
}

TEST(Walk, EveryBoneKeepsItsLength) {
  const auto& f = walk().figures[0];
  for (const auto& p : f.poses) {
    for (int i = 0; i < body::kBodySegmentCount; ++i) {
      const auto s = body::segment_at(i);
      const auto e = body::anatomical_ends(s);
      const double l = glm::length(at(p, e.distal) - at(p, e.proximal));
      const double l0 = f.standard.segment(s).distance;
      EXPECT_NEAR(l / l0, 1.0, 1e-9) << body::name(s);
    }
  }
}

TEST(Walk, TheArmsEndAsFigure211Says) {
  const auto& end = walk().figures[0].poses.back();
  const body::Vec3 lw = at(end, JointName::left_wrist) - at(end, JointName::left_shoulder);
  const body::Vec3 rw = at(end, JointName::right_wrist) - at(end, JointName::right_shoulder);
  // Left wrist straight below the left shoulder; right wrist forward and low.
  EXPECT_LT(std::hypot(lw.x, lw.y), 0.03);
  EXPECT_LT(lw.z, -0.4);
  EXPECT_GT(rw.x, 0.1);
  EXPECT_LT(rw.z, -0.1);
}

TEST(Walk, OneUnitLateItStandsUntilItsFirstSignAndThenWalksTheSame) {
  // Two steps of the walk's legs, from 0 and from 1: before its first sign the body stands
  // (docs/progression.md "Registers"), then it does what the early one did, one unit later.
  const auto steps = [](int from) {
    const std::string s0 = std::to_string(from), s1 = std::to_string(from + 1);
    return "seconds per time unit 1\nconvention cube\nfigure w { progression {\n"
           "agent left ankle start " +
           s0 +
           " { direction 1 place middle forward proximal left hip movement }\n"
           "agent right ankle start " +
           s1 + " { direction 1 place middle forward proximal right hip movement } } }\n";
  };
  const auto early = notation::read_score(steps(0), "early.score");
  const auto late = notation::read_score(steps(1), "late.score");
  ASSERT_TRUE(early && late);
  const auto e = testing::run_program(early.value()).figures[0];
  const auto l = testing::run_program(late.value()).figures[0];
  const auto& first = testing::pose_at(l, Rational(0));
  for (const auto& p : l.poses) {
    if (p.time > Rational(1)) break;
    for (std::size_t j = 0; j < p.joints.size(); ++j)
      EXPECT_LT(glm::length(p.joints[j] - first.joints[j]), 1e-6) << messages::to_double(p.time);
    EXPECT_EQ(p.supports.size(), first.supports.size()) << messages::to_double(p.time);
  }
  // Then it walks from its standing stance (not the §2.4 stance "in the midst of the walk" that
  // a sign at 0 gets): the walk's contact times one unit later, the centre of gravity forward
  // monotonically to about where the early one ends, no support sliding, bones constant.
  EXPECT_TRUE(testing::supports(testing::pose_at(l, Rational(37, 25)), "right_ankle"));
  EXPECT_FALSE(testing::supports(testing::pose_at(l, Rational(38, 25)), "right_ankle"));
  EXPECT_TRUE(testing::supports(testing::pose_at(l, Rational(2)), "right_ankle"));
  double x = -1;
  for (const auto& p : l.poses) {
    const double cx = at(p, JointName::center_of_gravity).x;
    EXPECT_GE(cx, x - 1e-9) << messages::to_double(p.time);
    x = cx;
  }
  EXPECT_NEAR(x, at(e.poses.back(), JointName::center_of_gravity).x, 0.03);
  testing::expect_no_slide(l);
  testing::expect_bone_lengths(l);
}

TEST(Walk, TheSameForOneTwoAndFourThreads) {
  const auto program = testing::read_example("walk.score");
  const auto one = testing::run_program(program, 1);
  for (int threads : {2, 4}) {
    const auto other = testing::run_program(program, threads);
    ASSERT_EQ(one.figures[0].poses.size(), other.figures[0].poses.size());
    for (std::size_t k = 0; k < one.figures[0].poses.size(); ++k) {
      EXPECT_EQ(one.figures[0].poses[k].joints, other.figures[0].poses[k].joints);
      EXPECT_EQ(one.figures[0].poses[k].supports, other.figures[0].poses[k].supports);
    }
    EXPECT_EQ(one.figures[0].record.size(), other.figures[0].record.size());
  }
}

}  // namespace
}  // namespace labansim
