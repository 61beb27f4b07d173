// A joint processor driven alone receiving an instruction dispatched by the progression
// processor (§2.4, §6): it keeps it in its input as a substream of its own, starts it exactly
// at the dispatched time and runs it with its normal engine.
#include <gtest/gtest.h>

#include "actors/body_port.hpp"
#include "actors/joint_processor.hpp"
#include "actors/register_engine.hpp"

namespace labansim::actors {
namespace {

using body::JointName;
using messages::Rational;

messages::DirectionSign wrist_forward() {
  messages::DirectionSign d;
  d.duration = Rational(1, 2);
  d.direction = messages::CoordinateTriple{messages::Horizontal::place, messages::Level::middle,
                                           messages::Sagittal::forward};
  d.proximal_joint = JointName::left_shoulder;
  d.kind = messages::DescriptionKind::position;
  return d;
}

TEST(DispatchedInstruction, StartsExactlyAtItsTimeAndRunsWithTheEngine) {
  auto db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  const messages::Stream empty{};
  JointProcessor p(JointName::left_wrist, empty,
                   std::make_shared<RegisterEngine>(InterpretOptions{}, ExecutionOptions{}));
  // Nothing of its own: dormant from the first cycle.
  auto report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(0), Rational(0)}, port));
  EXPECT_TRUE(report.dormant);
  EXPECT_FALSE(report.shortest_delay);

  // In advance: an instruction to start at 3/4.
  const auto ack = std::get<messages::DispatchAck>(
      p.handle(messages::Dispatch{JointName::left_wrist, Rational(3, 4), wrist_forward()}, port));
  EXPECT_TRUE(ack.in_time);
  EXPECT_FALSE(p.dormant());

  // Before its time: no pair, and the processor asks for a cycle boundary at 3/4 exactly.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1, 4), Rational(1, 4)}, port));
  EXPECT_TRUE(report.active.empty());
  EXPECT_TRUE(report.events.empty());
  EXPECT_EQ(report.shortest_delay, Rational(1, 2));
  EXPECT_FALSE(report.dormant);

  // At 3/4 it starts: a direction pair of the wrist with its own fixed end.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(3, 4), Rational(1, 2)}, port));
  ASSERT_EQ(report.active.size(), 1u);
  EXPECT_EQ(report.active[0].processor, JointName::left_wrist);
  EXPECT_EQ(report.active[0].fixed_end, JointName::left_shoulder);
  EXPECT_EQ(report.active[0].kind, "direction");
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, messages::InstructionEvent::Kind::started);
  EXPECT_EQ(report.events[0].instruction, "direction 1/2");
  EXPECT_EQ(report.events[0].detail, "dispatched by the progression processor");
  EXPECT_EQ(report.shortest_delay, Rational(1, 2));

  // Two cycles of 1/4: the wrist ends forward at the shoulder's height, an arm's length away.
  const body::Vec3 shoulder = db.position(JointName::left_shoulder);
  const double arm = glm::length(db.position(JointName::left_wrist) - shoulder);
  const auto id = report.active[0].id;
  p.handle(messages::Execute{{id}, Rational(1, 4)}, port);
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1), Rational(1, 4)}, port));
  ASSERT_EQ(report.active.size(), 1u);
  p.handle(messages::Execute{{id}, Rational(1, 4)}, port);
  const body::Vec3 w = db.position(JointName::left_wrist) - shoulder;
  EXPECT_NEAR(w.x, arm, 1e-6);
  EXPECT_NEAR(w.y, 0.0, 1e-6);
  EXPECT_NEAR(w.z, 0.0, 1e-6);

  // At 5/4 it has finished and the processor is dormant again.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(5, 4), Rational(1, 4)}, port));
  EXPECT_TRUE(report.active.empty());
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, messages::InstructionEvent::Kind::finished);
  EXPECT_TRUE(report.dormant);
}

TEST(DispatchedInstruction, ArrivingAfterItsStartIsLateAndStartsAtTheNextCycle) {
  auto db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  const messages::Stream empty{};
  JointProcessor p(JointName::left_wrist, empty,
                   std::make_shared<RegisterEngine>(InterpretOptions{}, ExecutionOptions{}));
  p.handle(messages::BeginCycle{Rational(1), Rational(0)}, port);
  const auto ack = std::get<messages::DispatchAck>(
      p.handle(messages::Dispatch{JointName::left_wrist, Rational(1), wrist_forward()}, port));
  EXPECT_FALSE(ack.in_time);
  const auto report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(5, 4), Rational(1, 4)}, port));
  EXPECT_EQ(report.active.size(), 1u);
}

TEST(DispatchedInstruction, RunsBesideTheProcessorsOwnStream) {
  auto db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  messages::Stream own;
  own.elements.push_back(messages::Substream{{messages::NullInstruction{Rational(2)}}});
  JointProcessor p(JointName::left_wrist, own,
                   std::make_shared<RegisterEngine>(InterpretOptions{}, ExecutionOptions{}));
  p.handle(messages::BeginCycle{Rational(0), Rational(0)}, port);
  p.handle(messages::Dispatch{JointName::left_wrist, Rational(1, 2), wrist_forward()}, port);
  auto report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1, 2), Rational(1, 2)}, port));
  // Its own rest goes on (delay 3/2) beside the dispatched direction (delay 1/2).
  ASSERT_EQ(report.active.size(), 1u);
  EXPECT_EQ(report.shortest_delay, Rational(1, 2));
  p.handle(messages::Execute{{report.active[0].id}, Rational(1, 2)}, port);
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1), Rational(1, 2)}, port));
  EXPECT_TRUE(report.active.empty());
  EXPECT_EQ(report.shortest_delay, Rational(1));
  EXPECT_FALSE(report.dormant);
}

}  // namespace
}  // namespace labansim::actors
