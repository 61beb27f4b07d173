// The touch and support blocks' facing with the point (actors/contact_facing_point.hpp) tries
// its rounds on copies of a snapshot and changes the data base once, by one sequence of
// primitives; a sequence does what its primitives do one by one (apply_mutation).
#include "actors/contact_facing_point.hpp"

#include <gtest/gtest.h>

#include "actors/contact_achievement.hpp"
#include "actors/contact_facing.hpp"

namespace labansim::actors {
namespace {

using body::JointName;
using body::SegmentName;
using body::Vec3;

// Passes every call on to a DirectBodyPort and counts what changes the data base.
class WatchedPort final : public BodyPort {
 public:
  explicit WatchedPort(body::BodyDataBase& db) : direct_(db) {}
  int primitives = 0, snapshots = 0, sequences = 0;
  std::size_t steps = 0;

  Vec3 position(JointName j) override { return direct_.position(j); }
  body::Mat3 cross(SegmentName s) override { return direct_.cross(s); }
  std::optional<body::Frame> resolve(const body::Reference& r) override {
    return direct_.resolve(r);
  }
  const body::Segment& segment(SegmentName s) override { return direct_.segment(s); }
  const body::Rooting& rooting() override { return direct_.rooting(); }
  body::BodyDataBase::Relation relation(SegmentName s) override { return direct_.relation(s); }
  Vec3 point_on(SegmentName s, const Vec3& local) override { return direct_.point_on(s, local); }
  body::PrimitiveResult move(JointName j, const Vec3& t, JointName f) override {
    ++primitives;
    return direct_.move(j, t, f);
  }
  body::PrimitiveResult rotate(JointName j, const Vec3& a, double angle, JointName f) override {
    ++primitives;
    return direct_.rotate(j, a, angle, f);
  }
  body::PrimitiveResult twist(JointName j, double amount, JointName f) override {
    ++primitives;
    return direct_.twist(j, amount, f);
  }
  body::PrimitiveResult bend(JointName j, JointName d, double fraction,
                             std::optional<Vec3> toward) override {
    ++primitives;
    return direct_.bend(j, d, fraction, toward);
  }
  messages::ContactPoint contact_point(const messages::ContactQuery& q) override {
    ADD_FAILURE() << "the search asked for the other point";
    return direct_.contact_point(q);
  }
  void forbid(JointName j, std::vector<Vec3> directions) override {
    ++primitives;
    direct_.forbid(j, std::move(directions));
  }
  std::shared_ptr<const body::BodyDataBase> snapshot() override {
    ++snapshots;
    return direct_.snapshot();
  }
  std::vector<body::PrimitiveResult> apply(std::vector<messages::Mutation> s) override {
    ++sequences;
    steps += s.size();
    return direct_.apply(std::move(s));
  }

 private:
  DirectBodyPort direct_;
};

// The right palm (the feature of the hand's middle sphere), its point on the skin.
messages::VirtualContact right_palm(const body::BodyDataBase& db) {
  const body::Sphere& sphere = db.segment(SegmentName::right_hand).surface[1];
  Vec3 direction(0.0);
  for (const body::Feature& f : sphere.features)
    if (f.name == "palm") direction = f.direction;
  messages::VirtualContact c;
  c.source = messages::VirtualContact::BodySource{0, SegmentName::right_hand, std::nullopt};
  c.direction = direction;
  c.point = sphere.origin + sphere.radius * direction;
  return c;
}

void expect_same_pose(const body::BodyDataBase& a, const body::BodyDataBase& b) {
  for (int i = 0; i < body::kBodySegmentCount; ++i) {
    const auto s = body::segment_at(i);
    EXPECT_EQ(a.cross(s), b.cross(s)) << body::name(s);
    EXPECT_EQ(a.segment(s).twist.current, b.segment(s).twist.current) << body::name(s);
  }
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    const auto j = body::joint_at(i);
    EXPECT_EQ(a.position(j), b.position(j)) << body::name(j);
  }
}

// With the arm forward and the palm held where it is, its goal to the right (the palm faces
// left, medially): the limits of the hand and forearm stop the facing short of it (97 deg are
// left), and the rounds with the point gain on the angle.
struct PalmOut {
  body::BodyDataBase db = body::BodyDataBase::standard();
  messages::VirtualContact palm = right_palm(db);
  ContactChain chain{JointName::right_shoulder, JointName::right_shoulder};
  Vec3 goal{0, -1, 0};

