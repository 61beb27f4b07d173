// §5.2 a score's support sign of a foot on the floor (examples/contact_signs.score, figure ben):
// the sliding foot place may use any point of its sphere ("a sliding location will allow a
// contact to occur anywhere on the sphere"), so the standing foot's sole is on the floor and
// the support is made without moving the foot (which the supporting ankle forbids).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "tests/monitor/contact_run.hpp"

namespace labansim::monitor {
namespace {

using messages::PoseRecord;
using network::FigureResult;
using body::SegmentName;
using body::Vec3;
using messages::Rational;
using Status = ContactRecord::Status;
using namespace contact_test;

const PoseRecord& pose_at(const FigureResult& f, const Rational& t) {
  for (const auto& p : f.poses) {
    if (p.time == t) return p;
  }
  ADD_FAILURE() << "no pose at " << t;
  return f.poses.front();
}

TEST(ContactSupport, AScoresFootSupportOnTheFloorIsMadeOnItsSphere) {
  const Outcome o = run(read(LABANSIM_SOURCE_DIR "/examples/contact_signs.score"));
  ASSERT_EQ(o.result.figures.size(), 2U);
  const FigureResult& ben = o.result.figures[1];
  // The block: ben's right foot (place 1, sliding, on its sole sphere) with the floor.
  const CompiledBlock* foot = nullptr;
  for (const auto& b : o.blocks) {
    if (b.block.kind == messages::BlockKind::support) foot = &b;
  }
  ASSERT_NE(foot, nullptr);
  const auto& src = std::get<messages::VirtualContact::BodySource>(foot->block.place_1.source);
  EXPECT_EQ(src.which, SegmentName::right_foot);
  ASSERT_TRUE(src.using_sphere);
  EXPECT_EQ(foot->block.place_1.location, messages::VirtualContact::Location::sliding);
  // The judgement at 1: made, at a distance under a micrometre.
  const ContactRecord* made = nullptr;
  for (const auto& r : ben.contacts) {
    if (r.block == foot->block.id && r.time == Rational(1)) made = &r;
  }
  ASSERT_NE(made, nullptr);
  std::cout << "ben's right foot with the floor at 1: " << name(made->status) << ", "
            << made->distance * 1000 << " mm\n";
  EXPECT_EQ(made->status, Status::made);
  EXPECT_LT(made->distance, 1e-6);
  // In the pose at 1 the lowest point of the sole sphere is on the floor; the sign's skin
  // point (the fixed reading, the normal of the sloping bone) is 7.6 mm above it: the cause
  // of the failure before (the supporting ankle forbids moving the foot down to it).
  const PoseRecord& p = pose_at(ben, Rational(1));
  const auto& sphere = ben.standard.segment(src.which).surface[*src.using_sphere];
  const Vec3 centre = origin(p, src.which) + cross(p, src.which) * sphere.origin;
  EXPECT_NEAR(centre.z - sphere.radius, 0.0, 1e-6);
  const double skin = place_point(p, foot->block.place_1).z;
  std::cout << "the sign's skin point: " << skin * 1000 << " mm above the floor\n";
  EXPECT_NEAR(skin, 7.632e-3, 0.05e-3);
  // Nothing was asked of the foot: no limit reported for the generated instruction.
  for (const auto& e : ben.events) {
    EXPECT_FALSE(e.event.kind == messages::InstructionEvent::Kind::limit &&
                 e.event.processor == body::JointName::right_end_of_foot)
        << e.time << " " << e.event.detail;
  }
  // The frames list the support from 1 and the foot bears weight.
  EXPECT_TRUE(std::find(p.contacts.begin(), p.contacts.end(), "ben right_foot - the floor") !=
              p.contacts.end());
}

}  // namespace
}  // namespace labansim::monitor
