// §5.2.2's five steps as pure functions, with numbers worked by hand; §5.2's compile of
// contact signs into blocks (tolerances, surround, in passing, maintain / until); §5.2.1's
// choice of delegates (latest sign, the tie rule, the generated instruction).
#include <gtest/gtest.h>

#include "actors/contact_achievement.hpp"
#include "monitor/contact_compile.hpp"
#include "monitor/contact_delegate.hpp"
#include "notation/score.hpp"

namespace labansim::monitor {
namespace {

using body::JointName;
using body::SegmentName;
using body::Vec3;
using messages::Rational;

TEST(ContactSteps, DifferenceVectorAndDistance) {
  const auto d = actors::difference_of(Vec3(1, 2, 3), Vec3(4, 6, 3));
  EXPECT_DOUBLE_EQ(d.vector.x, 3);
  EXPECT_DOUBLE_EQ(d.vector.y, 4);
  EXPECT_DOUBLE_EQ(d.distance, 5);  // step 1: a 3-4-5 triangle
}

TEST(ContactSteps, DistanceInfluenceIsFigure58) {
  // starting difference |0.5 - 0.1| = 0.4; current |0.3 - 0.1| = 0.2: 1 - 0.2/0.4 = 0.5.
  EXPECT_NEAR(actors::distance_influence(0.5, 0.3, 0.1), 0.5, 1e-15);
  // At the lower limit: 1.
  EXPECT_NEAR(actors::distance_influence(0.5, 0.1, 0.1), 1.0, 1e-15);
  // Further apart than at first: the minimum 0.01, not below.
  EXPECT_NEAR(actors::distance_influence(0.5, 0.9, 0.1), 0.01, 1e-15);
  EXPECT_NEAR(actors::distance_influence(0.5, 0.5, 0.1), 0.01, 1e-15);
  // 0.4 -> 0.396: 1 - 0.99 = 0.01 exactly at the floor; 0.39 gives 0.025.
  EXPECT_NEAR(actors::distance_influence(0.4, 0.39, 0.0), 0.025, 1e-12);
}

TEST(ContactSteps, TimeInfluenceIsLinear) {
  EXPECT_DOUBLE_EQ(actors::time_influence(Rational(3, 4), Rational(1)), 0.25);
  EXPECT_DOUBLE_EQ(actors::time_influence(Rational(0), Rational(2)), 1.0);
  EXPECT_DOUBLE_EQ(actors::time_influence(Rational(2), Rational(2)), 0.0);
  EXPECT_DOUBLE_EQ(actors::time_influence(Rational(1, 3), Rational(2, 3)), 0.5);
}

TEST(ContactSteps, InfluenceIsHalfTheProduct) {
  // The 1/2 is a factor ("half of the resulting weight with each contact"), not an exponent:
  // 0.5 x 0.25 x 1/2 = 0.0625 (an exponent would give 0.25).
  EXPECT_DOUBLE_EQ(actors::combined_influence(0.5, 0.25), 0.0625);
  EXPECT_DOUBLE_EQ(actors::combined_influence(1.0, 1.0), 0.5);
}

TEST(ContactSteps, ContactDisplacement) {
  // difference (0.3, 0, 0.4), distance 0.5, lower limit 0.1, influence 0.5:
  // (0.3, 0, 0.4) x 0.4/0.5 x 0.5 = (0.12, 0, 0.16).
  const Vec3 d = actors::contact_displacement(Vec3(0.3, 0, 0.4), 0.5, 0.1, 0.5);
  EXPECT_NEAR(d.x, 0.12, 1e-15);
  EXPECT_NEAR(d.y, 0.0, 1e-15);
  EXPECT_NEAR(d.z, 0.16, 1e-15);
  // Closer than the lower limit: the displacement reverses (the points move apart).
  const Vec3 r = actors::contact_displacement(Vec3(0.05, 0, 0), 0.05, 0.1, 1.0);
  EXPECT_NEAR(r.x, -0.05, 1e-15);
  // Influence 1 with lower limit 0 closes the distance exactly.
  const Vec3 c = actors::contact_displacement(Vec3(0.2, -0.1, 0.3), std::sqrt(0.14), 0.0, 1.0);
  EXPECT_NEAR(c.y, -0.1, 1e-15);
}

TEST(ContactCompile, TolerancesByKind) {
  EXPECT_EQ(tolerance_of(messages::BlockKind::touch).upper, 0.0);
  EXPECT_EQ(tolerance_of(messages::BlockKind::support).lower, 0.0);
  const auto near = tolerance_of(messages::BlockKind::near);
  EXPECT_GT(near.lower, 0.0);
  EXPECT_GT(near.upper, near.lower);
  const auto relate = tolerance_of(messages::BlockKind::relate);
  EXPECT_EQ(relate.lower, 0.0);
  EXPECT_GE(relate.upper, 5.0);
}

messages::Program parse(const std::string& text) {
  auto p = notation::read_score(text, "test.score");
  EXPECT_TRUE(p) << (p ? "" : p.error().render(text));
  return p ? p.value() : messages::Program{};
}

std::vector<CompiledBlock> compile(const messages::Program& p) {
  std::vector<body::BodyDataBase> bodies;
  for (std::size_t i = 0; i < p.figures.size(); ++i)
    bodies.push_back(body::BodyDataBase::standard());
  return compile_contacts(p, bodies, objects_of(p), Rational(10));
}

const char* kSigns = R"(
object "the barre" bar from (0.5, -0.6, 1) to (0.5, 0.6, 1) radius 0.02
figure a {
  stream right wrist {
    direction 1 right middle place proximal right shoulder position
    direction 2 place middle forward proximal right shoulder position
  }
  contacts {
    contact at 3 {
      person a surface from right wrist to right end of hand displacement 1/2 point 1/4 touch maintain
      object "the barre" passive
    }
    contact at 5 {
      person a surface from right wrist to right end of hand displacement 1/2 point 1/4 near
      object "the barre" passive
    }
    contact at 2 {
      person a surface from left wrist to left end of hand displacement 1/2 point 1/4 near in passing
      object "floor" passive
    }
    contact at 4 {
      person a surface from right wrist to right end of hand displacement 1/2 point 1/4 relate surround
      object "the barre" passive
    }
  }
}
)";

TEST(ContactCompile, BlocksTimingAndSurround) {
  const auto blocks = compile(parse(kSigns));
  // Signs in time order: 2 (one block), 3 (one), 4 (surround: three), 5 (one).
  ASSERT_EQ(blocks.size(), 6u);
  const auto& passing = blocks[0].block;
  EXPECT_EQ(passing.at, Rational(2));
  ASSERT_TRUE(passing.until);
  EXPECT_EQ(*passing.until, Rational(2));  // in passing: at = until
  EXPECT_EQ(passing.kind, messages::BlockKind::near);
  EXPECT_GT(passing.lower_limit, 0.0);
  // Maintained from 3 until the next sign for the same pair without "maintain" (at 4).
  const auto& kept = blocks[1];
  EXPECT_TRUE(kept.maintain);
  ASSERT_TRUE(kept.block.until);
  EXPECT_EQ(*kept.block.until, Rational(4));
  EXPECT_EQ(kept.block.lower_limit, 0.0);
  EXPECT_EQ(kept.block.upper_limit, 0.0);
  EXPECT_EQ(kept.block.role, messages::ContactBlock::Role::passive);
  EXPECT_EQ(kept.name_2, "the barre");
  // Surround: three blocks of one sign at displacements 1/4, 1/2, 3/4 of the hand.
  for (int k = 2; k < 5; ++k) {
    EXPECT_EQ(blocks[static_cast<std::size_t>(k)].block.sign, blocks[2].block.sign);
    EXPECT_EQ(blocks[static_cast<std::size_t>(k)].block.kind, messages::BlockKind::relate);
  }
  EXPECT_LT(blocks[2].block.place_1.point.z, blocks[3].block.place_1.point.z);
  EXPECT_LT(blocks[3].block.place_1.point.z, blocks[4].block.place_1.point.z);
  // A plain sign: until nil.
  EXPECT_FALSE(blocks[5].block.until);
  // The surface point is on the skin: at the hand's sphere radius from the bone.
  const auto& p = blocks[1].block.place_1;
  const double off_axis = std::hypot(p.point.x, p.point.y);
  EXPECT_GT(off_axis, 0.005);
  EXPECT_LT(off_axis, 0.08);
}

TEST(ContactDelegate, LatestSignContainingTheContact) {
  const auto p = parse(kSigns);
  const auto db = body::BodyDataBase::standard();
  const auto timeline = direction_timeline(p.figures[0], db.rooting());
  ASSERT_EQ(timeline.size(), 2u);
  EXPECT_EQ(timeline[1].start, Rational(1));
  EXPECT_EQ(timeline[1].duration, Rational(2));
  // At 3: the sign from 1 to 3 holds the hand in its scope (shoulder -> wrist -> hand).
  auto d = choose_delegate(timeline, db.rooting(), SegmentName::right_hand, Rational(3));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->processor, JointName::right_wrist);
  EXPECT_EQ(d->start, Rational(1));
  // At 1: the latest sign before 1 starts at 0 and ends at 1: it contains the contact time.
  d = choose_delegate(timeline, db.rooting(), SegmentName::right_hand, Rational(1));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->start, Rational(0));
  // At 4: the latest sign before 4 ended at 3: none; nor for the left hand (no stream).
  EXPECT_FALSE(choose_delegate(timeline, db.rooting(), SegmentName::right_hand, Rational(4)));
  EXPECT_FALSE(choose_delegate(timeline, db.rooting(), SegmentName::left_hand, Rational(1)));
  // The generated instruction goes to the distal joint of the segment, fixed end three up.
  EXPECT_EQ(distal_joint(db.rooting(), SegmentName::left_hand), JointName::left_end_of_hand);
  EXPECT_EQ(default_fixed_end(db.rooting(), JointName::left_end_of_hand), JointName::left_shoulder);
  // The compile records it: no sign, the distal joint as delegate.
  const auto blocks = compile(p);
  EXPECT_FALSE(blocks[0].sign_1);
  EXPECT_EQ(*blocks[0].block.delegate_1, JointName::left_end_of_hand);
  ASSERT_TRUE(blocks[1].sign_1);
  EXPECT_EQ(*blocks[1].block.delegate_1, JointName::right_wrist);
  EXPECT_EQ(blocks[1].block.duration_interval_1, Rational(2));  // at 3 - start 1
}