  PalmOut() {
    DirectBodyPort port(db);
    const Vec3 shoulder = db.position(JointName::right_shoulder);
    port.move(JointName::right_wrist, shoulder + Vec3(0.5, 0, -0.1), JointName::right_shoulder);
  }
};

TEST(FaceWithPoint, TriesOnCopiesAndChangesTheDataBaseOnceAsTheKeptRoundLeftIt) {
  PalmOut s;
  WatchedPort port(s.db);
  const Vec3 target = contact_point(port, s.palm);
  const double before = body::angle_between(*contact_direction(port, s.palm), s.goal);
  StepReport report;
  messages::ContactProgress out;
  face_with_point(port, JointName::right_wrist, JointName::right_shoulder, s.chain, s.palm, s.goal,
                  target, report, out);
  EXPECT_EQ(port.primitives, 0);
  EXPECT_EQ(port.snapshots, 1);
  ASSERT_EQ(port.sequences, 1) << "no round kept: the case does not test what it should";
  EXPECT_GT(port.steps, 0u);
  // The angle the kept round left is the data base's now, bit for bit, and gains on before.
  ASSERT_TRUE(out.facing_left.has_value());
  const double now = body::angle_between(*contact_direction(port, s.palm), s.goal);
  EXPECT_EQ(*out.facing_left, now);
  EXPECT_LE(now, before - kTrialGain);
  // The point stays on its target.
  EXPECT_LE(glm::length(contact_point(port, s.palm) - target), kPointHeld);
  EXPECT_GT(report.primitives, 0);
}

TEST(FaceWithPoint, ChangesNothingWhenNoRoundGains) {
  PalmOut s;
  const body::BodyDataBase before = s.db;
  WatchedPort port(s.db);
  const Vec3 target = contact_point(port, s.palm);
  // The goal is the palm's own direction: nothing to gain.
  const Vec3 goal = *contact_direction(port, s.palm);
  StepReport report;
  messages::ContactProgress out;
  face_with_point(port, JointName::right_wrist, JointName::right_shoulder, s.chain, s.palm, goal,
                  target, report, out);
  EXPECT_EQ(port.primitives, 0);
  EXPECT_EQ(port.sequences, 0);
  EXPECT_FALSE(out.facing_left.has_value());
  EXPECT_EQ(report.primitives, 0);
  expect_same_pose(s.db, before);
}

TEST(ApplyMutation, ASequenceDoesWhatItsPrimitivesDoOneByOne) {
  PalmOut s;
  body::BodyDataBase one_by_one = s.db;
  std::vector<messages::Mutation> journal;
  std::vector<body::PrimitiveResult> results;
  {
    DirectBodyPort port(one_by_one);
    port.journal = &journal;
    const Vec3 wrist = one_by_one.position(JointName::right_wrist);
    results.push_back(port.twist(JointName::right_wrist, 2.0, JointName::right_shoulder));
    results.push_back(
        port.rotate(JointName::right_wrist, Vec3(0, 1, 0), 0.4, JointName::right_elbow));
    results.push_back(
        port.move(JointName::right_wrist, wrist + Vec3(0, 0, 0.3), JointName::right_shoulder));
    results.push_back(port.bend(JointName::right_elbow, JointName::right_wrist, 0.5, std::nullopt));
  }
  ASSERT_EQ(journal.size(), 4u);
  DirectBodyPort port(s.db);
  const std::vector<body::PrimitiveResult> sequence = port.apply(journal);
  EXPECT_EQ(sequence, results);
  expect_same_pose(s.db, one_by_one);
  // The folded result: every limit in order, the largest residual.
  messages::Mutation m;
  m.kind = messages::Mutation::Kind::sequence;
  m.steps = journal;
  body::BodyDataBase again = s.db;
  messages::MutationReply reply;
  apply_mutation(again, m, reply);
  std::size_t limits = 0;
  double residual = 0;
  bool completed = true;
  for (const auto& r : reply.results) {
    limits += r.limits.size();
    residual = std::max(residual, r.residual);
    completed = completed && r.completed;
  }
  EXPECT_EQ(reply.result.limits.size(), limits);
  EXPECT_EQ(reply.result.residual, residual);
  EXPECT_EQ(reply.result.completed, completed);
}

}  // namespace
}  // namespace labansim::actors
