// MOVE's in-place two-segment path (body/two_segment.cpp) against the general path
// (detail::move_general): the same pose where it applies, nothing changed where it does not,
// and its cached plan following reroot() and set_forbidden().
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "body/candidate.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using testing::random_unit;

// Largest difference between two data bases: frames, room positions of every joint, and the
// relation registers (orientation, twist) of every segment.
double difference(const BodyDataBase& a, const BodyDataBase& b) {
  double d = 0;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (int c = 0; c < 3; ++c) {
      d = std::max(d, glm::length(a.pose().frames[k][c] - b.pose().frames[k][c]));
    }
    const Segment& sa = a.segment(segment_at(i));
    const Segment& sb = b.segment(segment_at(i));
    d = std::max(d, glm::length(sa.orientation - sb.orientation));
    d = std::max(d, std::abs(sa.twist.current - sb.twist.current));
  }
  for (int i = 0; i < kBodyJointCount; ++i) {
    d = std::max(d, glm::length(a.position(joint_at(i)) - b.position(joint_at(i))));
  }
  return d;
}

bool same_pose_exactly(const BodyDataBase& a, const BodyDataBase& b) {
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.pose().frames[k] != b.pose().frames[k]) return false;
    if (a.segment(segment_at(i)).twist.current != b.segment(segment_at(i)).twist.current) {
      return false;
    }
  }
  return a.pose().root_position == b.pose().root_position;
}

struct Linkage {
  J joint, fixed;
  int min_applied;  // how often the in-place path applies at least (the torso rarely)
};

// Random targets within and beyond reach of two-segment linkages (limbs, with a hinge or a ball
// in the middle, with none to a dozen segments beyond), from a state that the previous MOVEs
// left (so the middle joint, the swivel and the twists vary): wherever the in-place path
// applies, the general path gives the same pose to 1e-12; where it declines (limits met, out
// of reach), nothing has changed and move() is the general path.
TEST(TwoSegmentMove, InPlaceEqualsGeneralPath) {
  // The arms and legs have a hinge in the middle (one segment beyond), the arm from the
  // clavicle a ball (two beyond), the trunk a dozen segments beyond.
  const std::vector<Linkage> linkages{
      {J::left_wrist, J::left_shoulder, 100}, {J::right_wrist, J::right_shoulder, 100},
      {J::left_ankle, J::left_hip, 50},       {J::right_ankle, J::right_hip, 50},
      {J::left_elbow, J::left_clavicle, 50},  {J::center_shoulder, J::upper_rim_of_pelvis, 5}};
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  int applied = 0, declined = 0, declined_limited = 0;
  for (const Linkage& k : linkages) {
    const int applied_before = applied;
    auto db = BodyDataBase::standard();
    for (J f : {J::left_ankle, J::right_ankle, J::left_end_of_foot, J::right_end_of_foot}) {
      db.set_forbidden(f, {});
    }
    const SegmentName s2 = *db.rooting().proximal_segment(k.joint);
    const SegmentName s1 = *db.rooting().proximal_segment(*db.rooting().parent(k.joint));
    const double reach = db.segment(s1).distance + db.segment(s2).distance;
    for (int step = 0; step < 300; ++step) {
      // Mostly small steps from where the joint is (as joint processors move), some anywhere.
      const Vec3 base = db.position(k.fixed);
      const Vec3 target = step % 3 == 0
                              ? base + random_unit(rng) * reach * 1.05 * u(rng)
                              : db.position(k.joint) + random_unit(rng) * 0.06 * reach * u(rng);
      BodyDataBase fast = db, general = db;
      const int applied_then = applied;
      if (detail::move_two_in_place(fast, k.joint, target, k.fixed)) {
        ++applied;
        const PrimitiveResult r = detail::move_general(general, k.joint, target, k.fixed);
        ASSERT_TRUE(r.completed) << name(k.joint) << " step " << step;
        ASSERT_LT(difference(fast, general), 1e-12) << name(k.joint) << " step " << step;
        ASSERT_NEAR(glm::length(fast.position(k.joint) - target), 0, 1e-9);
        ASSERT_NO_FATAL_FAILURE(testing::expect_lengths_kept(fast));
        ASSERT_NO_FATAL_FAILURE(testing::expect_within_limits(fast));
      } else {
        ++declined;
        ASSERT_TRUE(same_pose_exactly(fast, db)) << name(k.joint) << " step " << step;
        const PrimitiveResult r = detail::move_general(general, k.joint, target, k.fixed);
        declined_limited += !r.completed;
        const PrimitiveResult m = move(fast, k.joint, target, k.fixed);
        ASSERT_EQ(m.completed, r.completed);
        ASSERT_EQ(m.limits, r.limits);
        ASSERT_TRUE(same_pose_exactly(fast, general)) << name(k.joint) << " step " << step;
      }
      // Walk on along the in-place path where it applied (so that what it keeps from one MOVE
      // to the next is used), else along the general path, which may leave the linkage at a
      // limit; now and then another primitive turns the segments beyond the moved joint.
      db = applied > applied_then ? fast : general;
      const auto& distal = db.rooting().distal_segments(k.joint);
      if (step % 7 == 3 && !distal.empty()) {
        bend(db, k.joint, db.rooting().distal_of(distal.front()), u(rng));
      }
    }
    EXPECT_GE(applied - applied_before, k.min_applied) << name(k.joint);
  }
  // Both paths were exercised, and declining covered targets that limits stop.
  EXPECT_GT(applied, 400);
  EXPECT_GT(declined, 400);
  EXPECT_GT(declined_limited, 200);
}

