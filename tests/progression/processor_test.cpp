// The progression processor driven alone (messages in, replies out, a DirectBodyPort), and the
// turn, the jump and balance through the whole network.
#include "progression/progression_processor.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/progression/score_run.hpp"

namespace labansim {
namespace {

using body::JointName;
using messages::Rational;

using testing::at;

TEST(ProgressionProcessor, AloneItIssuesTheWalksContactsInAdvanceAndKeepsTheSupportingAnkle) {
  const auto program = testing::read_example("walk.score");
  progression::ProgressionProcessor p(program.figures[0].progression);
  auto db = body::BodyDataBase::standard();
  actors::DirectBodyPort port(db);
  auto start = std::get<messages::ProgressReport>(p.handle(messages::ProgressionStart{}, port));
  // Standing on both feet, the left heel striking at 0, and (in advance, with the first
  // instruction) the right foot's release at 1/2 and heel strike at 1.
  using A = messages::GeneratedContact::Action;
  auto has = [&](A a, JointName j, messages::SupportPart part, Rational t) {
    for (const auto& c : start.contacts) {
      if (c.action == a && c.joint == j && c.part == part && c.at == t) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(A::make, JointName::left_ankle, messages::SupportPart::heel, Rational(0)));
  EXPECT_TRUE(has(A::release, JointName::right_ankle, messages::SupportPart::toe, Rational(1, 2)));
  EXPECT_TRUE(has(A::make, JointName::right_ankle, messages::SupportPart::heel, Rational(1)));
  // The stance: the left ankle half a step ahead of the centre of gravity, the right behind.
  const double cog = db.position(JointName::center_of_gravity).x;
  EXPECT_NEAR(db.position(JointName::left_ankle).x - cog, p.step_length() / 2, 0.01);
  EXPECT_LT(db.position(JointName::right_ankle).x, cog);
  const body::Vec3 left = db.position(JointName::left_ankle);
  Rational t(0), elapsed(0);
  for (int k = 0; k < 10; ++k) {
    auto report = std::get<messages::CycleReport>(p.handle(messages::BeginCycle{t, elapsed}, port));
    ASSERT_TRUE(report.shortest_delay);
    // Its delays fall on the generated contact at 1/2 and on the instruction's end at 1.
    const Rational interval = std::min(*report.shortest_delay, Rational(1, 10));
    p.handle(messages::Progress{t, interval}, port);
    t += interval;
    elapsed = interval;
    EXPECT_LT(glm::length(db.position(JointName::left_ankle) - left), 1e-3);
  }
  EXPECT_EQ(t, Rational(1));
  EXPECT_GT(db.position(JointName::center_of_gravity).x, cog + 0.8 * p.step_length());
}

TEST(ProgressionProcessor, AQuarterTurnClockwiseEndsFacingTheRoomsRight) {
  const auto r = testing::run_program(testing::read_example("turn.score"));
  const auto& f = r.figures[0];
  const auto& end = f.poses.back();
  // The pelvis's forward (its cross's X) ends along -Y.
  const body::Mat3& pelvis =
      end.crosses[static_cast<std::size_t>(body::index(body::SegmentName::pelvis))];
  const double yaw = std::atan2(pelvis[0].y, pelvis[0].x) / body::kDegree;
  EXPECT_NEAR(yaw, -90.0, 1.0);
  // The feet swivel on the spot: each ankle stays within its foot's length of where it stood.
  for (JointName a : {JointName::left_ankle, JointName::right_ankle}) {
    EXPECT_LT(glm::length(at(end, a) - at(f.poses.front(), a)), 0.25) << body::name(a);
    EXPECT_NEAR(at(end, a).z, at(f.poses.front(), a).z, 2e-3);
  }
}

TEST(ProgressionProcessor, TheJumpHasNoSupportBetweenItsScoredTimes) {
  const auto r = testing::run_program(testing::read_example("jump.score"));
  const auto& f = r.figures[0];
  double highest = 0;
  const double z0 = at(f.poses.front(), JointName::center_hip).z;
  for (const auto& p : f.poses) {
    const bool air = p.time > Rational(1) && p.time < Rational(2);
    if (air) {
      EXPECT_TRUE(p.supports.empty()) << testing::to_double(p.time);
      EXPECT_GT(at(p, JointName::left_ankle).z, at(f.poses.front(), JointName::left_ankle).z);
      highest = std::max(highest, at(p, JointName::center_hip).z - z0);
    } else {
      EXPECT_FALSE(p.supports.empty()) << testing::to_double(p.time);
    }
  }
  // Ballistic: a quarter second of flight rises g T^2 / 8 = 7.7 cm at its apex.
  EXPECT_NEAR(highest, 9.81 * 0.25 * 0.25 / 8, 0.01);
}

TEST(ProgressionProcessor, BalanceBringsTheCentreOfGravityOverTheSupport) {
  const auto r = testing::run_program(testing::read_example("balance.score"));
  const auto& f = r.figures[0];
  const auto& end = f.poses.back();
  ASSERT_EQ(end.supports.size(), 1u);
  EXPECT_EQ(end.supports[0].rfind("right_ankle", 0), 0u);
  // The left ankle went out to the left; the centre of gravity stays over the right foot:
  // between its heel and toes, within its width.
  const body::Vec3 c = at(end, JointName::center_of_gravity);
  const body::Vec3 ra = at(end, JointName::right_ankle);
  const body::Vec3 rt = at(end, JointName::right_end_of_foot);
  EXPECT_GT(at(end, JointName::left_ankle).y, at(f.poses.front(), JointName::left_ankle).y + 0.1);
  EXPECT_GT(c.x, ra.x - 0.07);
  EXPECT_LT(c.x, rt.x);
  EXPECT_LT(std::abs(c.y - ra.y), 0.05);
}

}  // namespace
}  // namespace labansim
