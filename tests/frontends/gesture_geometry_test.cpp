// frontends/gesture_geometry: the arm's pose model is the body data base's own (MOVE keeps the
// upper arm's twist, TWIST turns it about its axis), so that the twist the compiler writes
// brings the elbow's hinge plane to the forearm.
#include <gtest/gtest.h>

#include "body/primitives.hpp"
#include "frontends/gesture_geometry.hpp"

namespace labansim::frontends {
namespace {

using body::JointName;
using body::SegmentName;

double degrees(const Vec3& a, const Vec3& b) {
  return body::angle_between(glm::normalize(a), glm::normalize(b)) / body::kDegree;
}

TEST(GestureGeometry, MoveThenTwistGivesThePlannedFrame) {
  const GestureBody& model = GestureBody::standard();
  for (bool left : {true, false}) {
    const JointName shoulder = left ? JointName::left_shoulder : JointName::right_shoulder;
    const JointName elbow = left ? JointName::left_elbow : JointName::right_elbow;
    const SegmentName upper = left ? SegmentName::left_upper_arm : SegmentName::right_upper_arm;
    const Vec3 u = glm::normalize(Vec3(1, left ? 1 : -1, 0.3));
    auto db = body::BodyDataBase::standard();
    const double length = db.segment(upper).distance;
    auto m = body::move(db, elbow, db.position(shoulder) + length * u, shoulder);
    ASSERT_TRUE(m.completed);
    auto t = body::twist(db, elbow, 0.4, shoulder);
    ASSERT_TRUE(t.completed);
    const Mat3 planned = model.upper_arm_frame(left, u, 0.4);
    const Mat3& actual = db.pose().frames[static_cast<std::size_t>(body::index(upper))];
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(glm::length(planned[c] - actual[c]), 0.0, 1e-9) << c;
  }
}

TEST(GestureGeometry, TheTwistBringsTheHingePlaneToTheForearm) {
  const GestureBody& model = GestureBody::standard();
  for (bool left : {true, false}) {
    const JointName shoulder = left ? JointName::left_shoulder : JointName::right_shoulder;
    const JointName elbow = left ? JointName::left_elbow : JointName::right_elbow;
    const JointName wrist = left ? JointName::left_wrist : JointName::right_wrist;
    const SegmentName upper = left ? SegmentName::left_upper_arm : SegmentName::right_upper_arm;
    const SegmentName fore = left ? SegmentName::left_forearm : SegmentName::right_forearm;
    // Upper arm forward middle, forearm high across the body: outside the untwisted hinge plane.
    const Vec3 u(1, 0, 0);
    const Vec3 f = glm::normalize(Vec3(0, left ? -1 : 1, 1));
    const ArmPose p = model.arm(left, u, f, 0.0);
    ASSERT_TRUE(p.limits.empty()) << p.limits.front();
    auto db = body::BodyDataBase::standard();
    ASSERT_TRUE(body::move(db, elbow, db.position(shoulder) + db.segment(upper).distance * p.upper,
                           shoulder).completed);
    ASSERT_TRUE(body::twist(db, elbow, p.twist, shoulder).completed);
    auto w = body::move(db, wrist, db.position(elbow) + db.segment(fore).distance * p.forearm, elbow);
    EXPECT_TRUE(w.completed);
    EXPECT_LT(degrees(db.position(wrist) - db.position(elbow), f), 1e-6);
    EXPECT_LT(degrees(db.position(elbow) - db.position(shoulder), u), 1e-6);
  }
}

TEST(GestureGeometry, TheFaceTurnsWithTheNeckAndTheHead) {
  const GestureBody& model = GestureBody::standard();
  // Looking down 45 degrees to the left forward: the suite's head (Left Forward, Low).
  const Vec3 v = glm::normalize(Vec3(0.5, 0.5, -std::sqrt(0.5)));
  const HeadPose h = model.head(v);
  EXPECT_LT(degrees(h.face, v), 2.0) << (h.limits.empty() ? "" : h.limits.front());
}

}  // namespace
}  // namespace labansim::frontends
