// A joint processor driven alone, in the manner of CAF's deterministic test fixture: feed its
// mailbox one message at a time and read its replies, with a data base behind a direct port.
#include "actors/joint_processor.hpp"

#include <gtest/gtest.h>

#include "actors/body_port.hpp"

namespace labansim::actors {
namespace {

using messages::Rational;

// A test engine: every direction sign turns its joint about the room's Y axis from its
// proximal joint, by 0.1 rad per unit of time (what it computes is not under test here).
class TurnEngine final : public InstructionEngine {
 public:
  class State final : public ExecutionState {
   public:
    explicit State(body::JointName fixed) : fixed_(fixed) {}
    body::JointName fixed_end() const override { return fixed_; }
    body::JointName augmented_scope_joint() const override { return fixed_; }
    int local_order() const override { return 7; }
    void step(const Rational& interval, const Rational&, BodyPort& port,
              std::vector<messages::InstructionEvent>& events) override {
      steps.push_back(interval);
      const double angle = 0.1 * static_cast<double>(interval.numerator()) /
                           static_cast<double>(interval.denominator());
      const auto r = port.rotate(body::JointName::left_wrist, body::Vec3(0, -1, 0), angle, fixed_);
      if (!r.completed)
        events.push_back({messages::InstructionEvent::Kind::limit, 0, {}, {}, "limit", {}, 0});
    }
    std::vector<Rational> steps;

   private:
    body::JointName fixed_;
  };
  std::unique_ptr<ExecutionState> interpret(const messages::Instruction& i, body::JointName,
                                            BodyPort&) override {
    if (const auto* d = std::get_if<messages::DirectionSign>(&i)) {
      return std::make_unique<State>(d->proximal_joint);
    }
    return nullptr;
  }
};

messages::Stream two_directions() {
  messages::DirectionSign d;
  d.duration = Rational(1);
  d.proximal_joint = body::JointName::left_shoulder;
  messages::Substream s;
  s.instructions.push_back(d);
  s.instructions.push_back(messages::NullInstruction{Rational(1, 2)});
  s.instructions.push_back(d);
  messages::Stream stream;
  stream.elements.push_back(s);
  return stream;
}

TEST(JointProcessor, DrivenAloneReportsItsPairsAndDelays) {
  auto db = body::BodyDataBase::standard();
  DirectBodyPort port(db);
  const auto stream = two_directions();
  JointProcessor p(body::JointName::left_wrist, stream, std::make_shared<TurnEngine>());

  auto reply = p.handle(messages::BeginCycle{Rational(0), Rational(0)}, port);
  auto report = std::get<messages::CycleReport>(reply);
  ASSERT_EQ(report.active.size(), 1u);
  EXPECT_EQ(report.active[0].processor, body::JointName::left_wrist);
  EXPECT_EQ(report.active[0].fixed_end, body::JointName::left_shoulder);
  EXPECT_EQ(report.active[0].kind, "direction");
  EXPECT_EQ(report.shortest_delay, Rational(1));
  EXPECT_FALSE(report.dormant);
  ASSERT_EQ(report.events.size(), 1u);
  EXPECT_EQ(report.events[0].kind, messages::InstructionEvent::Kind::started);

  const body::Vec3 before = db.position(body::JointName::left_wrist);
  reply = p.handle(messages::Execute{{report.active[0].id}, Rational(1, 2)}, port);
  EXPECT_TRUE(std::get<messages::ExecuteDone>(reply).events.empty());
  EXPECT_GT(db.position(body::JointName::left_wrist).x, before.x + 0.01);  // turned forward

  // Half a unit later: still the same instruction, half a unit left.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1, 2), Rational(1, 2)}, port));
  EXPECT_EQ(report.active.size(), 1u);
  EXPECT_EQ(report.shortest_delay, Rational(1, 2));
  p.handle(messages::Execute{{report.active[0].id}, Rational(1, 2)}, port);
  // At 1 it finishes and the rest begins: no active pair, the next delay is the rest's.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(1), Rational(1, 2)}, port));
  EXPECT_TRUE(report.active.empty());
  EXPECT_EQ(report.shortest_delay, Rational(1, 2));
  ASSERT_EQ(report.events.size(), 2u);
  EXPECT_EQ(report.events[0].kind, messages::InstructionEvent::Kind::finished);
  EXPECT_EQ(report.events[1].instruction, "null 1/2");
  // At 3/2 the second direction sign; at 5/2 the processor is dormant.
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(3, 2), Rational(1, 2)}, port));
  ASSERT_EQ(report.active.size(), 1u);
  p.handle(messages::Execute{{report.active[0].id}, Rational(1)}, port);
  report = std::get<messages::CycleReport>(
      p.handle(messages::BeginCycle{Rational(5, 2), Rational(1)}, port));
  EXPECT_TRUE(report.dormant);
  EXPECT_FALSE(report.shortest_delay);
}

}  // namespace
}  // namespace labansim::actors
