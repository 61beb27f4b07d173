// §3.3 the data base primitives, checked in numbers.
#include "body/primitives.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using S = SegmentName;

double arm_length(const BodyDataBase& db, S upper, S fore) {
  return db.segment(upper).distance + db.segment(fore).distance;
}

bool has(const PrimitiveResult& r, LimitKind k) {
  for (const auto& h : r.limits) {
    if (h.kind == k) return true;
  }
  return false;
}

TEST(Move, OneSegmentForearmForward) {
  auto db = BodyDataBase::standard();
  const Vec3 elbow = db.position(J::left_elbow);
  const double l = db.segment(S::left_forearm).distance;
  const auto r = move(db, J::left_wrist, elbow + Vec3(l, 0, 0), J::left_elbow);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::left_wrist) - (elbow + Vec3(l, 0, 0))), 0, 1e-9);
  EXPECT_NEAR(glm::length(db.position(J::left_elbow) - elbow), 0, 1e-12);
  // The hand went with the wrist, and the forearm did not twist.
  EXPECT_NEAR(db.position(J::left_end_of_hand).z, db.position(J::left_wrist).z, 1e-9);
  EXPECT_NEAR(db.segment(S::left_forearm).twist.current, 0, 1e-9);
  testing::expect_lengths_kept(db);
}

TEST(Move, TwoSegmentsArmStraightForward) {
  auto db = BodyDataBase::standard();
  const Vec3 sh = db.position(J::right_shoulder);
  const double l = arm_length(db, S::right_upper_arm, S::right_forearm);
  const Vec3 target = sh + Vec3(l, 0, 0);
  const auto r = move(db, J::right_wrist, target, J::right_shoulder);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::right_wrist) - target), 0, 1e-6);
  EXPECT_NEAR(glm::length(db.position(J::right_elbow) -
                          (sh + Vec3(db.segment(S::right_upper_arm).distance, 0, 0))),
              0, 1e-6);
  testing::expect_within_limits(db);
}

TEST(Move, TwoSegmentsBentElbowStaysInTheHingePlane) {
  auto db = BodyDataBase::standard();
  const Vec3 sh = db.position(J::left_shoulder);
  const Vec3 target = sh + Vec3(0.25, 0.05, -0.15);
  const auto r = move(db, J::left_wrist, target, J::left_shoulder);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::left_wrist) - target), 0, 1e-6);
  const auto rel = db.relation_of(db.pose(), S::left_forearm);
  EXPECT_TRUE(db.segment(S::left_forearm).stop(rel.direction, 1e-9));
  testing::expect_within_limits(db);
}

TEST(Move, ThreeSegmentsFromTheClavicle) {
  auto db = BodyDataBase::standard();
  const Vec3 target = db.position(J::left_shoulder) + Vec3(0.3, 0.1, 0.25);
  const auto r = move(db, J::left_wrist, target, J::left_clavicle);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::left_wrist) - target), 0, 1e-6);
  testing::expect_within_limits(db);
  testing::expect_lengths_kept(db);
}

TEST(Move, RefusesAFixedEndThatIsNotProximal) {
  auto db = BodyDataBase::standard();
  EXPECT_TRUE(move(db, J::left_wrist, Vec3(0), J::right_shoulder).refused);
  // Four segments are a long chain (long_chain_test.cpp), not a malformed request.
  EXPECT_FALSE(move(db, J::left_wrist, Vec3(0), J::center_shoulder).refused);
}

TEST(Move, UnreachableTargetStopsAtTheNearestAndSaysSo) {
  auto db = BodyDataBase::standard();
  const Vec3 sh = db.position(J::left_shoulder);
  const double l = arm_length(db, S::left_upper_arm, S::left_forearm);
  const Vec3 target = sh + Vec3(2.0, 0, 0);
  const auto r = move(db, J::left_wrist, target, J::left_shoulder);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(has(r, LimitKind::reach));
  EXPECT_NEAR(r.residual, 2.0 - l, 1e-6);
  EXPECT_NEAR(glm::length(db.position(J::left_wrist) - (sh + Vec3(l, 0, 0))), 0, 1e-6);
  testing::expect_within_limits(db);
}

TEST(Move, TargetBehindTheElbowStopIsNearestAdmissible) {
  auto db = BodyDataBase::standard();
  const Vec3 elbow = db.position(J::left_elbow);
  const double l = db.segment(S::left_forearm).distance;
  // Straight back from the elbow would hyperextend it.
  const Vec3 target = elbow + Vec3(-l, 0, 0);
  const auto r = move(db, J::left_wrist, target, J::left_elbow);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(has(r, LimitKind::stop));
  testing::expect_within_limits(db);
  // No admissible forearm direction comes nearer (brute force over the hinge).
  const StopFunction& stop = db.segment(S::left_forearm).stop;
  double best = 1e9;
  for (int k = 0; k <= 1500; ++k) {
    const double a = stop.flexion_max * k / 1500.0;
    const Vec3 v = std::cos(a) * stop.rest + std::sin(a) * stop.flexion_toward;
    const Vec3 w = elbow + db.cross(S::left_upper_arm) * v * l;
    best = std::min(best, glm::length(w - target));
  }
  EXPECT_LE(r.residual, best + 1e-6);
}

