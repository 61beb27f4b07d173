// The progression processor's port holds forbidden registers back: nothing is sent until a
// primitive or flush(), a register set back to what was last sent is not sent, one never sent
// is always sent, and the primitive sees the register the caller asked for.
#include "actors/forbid_buffer.hpp"

#include <gtest/gtest.h>

namespace labansim::actors {
namespace {

using body::JointName;
using body::Vec3;

// Counts the forbids that reach the data base.
class CountingPort final : public BodyPort {
 public:
  explicit CountingPort(body::BodyDataBase& db) : direct_(db) {}
  int forbids = 0;
  body::Vec3 position(JointName j) override { return direct_.position(j); }
  body::Mat3 cross(body::SegmentName s) override { return direct_.cross(s); }
  std::optional<body::Frame> resolve(const body::Reference& r) override {
    return direct_.resolve(r);
  }
  const body::Segment& segment(body::SegmentName s) override { return direct_.segment(s); }
  const body::Rooting& rooting() override { return direct_.rooting(); }
  body::BodyDataBase::Relation relation(body::SegmentName s) override {
    return direct_.relation(s);
  }
  body::Vec3 point_on(body::SegmentName s, const Vec3& local) override {
    return direct_.point_on(s, local);
  }
  body::PrimitiveResult move(JointName j, const Vec3& t, JointName f) override {
    return direct_.move(j, t, f);
  }
  body::PrimitiveResult rotate(JointName j, const Vec3& a, double angle, JointName f) override {
    return direct_.rotate(j, a, angle, f);
  }
  body::PrimitiveResult twist(JointName j, double amount, JointName f) override {
    return direct_.twist(j, amount, f);
  }
  body::PrimitiveResult bend(JointName j, JointName d, double fraction,
                             std::optional<Vec3> toward) override {
    return direct_.bend(j, d, fraction, toward);
  }
  messages::ContactPoint contact_point(const messages::ContactQuery& q) override {
    return direct_.contact_point(q);
  }
  void forbid(JointName j, std::vector<Vec3> directions) override {
    ++forbids;
    direct_.forbid(j, std::move(directions));
  }
  std::shared_ptr<const body::BodyDataBase> snapshot() override { return direct_.snapshot(); }
  std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> steps) override {
    return direct_.apply(std::move(steps));
  }

 private:
  DirectBodyPort direct_;
};

TEST(ForbidBuffer, SendsOnlyChangedRegistersAndOnlyBeforeAPrimitiveOrFlush) {
  auto db = body::BodyDataBase::standard();
  CountingPort inner(db);
  ForbiddenSent sent;
  const std::vector<Vec3> held = {{0, 0, -1}, {1, 0, 0}};
  const std::vector<Vec3> floor = db.forbidden(JointName::left_ankle);
  ASSERT_FALSE(floor.empty());  // the standard body's "cannot move downward"
  {
    ForbidBuffer port(inner, sent);
    // Never sent: sent even though it asks for what the data base holds.
    port.forbid(JointName::left_ankle, floor);
    port.forbid(JointName::left_ankle, held);
    EXPECT_EQ(inner.forbids, 0);
    EXPECT_EQ(db.forbidden(JointName::left_ankle), floor);
    // A primitive sees the register asked for.
    port.move(JointName::right_wrist, db.position(JointName::right_wrist),
              JointName::right_shoulder);
    EXPECT_EQ(inner.forbids, 1);
    EXPECT_EQ(db.forbidden(JointName::left_ankle), held);
    // Freed and held again with nothing in between: nothing sent.
    port.forbid(JointName::left_ankle, {});
    port.forbid(JointName::left_ankle, held);
    port.flush();
    EXPECT_EQ(inner.forbids, 1);
  }
  // What was sent is remembered from one port (one message) to the next.
  ForbidBuffer next(inner, sent);
  next.forbid(JointName::left_ankle, {});
  next.flush();
  EXPECT_EQ(inner.forbids, 2);
  EXPECT_TRUE(db.forbidden(JointName::left_ankle).empty());
}

}  // namespace
}  // namespace labansim::actors
