// The network one message at a time (network/stepping.hpp, after CAF's deterministic fixture):
// the order of the messages between actors in the six steps of one cycle of the paper's walk,
// and a stepped run that computes what a run computes.
#include "network/stepping.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "actors/register_engine.hpp"
#include "notation/score.hpp"
#include "tests/network/stepping_fixture.hpp"

namespace labansim::network {
namespace {

using namespace testing;  // NOLINT: the fixture's vocabulary
using actors::CycleStep;

messages::Program walk() {
  std::ifstream in(std::string(LABANSIM_SOURCE_DIR) + "/examples/walk.score");
  std::stringstream ss;
  ss << in.rdbuf();
  auto p = notation::read_score(ss.str(), "walk.score");
  EXPECT_TRUE(p);
  return p.value();
}

std::shared_ptr<actors::InstructionEngine> engine() {
  return std::make_shared<actors::RegisterEngine>(actors::InterpretOptions{},
                                                  actors::ExecutionOptions{});
}

std::unique_ptr<SteppingNetwork> stepping(const messages::Program& p) {
  auto n = SteppingNetwork::make(p, 0, "", engine, monitor::make_policy("paper"));
  EXPECT_TRUE(n);
  return std::move(n.value());
}

using body::JointName;
using messages::kMonitor;
using messages::kProgression;

messages::ActorId processor(JointName j) { return messages::processor_actor(j); }

// One conversation of the monitor with `j` opened by a message already delivered: the
// processor's queries, each answered, until its reply of type Reply.
template <typename Reply>
void serve(SteppingNetwork& net, JointName j, CycleStep step) {
  while (const actors::Envelope* e = net.next()) {
    if (!std::holds_alternative<messages::QueryReply>(e->message)) break;
    expect<messages::QueryReply>(net).from(kMonitor).in(step).to(processor(j));
    if (std::holds_alternative<messages::Query>(net.next()->message))
      expect<messages::Query>(net).from(processor(j)).in(step).to(kMonitor);
  }
  expect<Reply>(net).from(processor(j)).in(step).to(kMonitor);
}

// Cycle 28 of the paper's walk, from t = 1: the right heel has struck, the left foot's swing is
// dispatched, the arms swing. Every step of §2.3 in its order, every message
// through the monitor.
TEST(SteppingNetwork, TheSixStepsOfOneCycleOfTheWalkInOrder) {
  const auto program = walk();
  auto net = stepping(program);
  while (net->next() != nullptr && net->next()->conversation.cycle < 28) net->deliver();
  ASSERT_NE(net->next(), nullptr);
  EXPECT_EQ(net->next()->conversation.time, messages::Rational(1));

  // Step 1: the walk has no contact signs: no conversation. Step 2 opens with a BeginCycle to
  // every live processor at once, in joint order.
  const JointName live[] = {JointName::left_wrist, JointName::right_wrist, JointName::right_ankle,
                            JointName::right_end_of_foot};
  for (JointName j : live)
    expect<messages::BeginCycle>(*net).from(kMonitor).in(CycleStep::interrogate).to(processor(j));
  // They fetch and interpret side by side: the wrists ask for a cross first, the right ankle
  // and foot (their dispatched swing over) report at once.
  expect<messages::Query>(*net).from(processor(live[0])).to(kMonitor);
  expect<messages::Query>(*net).from(processor(live[1])).to(kMonitor);
  expect<messages::CycleReport>(*net).from(processor(live[2])).to(kMonitor);
  expect<messages::CycleReport>(*net).from(processor(live[3])).to(kMonitor);
  // The monitor serves one conversation at a time, in joint order, each to its report.
  serve<messages::CycleReport>(*net, live[0], CycleStep::interrogate);
  serve<messages::CycleReport>(*net, live[1], CycleStep::interrogate);
  // Then the progression processor, after the joint processors.
  expect<messages::BeginCycle>(*net).from(kMonitor).in(CycleStep::interrogate).to(kProgression);
  expect<messages::CycleReport>(*net).from(kProgression).to(kMonitor);

  // Step 3: the progression processor moves the body by queries and mutations to the monitor,
  // then the monitor passes on what it dispatches (§6), each in a conversation of its own:
  // the left ankle's path and the left foot's two orientations.
  expect<messages::Progress>(*net).from(kMonitor).in(CycleStep::progression).to(kProgression);
  EXPECT_GT(
      (allow<messages::Query, messages::QueryReply, messages::Mutation, messages::MutationReply>(
          *net)),
      10u);
  const auto report = expect<messages::ProgressReport>(*net)
                          .from(kProgression)
                          .in(CycleStep::progression)
                          .to(kMonitor);
  ASSERT_EQ(report.dispatches.size(), 3u);
  const JointName dispatched[] = {JointName::left_ankle, JointName::left_end_of_foot,
                                  JointName::left_end_of_foot};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(report.dispatches[k].processor, dispatched[k]);
    expect<messages::Dispatch>(*net)
        .from(kMonitor)
        .in(CycleStep::progression)
        .to(processor(dispatched[k]));
    expect<messages::DispatchAck>(*net).from(processor(dispatched[k])).to(kMonitor);
  }