TEST(Move, CenterOfGravityTranslatesTheBodyButNotDownThroughTheFloor) {
  auto db = BodyDataBase::standard();
  const Vec3 cg = db.center_of_gravity();
  auto r = move(db, J::center_of_gravity, cg + Vec3(0.3, 0, 0.05), J::center_of_gravity);
  ASSERT_TRUE(r.completed);
  EXPECT_NEAR(glm::length(db.center_of_gravity() - (cg + Vec3(0.3, 0, 0.05))), 0, 1e-9);
  db.begin_cycle();
  r = move(db, J::center_of_gravity, db.center_of_gravity() + Vec3(0, 0, -0.1),
           J::center_of_gravity);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(has(r, LimitKind::forbidden));
  EXPECT_GE(db.position(J::left_ankle).z, db.segment(S::left_foot).distance * 0);  // not below
}

TEST(Move, RigidPelvisDoesNotBendAtTheCenterHip) {
  auto db = BodyDataBase::standard();
  const Vec3 target = db.position(J::upper_rim_of_pelvis) + Vec3(0.05, 0, -0.01);
  const auto r = move(db, J::upper_rim_of_pelvis, target, J::center_hip);
  EXPECT_FALSE(r.completed);
  // The pelvic links are rigid with the pelvis: pitching the pelvis would twist them.
  EXPECT_TRUE(has(r, LimitKind::stop) || has(r, LimitKind::twist));
  EXPECT_EQ(r.limits.back().segment, S::right_pelvic_link);
  testing::expect_within_limits(db);
}

TEST(Move, FromARerootedAnkleTheFootStaysAndTheBodyFollows) {
  auto db = BodyDataBase::standard();
  db.reroot(J::left_ankle);
  // Standing on the left foot: the right foot hangs free and may go down with the body.
  db.set_forbidden(J::right_ankle, {});
  db.set_forbidden(J::right_end_of_foot, {});
  const Vec3 toe = db.position(J::left_end_of_foot);
  const Vec3 hip = db.position(J::left_hip);
  const Vec3 target = hip + Vec3(0.01, 0, -0.03);  // a slight knee bend
  const auto r = move(db, J::left_hip, target, J::left_ankle);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::left_hip) - target), 0, 1e-6);
  EXPECT_NEAR(glm::length(db.position(J::left_end_of_foot) - toe), 0, 1e-12);
  // Deeper, the ankle's dorsiflexion stop (20 degrees) holds the shank back.
  const auto deeper = move(db, J::left_hip, hip + Vec3(0.05, 0, -0.04), J::left_ankle);
  EXPECT_FALSE(deeper.completed);
  EXPECT_TRUE(has(deeper, LimitKind::stop));
  EXPECT_EQ(deeper.limits.front().segment, S::left_foot);
  EXPECT_NEAR(glm::length(db.position(J::center_hip) - db.position(J::left_hip)),
              db.segment(S::left_pelvic_link).distance, 1e-9);
  testing::expect_within_limits(db);
  testing::expect_lengths_kept(db);
}

TEST(Rotate, ArmForwardAboutTheShoulder) {
  auto db = BodyDataBase::standard();
  const Vec3 sh = db.position(J::left_shoulder);
  const double l = arm_length(db, S::left_upper_arm, S::left_forearm);
  const auto r = rotate(db, J::left_wrist, Vec3(0, -1, 0), kPi / 2, J::left_shoulder);
  ASSERT_TRUE(r.completed);
  EXPECT_NEAR(glm::length(db.position(J::left_wrist) - (sh + Vec3(l, 0, 0))), 0, 1e-9);
}

TEST(Rotate, BackwardPastTheShoulderStopIsLimitedAndReported) {
  auto db = BodyDataBase::standard();
  const auto r = rotate(db, J::left_wrist, Vec3(0, 1, 0), kPi / 2, J::left_shoulder);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(has(r, LimitKind::stop));
  EXPECT_NEAR(r.residual, 30 * kDegree, 1e-6);  // extension stops at 60 degrees
  testing::expect_within_limits(db);
}

