// A direction sign over a long chain (issue #4): the right wrist from the lower rim of the rib
// cage (thorax, sternal link, collarbone, upper arm, forearm). The arm held straight forward
// moves further forward than it reaches: the chest leans, every cycle is completed, and the
// same movement from the clavicle (the three segments alone) falls short.
#include <gtest/gtest.h>

#include "../body/test_support.hpp"
#include "execution_support.hpp"

namespace labansim::actors {
namespace {

using namespace labansim::actors::testing;
using H = messages::Horizontal;
using L = messages::Level;
using S = messages::Sagittal;

constexpr JointName kWrist = JointName::right_wrist;

struct Outcome {
  Vec3 start, end;
  bool every_cycle_completed = true;
  double thorax_turn = 0;
};

Outcome forward_movement(JointName proximal) {
  Body b;
  const double arm = b.db.segment(body::SegmentName::right_upper_arm).distance +
                     b.db.segment(body::SegmentName::right_forearm).distance;
  EXPECT_TRUE(b.port
                  .move(kWrist, b.at(JointName::right_shoulder) + Vec3(arm, 0, 0),
                        JointName::right_shoulder)
                  .completed);
  const Vec3 thorax = b.db.relation_of(b.db.pose(), body::SegmentName::thorax).direction;
  Outcome o;
  o.start = b.at(kWrist);
  // §4.2.2 movement: 0.25 m per time unit (our default) for 1/2: 0.125 m forward.
  auto i = interpret_ok(direction(Rational{1, 2}, triple(H::place, L::middle, S::forward), proximal,
                                  messages::DescriptionKind::movement),
                        kWrist, b.port);
  run(i.registers[0], 5, Rational{1, 10}, b.port,
      [&](int, const StepReport& r) { o.every_cycle_completed &= r.completed; });
  o.end = b.at(kWrist);
  o.thorax_turn = body::angle_between(
      thorax, b.db.relation_of(b.db.pose(), body::SegmentName::thorax).direction);
  body::testing::expect_lengths_kept(b.db);
  body::testing::expect_within_limits(b.db);
  return o;
}

TEST(LongChainExecution, TheChestLeansSoTheWristGoesOn) {
  const Outcome o = forward_movement(JointName::lower_rim_of_rib_cage);
  EXPECT_TRUE(o.every_cycle_completed);
  expect_near(o.end, o.start + Vec3(0.125, 0, 0), kMillimetre, "end");
  EXPECT_GT(o.thorax_turn, 3 * body::kDegree);
}

TEST(LongChainExecution, TheThreeSegmentsAloneFallShort) {
  const Outcome o = forward_movement(JointName::right_clavicle);
  EXPECT_FALSE(o.every_cycle_completed);
  EXPECT_GT(glm::length(o.end - (o.start + Vec3(0.125, 0, 0))), 0.01);
  EXPECT_EQ(o.thorax_turn, 0.0);
}

}  // namespace
}  // namespace labansim::actors
