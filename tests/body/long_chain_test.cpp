// MOVE over more than three segments (body/long_chain.cpp, docs/body.md "Long chains"): the
// end reaches targets only the longer chain reaches, the intermediate joints share the turn,
// every relation stays admissible, lengths are kept, and what the three segments nearest the
// joint reach is what MOVE from the joint three segments up gives, bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "body/primitives.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using S = SegmentName;

double length_of(const BodyDataBase& db, std::initializer_list<S> segs) {
  double l = 0;
  for (S s : segs) l += db.segment(s).distance;
  return l;
}

// The straight reach of the three segments ending at the right wrist (from the clavicle).
double three_reach(const BodyDataBase& db) {
  return length_of(db, {S::right_collarbone, S::right_upper_arm, S::right_forearm});
}

// The angle (radians) by which a segment's direction in its reference cross changed.
double turned(const BodyDataBase& before, const BodyDataBase& after, S s) {
  return angle_between(before.relation_of(before.pose(), s).direction,
                       after.relation_of(after.pose(), s).direction);
}

// A pose of the torso (turned about the room's left and forward axes at `from`) with the right
// arm held straight toward `arm_direction`; its wrist is a target the chain can reach.
Vec3 reachable_wrist(double flex, double side_bend, const Vec3& arm_direction, J from,
                     J torso_top) {
  auto db = BodyDataBase::standard();
  EXPECT_TRUE(rotate(db, torso_top, Vec3(0, 1, 0), flex, from).completed);
  EXPECT_TRUE(rotate(db, torso_top, Vec3(1, 0, 0), side_bend, from).completed);
  const double arm = length_of(db, {S::right_upper_arm, S::right_forearm});
  const Vec3 sh = db.position(J::right_shoulder);
  EXPECT_TRUE(
      move(db, J::right_wrist, sh + 0.999 * arm * arm_direction, J::right_shoulder).completed);
  testing::expect_within_limits(db);
  return db.position(J::right_wrist);
}

TEST(LongChain, WristFromTheRibCageReachesBeyondTheThreeSegments) {
  // The thorax bent 12° to the right, the arm straight out to the side: beyond the straight
  // reach of collarbone, upper arm and forearm from where the clavicle stands.
  const Vec3 target = reachable_wrist(0, 12 * kDegree, Vec3(0, -1, 0), J::lower_rim_of_rib_cage,
                                      J::center_shoulder);
  auto db = BodyDataBase::standard();
  const BodyDataBase before = db;
  ASSERT_GT(glm::length(target - db.position(J::right_clavicle)), three_reach(db) + 0.01);
  const auto r = move(db, J::right_wrist, target, J::lower_rim_of_rib_cage);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_FALSE(r.refused);
  EXPECT_LT(glm::length(db.position(J::right_wrist) - target), 1e-3);
  EXPECT_NEAR(r.residual, glm::length(db.position(J::right_wrist) - target), 1e-12);
  EXPECT_NEAR(glm::length(db.position(J::lower_rim_of_rib_cage) -
                          before.position(J::lower_rim_of_rib_cage)),
              0, 1e-12);
  EXPECT_GT(turned(before, db, S::thorax), 5 * kDegree);  // the chest took part
  EXPECT_EQ(turned(before, db, S::abdomen), 0.0);         // beyond the fixed end: unmoved
  testing::expect_lengths_kept(db);
  testing::expect_within_limits(db);
}

TEST(LongChain, TheIntermediateJointsShareTheLean) {
  // From the upper rim of the pelvis (abdomen, thorax, sternal link, collarbone, upper arm,
  // forearm): a wrist far forward and low needs the spine to lean; both spine joints take part.
  const Vec3 target = reachable_wrist(40 * kDegree, 0, glm::normalize(Vec3(1, 0, -0.3)),
                                      J::upper_rim_of_pelvis, J::lower_rim_of_rib_cage);
  auto db = BodyDataBase::standard();
  const BodyDataBase before = db;
  ASSERT_GT(glm::length(target - db.position(J::right_clavicle)), three_reach(db) + 0.01);
  const auto r = move(db, J::right_wrist, target, J::upper_rim_of_pelvis);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_LT(glm::length(db.position(J::right_wrist) - target), 1e-3);
  EXPECT_GT(turned(before, db, S::abdomen), 2 * kDegree);
  EXPECT_GT(turned(before, db, S::thorax), 2 * kDegree);
  EXPECT_EQ(turned(before, db, S::pelvis), 0.0);
  testing::expect_lengths_kept(db);
  testing::expect_within_limits(db);
}