// The plan follows the data base: a forbidden direction beyond the fixed end, or a rooting
// under which the linkage runs backward, makes the in-place path decline; restoring them
// makes it apply again.
TEST(TwoSegmentMove, PlanFollowsForbiddenDirectionsAndRooting) {
  auto db = BodyDataBase::standard();
  const Vec3 target = db.position(J::left_shoulder) + Vec3(0.30, 0.05, -0.30);
  {
    BodyDataBase c = db;
    ASSERT_TRUE(detail::move_two_in_place(c, J::left_wrist, target, J::left_shoulder));
    // The fixed end must be the one two segments up.
    BodyDataBase e = db;
    EXPECT_FALSE(detail::move_two_in_place(e, J::left_wrist, target, J::left_clavicle));
    EXPECT_TRUE(same_pose_exactly(e, db));
  }
  // The target is above the hanging wrist: forbidding upward motion of the hand's end stops it.
  db.set_forbidden(J::left_end_of_hand, {Vec3(0, 0, 1)});
  {
    BodyDataBase c = db;
    EXPECT_FALSE(detail::move_two_in_place(c, J::left_wrist, target, J::left_shoulder));
    // The general path honours the forbidden direction.
    const PrimitiveResult r = move(c, J::left_wrist, target, J::left_shoulder);
    EXPECT_FALSE(r.completed);
    EXPECT_NE(std::find(r.limits.begin(), r.limits.end(),
                        LimitHit{LimitKind::forbidden, SegmentName::room, J::left_end_of_hand}),
              r.limits.end());
  }
  db.set_forbidden(J::left_end_of_hand, {});
  {
    BodyDataBase c = db;
    EXPECT_TRUE(detail::move_two_in_place(c, J::left_wrist, target, J::left_shoulder));
  }
  // Rooted at the left hand the arm runs backward: the shoulder is not toward the root from
  // the wrist, and the in-place path declines.
  db.reroot(J::left_end_of_hand);
  {
    BodyDataBase c = db;
    EXPECT_FALSE(detail::move_two_in_place(c, J::left_wrist, target, J::left_shoulder));
    EXPECT_TRUE(same_pose_exactly(c, db));
  }
  db.reroot(J::center_hip);
  {
    BodyDataBase c = db;
    EXPECT_TRUE(detail::move_two_in_place(c, J::left_wrist, target, J::left_shoulder));
    EXPECT_NEAR(glm::length(c.position(J::left_wrist) - target), 0, 1e-9);
  }
}

}  // namespace
}  // namespace labansim::body
