// §5.2.1 the facing instructions of blocks other than touch (docs/contacts.md, "Facing:
// aligning the contact directions"): a relate block turns its place toward the other's point
// and leaves the distance alone; a support block of a palm faces its object as a touch does;
// a near block does not turn.
#include <gtest/gtest.h>

#include <regex>
#include <tuple>

#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using body::JointName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;

using contact_test::joint;
using contact_test::Outcome;
using contact_test::place_direction;
using contact_test::place_point;
using contact_test::pose_at;
using contact_test::read;
using contact_test::run;

double degrees(double radians) { return radians / body::kDegree; }

std::string relate_score(const std::string& relation) {
  return std::regex_replace(read(LABANSIM_SOURCE_DIR "/examples/contact_relate.score"),
                            std::regex("point 1/4 relate"), "point 1/4 " + relation);
}

// The box's point nearest `p` (an axis-aligned box: the clamp of p to it).
Vec3 nearest_on_box(const Vec3& p) {
  const Vec3 lo(0.5, 0.4, 0.0), hi(0.9, 0.8, 0.5);
  return glm::clamp(p, lo, hi);
}

TEST(ContactAddress, ARelatedPalmTurnsTowardTheBoxAndStaysWhereItsArmPutsIt) {
  const Outcome r = run(relate_score("relate"));
  std::string none = read(LABANSIM_SOURCE_DIR "/examples/contact_relate.score");
  none = none.substr(0, none.find("  contacts {")) + "}\n";
  const Outcome free = run(none);
  ASSERT_EQ(r.blocks.size(), 1u);
  const auto& f = r.result.figures.front();
  const auto& b = r.blocks[0].block;
  ASSERT_EQ(b.kind, messages::BlockKind::relate);
  const PoseRecord& p = pose_at(f, Rational(1));
  const Vec3 point = place_point(p, b.place_1);
  const Vec3 toward = nearest_on_box(point) - point;
  const double off = degrees(body::angle_between(place_direction(p, b.place_1), toward));
  // Without the contact sign: the palm's normal where it would be without addressing the box.
  const PoseRecord& q = pose_at(free.result.figures.front(), Rational(1));
  const double before = degrees(body::angle_between(place_direction(q, b.place_1), toward));
  const double moved =
      glm::length(joint(p, JointName::right_wrist) - joint(q, JointName::right_wrist));
  std::cout << "palm off the line to the box: " << off << " deg (without the relate " << before
            << " deg); wrist moved " << moved * 1000 << " mm; " << glm::length(toward) * 1000
            << " mm from the box\n";
  EXPECT_GT(before, 20.0);  // the test means something: the palm had to turn
  EXPECT_LT(off, 2.0);
  EXPECT_LT(moved, 1e-3);  // a relate does not pull the hand to the box
  EXPECT_GT(glm::length(toward), 0.2);
  ASSERT_FALSE(f.contacts.empty());
  EXPECT_EQ(f.contacts[0].status, Status::made);
  for (const auto& c : f.contacts) EXPECT_NE(c.status, Status::facing_short);
}

TEST(ContactAddress, WhichBlocksAlign) {
  messages::ContactBlock b;
  b.place_1.source = messages::VirtualContact::BodySource{0, body::SegmentName::right_hand, {}};
  b.place_1.direction = Vec3(0, 0, -1);
  b.place_2.source = messages::VirtualContact::ObjectSource{0};
  for (const auto& [kind, aligns, addresses_] :
       {std::tuple{messages::BlockKind::touch, true, false},
        std::tuple{messages::BlockKind::support, true, false},
        std::tuple{messages::BlockKind::relate, true, true},
        std::tuple{messages::BlockKind::near, false, false}}) {
    b.kind = kind;
    EXPECT_EQ(aligns_directions(b), aligns) << static_cast<int>(kind);
    EXPECT_EQ(addresses(b), addresses_) << static_cast<int>(kind);
  }
  // A foot's support is the progression processor's (§6.1): it does not face the floor.
  b.kind = messages::BlockKind::support;
  b.place_1.source = messages::VirtualContact::BodySource{0, body::SegmentName::left_foot, {}};
  EXPECT_FALSE(aligns_directions(b));
  // Misfacing: opposition for a touch, the line to the other point for a relate.
  b.kind = messages::BlockKind::touch;
  b.place_1.source = messages::VirtualContact::BodySource{0, body::SegmentName::right_hand, {}};
  const Vec3 p1(0, 0, 1), p2(1, 0, 1);
  EXPECT_NEAR(*misfacing(b, p1, p2, Vec3(1, 0, 0), Vec3(-1, 0, 0)), 0.0, 1e-12);
  EXPECT_NEAR(degrees(*misfacing(b, p1, p2, Vec3(0, 0, -1), Vec3(-1, 0, 0))), 90.0, 1e-9);
  b.kind = messages::BlockKind::relate;
  EXPECT_NEAR(*misfacing(b, p1, p2, Vec3(1, 0, 0), Vec3(0, 0, 1)), 0.0, 1e-12);
  EXPECT_NEAR(degrees(*misfacing(b, p1, p2, Vec3(0, 0, -1), std::nullopt)), 90.0, 1e-9);
}

TEST(ContactAddress, SupportingPalmsFaceTheBarreOrSayWhyNot) {
  const std::string text = read(LABANSIM_SOURCE_DIR "/examples/contact_weights.score");
  const Outcome r = run(text);
  const Outcome alone = run(text.substr(0, text.find("  contacts {")) + "}\n");
  const auto& f = r.result.figures.front();
  ASSERT_EQ(r.blocks.size(), 2u);
  for (const auto& cb : r.blocks) {
    const auto& b = cb.block;
    ASSERT_EQ(b.kind, messages::BlockKind::support);
    // The barre along Y at x = 0.4, z = 1.2: its outward normal at a point.
    auto off = [&](const PoseRecord& p) {
      const Vec3 point = place_point(p, b.place_1);
      const Vec3 normal = glm::normalize(Vec3(point.x - 0.4, 0.0, point.z - 1.2));
      return degrees(body::angle_between(place_direction(p, b.place_1), -normal));
    };
    const double angle = off(pose_at(f, Rational(1)));
    const double unfaced = off(pose_at(alone.result.figures.front(), Rational(1)));
    std::cout << cb.name_1 << ": palm " << angle << " deg from facing the barre at 1 (without the "
              << "contacts " << unfaced << " deg)\n";
    EXPECT_LT(angle, unfaced - 5.0);
    if (angle < 2.0) continue;
    // Cut short by a limit: said in the report, with the angle the pose shows.
    bool said = false;
    for (const auto& c : f.contacts) {
      if (c.status != Status::facing_short || c.block != b.id || c.time != Rational(1)) continue;
      said = true;
      EXPECT_NEAR(degrees(c.angle), angle, 0.01);
      EXPECT_TRUE(c.limit.has_value());
    }
    EXPECT_TRUE(said) << cb.name_1 << " is " << angle << " deg short and the report says nothing";
  }
  for (const auto& c : f.contacts) EXPECT_NE(c.status, Status::failed);
}

}  // namespace
}  // namespace labansim::monitor