TEST(LongChain, WhatTheThreeSegmentsReachIsTheThreeSegmentMove) {
  // Targets within reach of the arm from the clavicle: the same pose as the §3.3 MOVE from the
  // clavicle, bit for bit, and the torso does not move.
  for (const Vec3& offset : {Vec3(0.45, -0.1, -0.05), Vec3(0.2, -0.3, -0.4), Vec3(0.3, 0.1, 0.3)}) {
    auto long_db = BodyDataBase::standard();
    auto three_db = BodyDataBase::standard();
    const Vec3 target = long_db.position(J::right_shoulder) + offset;
    const auto a = move(long_db, J::right_wrist, target, J::lower_rim_of_rib_cage);
    const auto b = move(three_db, J::right_wrist, target, J::right_clavicle);
    ASSERT_TRUE(b.completed);
    EXPECT_EQ(a.completed, b.completed);
    EXPECT_EQ(a.residual, b.residual);
    for (int i = 0; i < kBodySegmentCount; ++i) {
      const auto s = static_cast<std::size_t>(i);
      EXPECT_TRUE(long_db.pose().frames[s] == three_db.pose().frames[s]) << name(segment_at(i));
    }
    EXPECT_EQ(turned(BodyDataBase::standard(), long_db, S::thorax), 0.0);
  }
}

TEST(LongChain, RandomReachableTargets) {
  // Targets made by admissible torso leans with the arm straight in random forward directions:
  // every one is reached within 1 mm, whether or not the arm alone could.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int beyond_three = 0;
  for (int n = 0; n < 12; ++n) {
    Vec3 dir = testing::random_unit(rng);
    dir.x = std::abs(dir.x) + 0.3;  // forward of the body (no arm through the chest)
    dir.y = -std::abs(dir.y);       // the right side
    dir = glm::normalize(dir);
    const Vec3 target = reachable_wrist(25 * kDegree * u(rng), 10 * kDegree * u(rng), dir,
                                        J::lower_rim_of_rib_cage, J::center_shoulder);
    auto db = BodyDataBase::standard();
    if (glm::length(target - db.position(J::right_clavicle)) > three_reach(db)) ++beyond_three;
    const auto r = move(db, J::right_wrist, target, J::lower_rim_of_rib_cage);
    EXPECT_TRUE(r.completed) << n << " " << r.residual;
    EXPECT_LT(glm::length(db.position(J::right_wrist) - target), 1e-3) << n;
    testing::expect_lengths_kept(db);
    testing::expect_within_limits(db);
  }
  EXPECT_GT(beyond_three, 0);
}

TEST(LongChain, OutOfReachStretchesAndReports) {
  auto db = BodyDataBase::standard();
  const Vec3 target = db.position(J::right_shoulder) + Vec3(2.0, -1.0, 0.0);
  const auto r = move(db, J::right_wrist, target, J::lower_rim_of_rib_cage);
  EXPECT_FALSE(r.completed);
  EXPECT_FALSE(r.refused);
  bool reach = false;
  for (const auto& h : r.limits) reach |= h.kind == LimitKind::reach;
  EXPECT_TRUE(reach);
  EXPECT_NEAR(r.residual, glm::length(db.position(J::right_wrist) - target), 1e-12);
  // It got nearer than the arm alone from the clavicle can.
  auto arm_only = BodyDataBase::standard();
  const auto a = move(arm_only, J::right_wrist, target, J::right_clavicle);
  EXPECT_LT(r.residual, a.residual - 0.01);
  testing::expect_lengths_kept(db);
  testing::expect_within_limits(db);
}

TEST(LongChain, NotTowardTheRootIsRefused) {
  auto db = BodyDataBase::standard();
  const auto r = move(db, J::right_wrist, Vec3(0), J::left_shoulder);
  EXPECT_TRUE(r.refused);
  EXPECT_FALSE(r.completed);
}

}  // namespace
}  // namespace labansim::body
