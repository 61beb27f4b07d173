// The monitor answers a direction step's first query with its Execute (messages::StepAnswer,
// docs/architecture.md): the same run with and without those answers gives the same poses,
// bit for bit, and with them the answered steps ask nothing for it.
#include <gtest/gtest.h>

#include <cstring>

#include "actors/register_engine.hpp"
#include "network/simulation.hpp"

namespace labansim::network {
namespace {

using messages::Rational;

// Every joint but the root holds (§4.2.2) or, for the arms and legs, moves to a position
// (§4.2.1), from its parent; the root rests.
messages::Program whole_body() {
  messages::Program p;
  p.settings.frame_rate = Rational(25);
  messages::FigureProgram f;
  f.name = "all";
  const body::Rooting rooting;
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    const auto j = body::joint_at(i);
    messages::Substream s;
    if (const auto parent = rooting.parent(j)) {
      messages::DirectionSign d;
      d.duration = Rational(1);
      d.proximal_joint = *parent;
      const bool limb = j == body::JointName::left_wrist || j == body::JointName::right_wrist ||
                        j == body::JointName::left_ankle || j == body::JointName::right_ankle;
      d.kind = limb ? messages::DescriptionKind::position : messages::DescriptionKind::movement;
      d.direction =
          limb ? messages::CoordinateTriple{messages::Horizontal::place, messages::Level::middle,
                                            messages::Sagittal::forward}
               : messages::CoordinateTriple{messages::Horizontal::place, messages::Level::middle,
                                            messages::Sagittal::place};
      s.instructions.push_back(d);
    } else {
      s.instructions.push_back(messages::NullInstruction{Rational(1)});
    }
    messages::JointStream js;
    js.joint = j;
    js.stream.elements.push_back(s);
    f.streams.push_back(js);
  }
  p.figures.push_back(f);
  return p;
}

// The real engine, its states declaring no first query: the monitor sends no answers.
class Unanswered final : public actors::InstructionEngine {
 public:
  class State final : public actors::ExecutionState {
   public:
    explicit State(std::unique_ptr<actors::ExecutionState> s) : s_(std::move(s)) {}
    body::JointName fixed_end() const override { return s_->fixed_end(); }
    body::JointName augmented_scope_joint() const override { return s_->augmented_scope_joint(); }
    int local_order() const override { return s_->local_order(); }
    void step(const Rational& interval, const Rational& remaining, actors::BodyPort& port,
              std::vector<messages::InstructionEvent>& events) override {
      s_->step(interval, remaining, port, events);
    }

   private:
    std::unique_ptr<actors::ExecutionState> s_;
  };
  std::unique_ptr<actors::ExecutionState> interpret(const messages::Instruction& i,
                                                    body::JointName processor,
                                                    actors::BodyPort& port) override {
    auto s = engine_.interpret(i, processor, port);
    return s ? std::make_unique<State>(std::move(s)) : nullptr;
  }

 private:
  actors::RegisterEngine engine_{actors::InterpretOptions{}, actors::ExecutionOptions{}};
};

SimulationResult run(bool answered) {
  SimulationOptions o;
  o.record = true;
  auto make = [answered]() -> std::shared_ptr<actors::InstructionEngine> {
    if (!answered) return std::make_shared<Unanswered>();
    return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                    actors::ExecutionOptions{});
  };
  return simulate(whole_body(), "", o, make, monitor::make_policy("paper")).value();
}

bool same_bits(const auto& a, const auto& b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

TEST(StepAnswer, SamePosesWithAndWithoutAndFewerMessages) {
  const auto with = run(true), without = run(false);
  const auto& a = with.figures[0];
  const auto& b = without.figures[0];
  ASSERT_EQ(a.poses.size(), b.poses.size());
  ASSERT_GT(a.poses.size(), 20u);
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    EXPECT_TRUE(same_bits(a.poses[i].joints, b.poses[i].joints)) << "frame " << i;
    EXPECT_TRUE(same_bits(a.poses[i].crosses, b.poses[i].crosses)) << "frame " << i;
  }
  // The wrists and ankles really moved.
  const auto wrist = static_cast<std::size_t>(body::index(body::JointName::left_wrist));
  EXPECT_GT(glm::length(a.poses.back().joints[wrist] - a.poses.front().joints[wrist]), 0.1);
  // With answers: every Execute of a direction step carries one, and no step asks for it.
  std::size_t answered = 0, asked = 0, unanswered_asked = 0;
  for (const auto& e : a.record.entries()) {
    answered += e.type == "Execute" && e.payload.find("\"answer\":{") != std::string::npos;
    asked += e.type == "Query" && e.payload.find("resolve_with_position") != std::string::npos;
  }
  for (const auto& e : b.record.entries())
    unanswered_asked +=
        e.type == "Query" && e.payload.find("resolve_with_position") != std::string::npos;
  EXPECT_EQ(asked, 0u);
  EXPECT_EQ(answered, unanswered_asked);
  EXPECT_GT(answered, 23u * 20u);
  EXPECT_EQ(a.messages + 2 * answered, b.messages);
}

}  // namespace
}  // namespace labansim::network
