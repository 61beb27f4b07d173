// §6 the progression registers: ground, step and jump on hand-made streams, and the contact
// instructions generated for the §2.4 walk, exactly.
#include "progression/registers.hpp"

#include <gtest/gtest.h>

#include "tests/progression/score_run.hpp"

namespace labansim::progression {
namespace {

using body::JointName;
using messages::Rational;

messages::ProgressionInstruction sign(JointName agent, Rational start, Rational duration) {
  messages::DirectionSign d;
  d.duration = duration;
  d.direction = messages::CoordinateTriple{messages::Horizontal::place, messages::Level::middle,
                                           messages::Sagittal::forward};
  d.proximal_joint = agent == JointName::left_ankle ? JointName::left_hip : JointName::right_hip;
  d.kind = messages::DescriptionKind::movement;
  messages::ProgressionInstruction pi;
  pi.agent = agent;
  pi.start = start;
  pi.action.substreams.push_back(messages::Substream{{d}});
  return pi;
}

Between between_after(const messages::ProgressionStream& s, JointName j, std::size_t k) {
  return register_sequence(s, j, Rational(0)).at(k).between;
}

TEST(Registers, AbuttingSignsOfOneJointAreGround) {
  messages::ProgressionStream s{{sign(JointName::left_ankle, Rational(0), Rational(1)),
                                 sign(JointName::left_ankle, Rational(1), Rational(1))}};
  const auto seq = register_sequence(s, JointName::left_ankle, Rational(0));
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_EQ(seq[1].begin, Rational(0));
  EXPECT_EQ(seq[1].onset, Rational(1));
  EXPECT_EQ(seq[1].between, Between::ground);
}

TEST(Registers, AGapCoveredByAnotherJointIsAStepAndAnUncoveredGapAJump) {
  // The walk: the right ankle's gap [0, 1) is covered by the left's sign: step.
  messages::ProgressionStream walk{{sign(JointName::left_ankle, Rational(0), Rational(1)),
                                    sign(JointName::right_ankle, Rational(1), Rational(1))}};
  EXPECT_EQ(between_after(walk, JointName::right_ankle, 0), Between::step);
  // The left ankle, with nothing prepared, is freed when the right takes the weight: step.
  EXPECT_EQ(between_after(walk, JointName::left_ankle, 1), Between::step);
  // The right ankle at the end: nothing follows anywhere: ground.
  EXPECT_EQ(between_after(walk, JointName::right_ankle, 1), Between::ground);
  // Both feet [0, 1) then [2, 3): nobody supports in [1, 2): jump.
  messages::ProgressionStream jump{{sign(JointName::left_ankle, Rational(0), Rational(1)),
                                    sign(JointName::right_ankle, Rational(0), Rational(1)),
                                    sign(JointName::left_ankle, Rational(2), Rational(1)),
                                    sign(JointName::right_ankle, Rational(2), Rational(1))}};
  EXPECT_EQ(between_after(jump, JointName::left_ankle, 1), Between::jump);
  EXPECT_EQ(between_after(jump, JointName::right_ankle, 1), Between::jump);
  // A gap of the left covered by the right only partly still has a support: step.
  messages::ProgressionStream partly{{sign(JointName::left_ankle, Rational(0), Rational(1)),
                                      sign(JointName::right_ankle, Rational(3, 2), Rational(1, 4)),
                                      sign(JointName::left_ankle, Rational(2), Rational(1))}};
  EXPECT_EQ(between_after(partly, JointName::left_ankle, 1), Between::step);
}

TEST(Registers, WaitingForTheFirstSignIsStandingNotAJump) {
  // The walk one unit late: nothing supports in [0, 1), but nothing ended before it either.
  messages::ProgressionStream late{{sign(JointName::left_ankle, Rational(1), Rational(1)),
                                    sign(JointName::right_ankle, Rational(2), Rational(1))}};
  EXPECT_EQ(between_after(late, JointName::left_ankle, 0), Between::ground);
  EXPECT_EQ(between_after(late, JointName::right_ankle, 0), Between::step);
  const Plan plan = plan_progression(late, {JointName::left_ankle, JointName::right_ankle},
                                     Rational(0), Rational(1, 2));
  using A = messages::GeneratedContact::Action;
  // The walk's contacts, one unit later: no release before the first sign's half.
  ASSERT_FALSE(plan.contacts.empty());
  EXPECT_EQ(plan.contacts.front(),
            (messages::GeneratedContact{A::release, JointName::right_ankle,
                                        messages::SupportPart::toe, Rational(3, 2)}));
}

TEST(Registers, TheWalksGeneratedContactsAreThePapers) {
  const auto program = testing::read_example("walk.score");
  const Plan plan = plan_progression(program.figures.at(0).progression,
                                     {JointName::left_ankle, JointName::right_ankle}, Rational(0),
                                     Rational(1, 2));
  using A = messages::GeneratedContact::Action;
  // §2.4: "one to break the right foot contact with the floor at time 0.5, and the second to
  // achieve a right heel contact with the floor at time 1.0"; then the left foot is freed
  // halfway through the right's sign.
  const std::vector<messages::GeneratedContact> expected = {
      {A::release, JointName::right_ankle, messages::SupportPart::toe, Rational(1, 2)},
      {A::make, JointName::right_ankle, messages::SupportPart::heel, Rational(1)},
      {A::release, JointName::left_ankle, messages::SupportPart::toe, Rational(3, 2)},
  };
  EXPECT_EQ(plan.contacts, expected);
  ASSERT_EQ(plan.swings.size(), 2u);
  EXPECT_FALSE(plan.swings[0].land.has_value());  // the left: lifted free at the end
  EXPECT_EQ(plan.swings[0].swing_end, Rational(2));
}

TEST(Registers, TheJumpLeavesAndLandsAtTheScoredTimes) {
  const auto program = testing::read_example("jump.score");
  const Plan plan = plan_progression(program.figures.at(0).progression,
                                     {JointName::left_ankle, JointName::right_ankle}, Rational(0),
                                     Rational(1, 2));
  using A = messages::GeneratedContact::Action;
  ASSERT_EQ(plan.contacts.size(), 4u);
  for (const auto& c : plan.contacts) {
    EXPECT_EQ(c.at, c.action == A::release ? Rational(1) : Rational(2));
  }
}

TEST(Registers, AStepAtHighLevelLandsOnTheToesAndAtMiddleOnTheHeel) {
  const auto high = testing::read_example("high_walk.score");
  const auto low = testing::read_example("low_walk.score");
  using A = messages::GeneratedContact::Action;
  auto landing = [](const messages::Program& p, JointName j, Rational at) {
    const auto plan =
        plan_progression(p.figures[0].progression, {JointName::left_ankle, JointName::right_ankle},
                         Rational(0), Rational(1, 2));
    for (const auto& c : plan.contacts) {
      if (c.action == A::make && c.joint == j && c.at == at) return c.part;
    }
    throw std::runtime_error("no landing");
  };
  EXPECT_EQ(landing(high, JointName::right_ankle, Rational(1)), messages::SupportPart::toe);
  EXPECT_EQ(landing(high, JointName::left_ankle, Rational(2)), messages::SupportPart::toe);
  EXPECT_EQ(landing(low, JointName::right_ankle, Rational(1)), messages::SupportPart::heel);
}

}  // namespace
}  // namespace labansim::progression
