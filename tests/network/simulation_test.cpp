// The processor network as a whole: fibers, the monitor's cycle, the clock, the record.
// Determinism in the manner of Box2D's test: one hash over the message record and the poses,
// equal for 1, 2 and 4 threads and over reruns.
#include "network/simulation.hpp"

#include "network/figure_body.hpp"

#include <gtest/gtest.h>

#include <map>

#include <cstdio>
#include <cstring>

namespace labansim::network {
namespace {

using messages::Rational;

// An engine double: a direction sign turns the segment of its processor about the room's Y
// axis from its proximal joint, 0.2 rad per time unit, through the monitor (what a real
// direction sign computes is tested in tests/actors).
class TurnEngine final : public actors::InstructionEngine {
 public:
  class State final : public actors::ExecutionState {
   public:
    State(body::JointName processor, body::JointName fixed)
        : processor_(processor), fixed_(fixed) {}
    body::JointName fixed_end() const override { return fixed_; }
    body::JointName augmented_scope_joint() const override { return fixed_; }
    int local_order() const override { return 7; }
    void step(const Rational& interval, const Rational&, actors::BodyPort& port,
              std::vector<messages::InstructionEvent>& events) override {
      const double dt =
          static_cast<double>(interval.numerator()) / static_cast<double>(interval.denominator());
      const body::Vec3 before = port.position(processor_);
      const auto r = port.rotate(processor_, body::Vec3(0, -1, 0), 0.2 * dt, fixed_);
      if (!r.completed)
        events.push_back({messages::InstructionEvent::Kind::limit, 0, {}, {}, "stop", {}, 0});
      (void)before;
    }

   private:
    body::JointName processor_, fixed_;
  };
  std::unique_ptr<actors::ExecutionState> interpret(const messages::Instruction& i,
                                                    body::JointName processor,
                                                    actors::BodyPort&) override {
    if (const auto* d = std::get_if<messages::DirectionSign>(&i)) {
      return std::make_unique<State>(processor, d->proximal_joint);
    }
    return nullptr;
  }
};

messages::Program two_figures() {
  messages::Program p;
  for (const char* name : {"a", "b"}) {
    messages::FigureProgram f;
    f.name = name;
    for (auto [joint, proximal] :
         {std::pair{body::JointName::left_wrist, body::JointName::left_shoulder},
          std::pair{body::JointName::right_wrist, body::JointName::right_elbow},
          std::pair{body::JointName::head, body::JointName::neck}}) {
      messages::DirectionSign d;
      d.duration = std::string(name) == "a" ? Rational(1) : Rational(3, 2);
      d.proximal_joint = proximal;
      messages::Substream s;
      s.instructions.push_back(d);
      s.instructions.push_back(messages::NullInstruction{Rational(1, 3)});
      s.instructions.push_back(d);
      messages::JointStream js;
      js.joint = joint;
      js.stream.elements.push_back(s);
      f.streams.push_back(js);
    }
    p.figures.push_back(f);
  }
  p.settings.frame_rate = Rational(10);
  return p;
}

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}

std::uint64_t hash_of(const SimulationResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& f : r.figures) {
    for (const auto& e : f.record.entries()) {
      const std::string line =
          std::to_string(e.sequence) + e.type + e.payload + std::to_string(e.from) +
          std::to_string(e.to) + std::to_string(e.time.numerator()) + "/" +
          std::to_string(e.time.denominator()) + "r" + std::to_string(e.receipt_order.value_or(0)) +
          "@" + std::to_string(e.receipt_sequence.value_or(0));
      h = fnv(h, line.data(), line.size());
    }
    for (const auto& p : f.poses) {
      for (const auto& j : p.joints) h = fnv(h, &j, sizeof j);
    }
  }
  return h;
}

SimulationResult run(int threads) {
  SimulationOptions o;
  o.threads = threads;
  auto r = simulate(
      two_figures(), "", o, [] { return std::make_shared<TurnEngine>(); },
      monitor::make_policy("paper"));
  EXPECT_TRUE(r);
  return r.value();
}

TEST(FigureBody, AStartingFacingTurnsTheBodyAndItsStanceRigidly) {
  // docs/language.md `facing`: a quarter turn clockwise seen from above faces the room's
  // right; every joint turned about the vertical through the centre of gravity.
  messages::FigureProgram plain;
  plain.name = "a";
  messages::FigureProgram turned = plain;
  turned.facing = messages::StartingFacing{messages::RevolutionSense::clockwise, Rational(1, 4)};
  const auto a = make_body(plain, "");
  const auto b = make_body(turned, "");
  ASSERT_TRUE(a && b);
  const body::Vec3 c = a.value().center_of_gravity();
  EXPECT_NEAR(glm::length(b.value().center_of_gravity() - c), 0, 1e-9);
  // Clockwise from above: (x, y) goes to (y, -x).
  auto turned_point = [&](const body::Vec3& p) {
    const body::Vec3 d = p - c;
    return c + body::Vec3(d.y, -d.x, d.z);
  };
  for (const auto j : {body::JointName::left_ankle, body::JointName::right_wrist,
                       body::JointName::head}) {
    const body::Vec3 want = turned_point(a.value().position(j));
    EXPECT_NEAR(glm::length(b.value().position(j) - want), 0, 1e-9) << body::name(j);
  }
  const body::Vec3 forward = a.value().stance()[0];
  EXPECT_NEAR(glm::length(b.value().stance()[0] - body::Vec3(forward.y, -forward.x, forward.z)),
              0, 1e-9);
  turned.facing->magnitude = Rational(0);
  EXPECT_EQ(make_body(turned, "").value().pose().root_position, a.value().pose().root_position);
}