  // Step 4: the pairs in the monitor's priority order, one conversation per group (§5.1).
  for (JointName j : {JointName::left_wrist, JointName::right_wrist}) {
    expect<messages::Execute>(*net).from(kMonitor).in(CycleStep::execute).to(processor(j));
    allow<messages::Query, messages::QueryReply, messages::Mutation, messages::MutationReply>(*net);
    expect<messages::ExecuteDone>(*net).from(processor(j)).in(CycleStep::execute).to(kMonitor);
  }

  // Step 5: balance (§6.2).
  expect<messages::Balance>(*net).from(kMonitor).in(CycleStep::balance).to(kProgression);
  allow<messages::Query, messages::QueryReply, messages::Mutation, messages::MutationReply>(*net);
  expect<messages::BalanceReport>(*net).from(kProgression).in(CycleStep::balance).to(kMonitor);

  // Step 6 records the pose and sends nothing: the next message opens cycle 29's step 2.
  ASSERT_NE(net->next(), nullptr);
  EXPECT_EQ(net->next()->conversation.cycle, 29u);
  EXPECT_EQ(net->next()->conversation.step, CycleStep::interrogate);
  EXPECT_TRUE(std::holds_alternative<messages::BeginCycle>(net->next()->message));
}

// Holding every message changes nothing that is computed: a stepped walk gives the run's
// poses, bit for bit, and its record, entry for entry.
TEST(SteppingNetwork, ASteppedWalkComputesWhatARunComputes) {
  const auto program = walk();
  auto net = stepping(program);
  net->run_to_end();
  ASSERT_TRUE(net->finished());
  const FigureResult stepped = net->take_result();
  const auto run =
      simulate(program, "", SimulationOptions{}, engine, monitor::make_policy("paper"));
  ASSERT_TRUE(run);
  const FigureResult& whole = run.value().figures[0];
  ASSERT_EQ(stepped.poses.size(), whole.poses.size());
  ASSERT_GT(stepped.poses.size(), 40u);
  for (std::size_t k = 0; k < whole.poses.size(); ++k) {
    EXPECT_EQ(stepped.poses[k].time, whole.poses[k].time);
    for (std::size_t i = 0; i < whole.poses[k].joints.size(); ++i)
      ASSERT_EQ(stepped.poses[k].joints[i], whole.poses[k].joints[i]) << "frame " << k;
  }
  const auto a = stepped.record.entries();
  const auto b = whole.record.entries();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].type, b[k].type) << k;
    ASSERT_EQ(a[k].payload, b[k].payload) << k;
    ASSERT_EQ(a[k].from, b[k].from) << k;
    ASSERT_EQ(a[k].to, b[k].to) << k;
    ASSERT_EQ(a[k].receipt_order, b[k].receipt_order) << k;
  }
  EXPECT_EQ(stepped.run.cycles, whole.run.cycles);
}

}  // namespace
}  // namespace labansim::network