TEST(Rotate, TheRootFromTheCenterOfGravityTurnsTheBodyTreeAndKeepsTheStance) {
  // §4.2.1 the twist of the hips: the whole tree turns about the vertical through the root.
  auto db = BodyDataBase::standard();
  const Vec3 root = db.position(J::center_hip);
  const Mat3 stance = db.stance();
  const Vec3 ankle = db.position(J::left_ankle) - root;
  const auto knee = db.relation_of(db.pose(), S::left_shank);
  const double a = kPi / 4;
  const auto r = rotate(db, J::center_hip, Vec3(0, 0, 1), a, J::center_of_gravity);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(glm::length(db.position(J::center_hip) - root), 0, 1e-12);
  EXPECT_NEAR(
      glm::length(db.position(J::left_ankle) - root - rotation_about(Vec3(0, 0, 1), a) * ankle), 0,
      1e-12);
  const Mat3 pelvis = db.cross(S::pelvis);
  EXPECT_NEAR(std::atan2(pelvis[0].y, pelvis[0].x), a, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(db.stance()[i] - stance[i]), 0, 1e-15);
  // Relations below the pelvis are untouched.
  const auto knee1 = db.relation_of(db.pose(), S::left_shank);
  EXPECT_NEAR(glm::length(knee1.direction - knee.direction), 0, 1e-12);
  EXPECT_NEAR(knee1.twist, knee.twist, 1e-12);
  testing::expect_lengths_kept(db);
  // Another joint from the centre of gravity is still refused.
  EXPECT_TRUE(rotate(db, J::left_hip, Vec3(0, 0, 1), a, J::center_of_gravity).refused);
}

TEST(Twist, OverflowPastTheForearmLimitTwistsTheUpperArm) {
  auto db = BodyDataBase::standard();
  // Pronation of the left forearm: its front (thumb) turns medially, +twist for the left side.
  const auto r = twist(db, J::left_wrist, 90 * kDegree, J::left_shoulder);
  ASSERT_TRUE(r.completed) << r.residual;
  EXPECT_NEAR(db.segment(S::left_forearm).twist.current, 80 * kDegree, 1e-6);
  EXPECT_NEAR(db.segment(S::left_upper_arm).twist.current, 10 * kDegree, 1e-6);
  // The wrist stays on the arm's axis: twisting a straight arm does not move it.
  EXPECT_NEAR(db.position(J::left_wrist).x, 0, 1e-9);
  testing::expect_within_limits(db);
}

TEST(Twist, PastEveryLimitIsReported) {
  auto db = BodyDataBase::standard();
  const auto r = twist(db, J::left_wrist, 400 * kDegree, J::left_shoulder);
  EXPECT_FALSE(r.completed);
  EXPECT_TRUE(has(r, LimitKind::twist));
  EXPECT_NEAR(r.residual, (400 - 80 - 70) * kDegree, 1e-6);
  testing::expect_within_limits(db);
}

TEST(Twist, SurfaceTwistsInProportionToItsDistanceAlongTheSegment) {
  auto db = BodyDataBase::standard();
  twist(db, J::left_wrist, 60 * kDegree, J::left_elbow);
  const Segment& fore = db.segment(S::left_forearm);
  const double l = fore.distance;
  // A point on the skin at mid-forearm, toward the front in the standard position.
  const Vec3 local(0.03, 0, l / 2);
  const Vec3 p = db.point_on(S::left_forearm, local);
  const Vec3 axis_point = db.position(J::left_elbow) + Vec3(0, 0, -l / 2);
  const Vec3 radial = p - axis_point;
  // Twisted 30 degrees (half of 60) from forward, toward the segment's Y (medial: room right).
  EXPECT_NEAR(std::atan2(-radial.y, radial.x), 30 * kDegree, 1e-9);
}

TEST(Bend, ElbowToAFractionOfItsFullBend) {
  auto db = BodyDataBase::standard();
  for (double f : {1.0, 0.5, 0.0}) {
    const auto r = bend(db, J::left_elbow, J::left_wrist, f);
    ASSERT_TRUE(r.completed);
    const Vec3 upper = db.position(J::left_elbow) - db.position(J::left_shoulder);
    const Vec3 fore = db.position(J::left_wrist) - db.position(J::left_elbow);
    EXPECT_NEAR(angle_between(upper, fore), f * 150 * kDegree, 1e-9);
  }
}

TEST(Bend, KneeBendsBackward) {
  auto db = BodyDataBase::standard();
  const auto r = bend(db, J::right_knee, J::right_ankle, 0.5);
  ASSERT_TRUE(r.completed);
  EXPECT_LT(db.position(J::right_ankle).x, db.position(J::right_knee).x - 0.1);
  const Vec3 thigh = db.position(J::right_knee) - db.position(J::right_hip);
  const Vec3 shank = db.position(J::right_ankle) - db.position(J::right_knee);
  EXPECT_NEAR(angle_between(thigh, shank), 67.5 * kDegree, 1e-9);
}

TEST(Bend, RefusesWhatIsNotADistalNeighbour) {
  auto db = BodyDataBase::standard();
  EXPECT_TRUE(bend(db, J::left_elbow, J::left_shoulder, 0.5).refused);
  EXPECT_TRUE(bend(db, J::center_hip, J::left_hip, 0.5).refused);  // rigid link
}

}  // namespace
}  // namespace labansim::body