TEST(Simulation, OneClockForEveryFigureAndFramesAtTheFixedRate) {
  const auto r = run(1);
  ASSERT_EQ(r.figures.size(), 2u);
  // Figure a ends at 1 + 1/3 + 1 = 7/3, b at 3/2 + 1/3 + 3/2 = 10/3; the clock runs to the last.
  EXPECT_EQ(r.end_time, Rational(10, 3));
  for (const auto& f : r.figures) {
    // Frames at 0, 1/10, ..., 33/10: 34 frames, the same times for both figures.
    ASSERT_EQ(f.poses.size(), 34u) << f.name;
    for (std::size_t k = 0; k < f.poses.size(); ++k)
      EXPECT_EQ(f.poses[k].time, Rational(static_cast<long>(k), 10));
  }
  // Cycles end on frame times and on every instruction boundary (1, 4/3, 3/2, 7/3, 11/6, 10/3).
  EXPECT_EQ(r.cycles, 33u + 4u);
  // The wrist of figure a turned forward during its direction signs only.
  const auto& a = r.figures[0];
  const auto wrist = static_cast<std::size_t>(body::index(body::JointName::left_wrist));
  EXPECT_GT(a.poses[10].joints[wrist].x, a.poses[0].joints[wrist].x + 0.05);
  EXPECT_NEAR(a.poses[12].joints[wrist].x, a.poses[13].joints[wrist].x, 1e-12);  // the rest
  // The head meets its stop (the skull flexes 15 degrees, 0.2 rad per unit would be more).
  bool head_stopped = false;
  for (const auto& e : a.events) {
    if (e.event.kind != messages::InstructionEvent::Kind::limit) continue;
    EXPECT_EQ(e.event.processor, body::JointName::head);
    head_stopped = true;
  }
  EXPECT_TRUE(head_stopped);
  int executes = 0;
  const auto record = a.record.entries();
  for (const auto& e : record) executes += e.type == "Execute";
  EXPECT_GT(executes, 0);
  ASSERT_FALSE(record.empty());
  // Before the first frame the monitor asks the progression processor for its stance (§2.4).
  EXPECT_EQ(record.front().type, "ProgressionStart");
  EXPECT_EQ(record.front().to, messages::kProgression);
  EXPECT_EQ(record.front().sequence, 1u);
  bool begin = false;
  for (const auto& e : record) begin |= e.type == "BeginCycle";
  EXPECT_TRUE(begin);
}

TEST(Simulation, EveryMessageGoesThroughTheRecordingRouter) {
  const auto r = run(1);
  for (const auto& f : r.figures) {
    EXPECT_EQ(f.record.size(), f.messages);
    bool mutation = false, reply = false;
    for (const auto& e : f.record.entries()) {
      mutation |= e.type == "Mutation" && e.to == messages::kMonitor;
      reply |= e.type == "MutationReply" && e.from == messages::kMonitor;
    }
    EXPECT_TRUE(mutation);
    EXPECT_TRUE(reply);
  }
}

TEST(Simulation, TheRecordHasTheReceiptOfEveryMessageInEachReceiversOrder) {
  const auto r = run(1);
  for (const auto& f : r.figures) {
    const auto record = f.record.entries();
    EXPECT_EQ(f.record.receipts(), record.size());
    std::map<messages::ActorId, std::uint64_t> taken;
    std::uint64_t sequence = 0;
    for (const auto& e : record) {
      // Sequences interleave: each send, then its receipt.
      EXPECT_EQ(e.sequence, sequence + 1);
      ASSERT_TRUE(e.receipt_order.has_value()) << e.sequence << " " << e.type;
      ASSERT_TRUE(e.receipt_sequence.has_value());
      EXPECT_EQ(*e.receipt_sequence, e.sequence + 1);
      sequence = *e.receipt_sequence;
      // The receiver took its messages in the record's order, one after the other.
      EXPECT_EQ(*e.receipt_order, ++taken[e.to]) << e.sequence << " to " << e.to;
    }
    EXPECT_GT(taken[messages::kMonitor], 0u);
  }
}

TEST(Simulation, DeterministicForOneTwoAndFourThreadsAndReruns) {
  const std::uint64_t golden = hash_of(run(1));
  for (int threads : {1, 2, 4}) {
    for (int rerun = 0; rerun < 3; ++rerun) {
      EXPECT_EQ(hash_of(run(threads)), golden) << threads << " threads, rerun " << rerun;
    }
  }
}

}  // namespace
}  // namespace labansim::network
