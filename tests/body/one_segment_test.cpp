// MOVE's in-place one-segment path (body/one_segment.cpp) against the general path
// (detail::move_general): where it applies, the same data base bit for bit (frames, relation
// registers, every joint's location) and the same result; where it declines (a stop function,
// a twist limit or a forbidden direction met), nothing changed. Under several rootings (so
// that segments run backward and references move), for every joint.
#include <gtest/gtest.h>

#include <random>

#include "body/candidate.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using testing::random_unit;

bool same_bits(const BodyDataBase& a, const BodyDataBase& b) {
  if (a.pose().root_position != b.pose().root_position) return false;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.pose().frames[k] != b.pose().frames[k]) return false;
    const Segment& sa = a.segment(segment_at(i));
    const Segment& sb = b.segment(segment_at(i));
    if (sa.twist.current != sb.twist.current || sa.orientation != sb.orientation) return false;
  }
  for (int i = 0; i < kJointCount; ++i) {
    if (a.position(joint_at(i)) != b.position(joint_at(i))) return false;
  }
  return true;
}

TEST(OneSegmentMove, InPlaceEqualsGeneralPathBitForBit) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  int applied = 0, declined = 0, declined_limited = 0, applied_short = 0, reversed = 0;
  for (J root : {J::center_hip, J::left_ankle, J::right_end_of_hand, J::head}) {
    auto db = BodyDataBase::standard();
    db.reroot(root);
    for (int i = 0; i < kBodyJointCount; ++i) {
      const J joint = joint_at(i);
      const auto parent = db.rooting().parent(joint);
      if (!parent) continue;
      const SegmentName s = *db.rooting().proximal_segment(joint);
      const double length = db.segment(s).distance;
      for (int step = 0; step < 40; ++step) {
        // A hold (the current position), small steps from it (as joint processors move), and
        // targets anywhere around the fixed end, some off the segment's sphere.
        const Vec3 here = db.position(joint);
        const Vec3 target = step % 5 == 0 ? here
                            : step % 5 == 4
                                ? db.position(*parent) + random_unit(rng) * length * (0.5 + u(rng))
                                : here + random_unit(rng) * 0.15 * length * u(rng);
        BodyDataBase fast = db, general = db;
        PrimitiveResult r;
        const PrimitiveResult g = detail::move_general(general, joint, target, *parent);
        if (detail::move_one_in_place(fast, joint, target, *parent, r)) {
          ++applied;
          reversed += !db.rooting().forward(s);
          applied_short += !r.completed;
          ASSERT_TRUE(same_bits(fast, general)) << name(joint) << " root " << name(root);
          ASSERT_EQ(r.completed, g.completed);
          ASSERT_EQ(r.limits, g.limits);
          ASSERT_EQ(r.residual, g.residual);
          ASSERT_NO_FATAL_FAILURE(testing::expect_within_limits(fast));
        } else {
          ++declined;
          ASSERT_TRUE(same_bits(fast, db)) << name(joint) << " root " << name(root);
          declined_limited += !g.completed;
          // move() is then the general path.
          const PrimitiveResult m = move(fast, joint, target, *parent);
          ASSERT_EQ(m.limits, g.limits);
          ASSERT_TRUE(same_bits(fast, general));
        }
        // Walk on along the general path; now and then the segments beyond are turned by
        // another primitive, so that relations and twists vary.
        db = general;
        if (step % 6 == 5) {
          const auto& distal = db.rooting().distal_segments(joint);
          if (!distal.empty()) bend(db, joint, db.rooting().distal_of(distal.front()), u(rng));
        }
      }
    }
  }
  EXPECT_GT(applied, 1200);
  EXPECT_GT(applied_short, 100);  // targets off the sphere: reach reported, as the general path
  EXPECT_GT(reversed, 100);       // segments traversed backward under the other rootings
  EXPECT_GT(declined, 100);
  EXPECT_GT(declined_limited, 50);
}

// The fixed end must be the moved joint's parent; a forbidden direction is honoured as it
// changes (it is not part of the plan); rerooting makes the plan anew.
TEST(OneSegmentMove, DeclinesAndFollowsForbiddenDirectionsAndRooting) {
  auto db = BodyDataBase::standard();
  const double l = db.segment(SegmentName::left_forearm).distance;
  const Vec3 elbow = db.position(J::left_elbow);
  const Vec3 forward = elbow + glm::normalize(Vec3(0.6, 0, -0.8)) * l;
  PrimitiveResult r;
  {
    BodyDataBase c = db;
    EXPECT_FALSE(detail::move_one_in_place(c, J::left_wrist, forward, J::left_shoulder, r));
    EXPECT_TRUE(same_bits(c, db));
    EXPECT_FALSE(detail::move_one_in_place(c, J::center_of_gravity, forward, J::left_shoulder, r));
    ASSERT_TRUE(detail::move_one_in_place(c, J::left_wrist, forward, J::left_elbow, r));
    EXPECT_TRUE(r.completed);
    EXPECT_NEAR(glm::length(c.position(J::left_wrist) - forward), 0, 1e-12);
  }
  // The forearm swings forward and up: forbidding upward motion of the hand's end stops it.
  db.set_forbidden(J::left_end_of_hand, {Vec3(0, 0, 1)});
  {
    BodyDataBase c = db;
    EXPECT_FALSE(detail::move_one_in_place(c, J::left_wrist, forward, J::left_elbow, r));
    EXPECT_TRUE(same_bits(c, db));
    const PrimitiveResult m = move(c, J::left_wrist, forward, J::left_elbow);
    EXPECT_FALSE(m.completed);
  }
  db.set_forbidden(J::left_end_of_hand, {});
  {
    BodyDataBase c = db;
    EXPECT_TRUE(detail::move_one_in_place(c, J::left_wrist, forward, J::left_elbow, r));
  }
  // Rooted at the left hand, the wrist's parent is the end of the hand; moving the elbow from
  // the wrist turns the rest of the body (the feet free to move down).
  for (J f : {J::left_ankle, J::right_ankle, J::left_end_of_foot, J::right_end_of_foot}) {
    db.set_forbidden(f, {});
  }
  db.reroot(J::left_end_of_hand);
  {
    BodyDataBase c = db;
    EXPECT_FALSE(detail::move_one_in_place(c, J::left_wrist, forward, J::left_elbow, r));
    EXPECT_TRUE(same_bits(c, db));
    BodyDataBase e = db;
    const Vec3 near = db.position(J::left_elbow) + Vec3(0.01, 0, 0);
    ASSERT_TRUE(detail::move_one_in_place(e, J::left_elbow, near, J::left_wrist, r));
    BodyDataBase g = db;
    detail::move_general(g, J::left_elbow, near, J::left_wrist);
    EXPECT_TRUE(same_bits(e, g));
  }
}

}  // namespace
}  // namespace labansim::body