TEST(ContactDelegate, TieRuleClosestJointThenFurthestScopeJoint) {
  const auto db = body::BodyDataBase::standard();
  const auto& r = db.rooting();
  // Three processors whose signs contain the contact at 2 and hold the hand in scope.
  std::vector<TimedDirection> t = {
      {JointName::right_elbow, Rational(1), Rational(2), JointName::right_shoulder,
       JointName::right_shoulder, 0},
      {JointName::right_wrist, Rational(0), Rational(3), JointName::right_shoulder,
       JointName::right_shoulder, 0},
      {JointName::right_end_of_hand, Rational(1, 2), Rational(2), JointName::right_wrist,
       JointName::right_wrist, 0},
  };
  std::sort(t.begin(), t.end(),
            [](const auto& a, const auto& b) { return a.processor < b.processor; });
  // The wrist and the end of the hand both touch the hand segment (distance 0); the wrist's
  // augmented scope joint (shoulder) lies further from the hand than the end of hand's (wrist).
  auto d = choose_delegate(t, r, SegmentName::right_hand, Rational(2));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->processor, JointName::right_wrist);
  // Give the end of hand the shoulder too: equal again; the later start (1/2) wins.
  for (auto& x : t)
    if (x.processor == JointName::right_end_of_hand)
      x.augmented_scope_joint = JointName::right_shoulder;
  d = choose_delegate(t, r, SegmentName::right_hand, Rational(2));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->processor, JointName::right_end_of_hand);
  // For a point on the upper arm the elbow is closest.
  d = choose_delegate(t, r, SegmentName::right_upper_arm, Rational(2));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->processor, JointName::right_elbow);
}

}  // namespace
}  // namespace labansim::monitor
