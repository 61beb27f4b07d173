// The policies for studying scheduling heuristics (docs/priorities.md, "The alternative
// policies"): narrowest-scope-first, contacts-first, round-robin, random.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

#include "monitor/priority.hpp"
#include "tests/monitor/priority_fixture.hpp"

namespace labansim::monitor {
namespace {

using testing::ids_in_order;
using testing::J;
using testing::pair;
using V = std::vector<int>;

// Two instructions of the right wrist, one of the elbow, the left knee and the center shoulder.
const std::vector<ScopedInstruction> kPairs{
    pair(1, J::right_wrist, J::right_shoulder, {}, local_order::direction_position),
    pair(2, J::right_wrist, J::right_elbow, {}, local_order::twist),
    pair(3, J::right_elbow, J::right_shoulder), pair(4, J::left_knee, J::left_hip),
    pair(5, J::center_shoulder, J::center_hip)};

std::vector<int> at_cycle(const PriorityPolicy& policy, std::uint64_t cycle,
                          const std::vector<ScopedInstruction>& pairs = kPairs) {
  const Rooting rooting;
  PriorityContext context{rooting, {}, {}};
  context.cycle = cycle;
  return flatten(policy.order(pairs, context));
}

TEST(StudyPolicies, NarrowestScopeFirstByTheJointCountOfTheSmallestTree) {
  // Widths: the wrist 3 (from the elbow), the elbow 4, the knee 4, the center shoulder 16
  // (its path from the center hip and the whole upper body). Equal widths in joint order.
  const auto policy = make_policy("narrowest-scope-first");
  const auto order = policy->order(kPairs, {Rooting(), {}, {}});
  EXPECT_EQ(flatten(order), (V{2, 1, 3, 4, 5}));
  EXPECT_EQ(order.groups.front().standing, Standing::by_scope);
}

TEST(StudyPolicies, NarrowestScopeDependsOnTheRooting) {
  // Under the default root the knee from the hip holds the leg below it (4 joints) and the
  // center shoulder from the center hip 16; standing on the left ankle the knee's subtree is
  // the whole body but the left ankle and foot (22), the center shoulder's tree is unchanged.
  const auto policy = make_policy("narrowest-scope-first");
  const std::vector pairs{pair(1, J::left_knee, J::left_hip),
                          pair(2, J::center_shoulder, J::center_hip)};
  EXPECT_EQ(ids_in_order(*policy, pairs, Rooting()), (V{1, 2}));
  EXPECT_EQ(ids_in_order(*policy, pairs, Rooting(J::left_ankle)), (V{2, 1}));
}

TEST(StudyPolicies, ContactsFirstMovesTheDelegatesBeforeThePapersOrder) {
  const auto policy = make_policy("contacts-first");
  const auto paper = make_policy("paper");
  EXPECT_EQ(ids_in_order(*policy, kPairs, Rooting()), ids_in_order(*paper, kPairs, Rooting()));
  const Rooting rooting;
  PriorityContext context{rooting, {}, {}};
  context.delegated_processors = joint_set({J::right_wrist});
  EXPECT_EQ(ids_in_order(*paper, kPairs, rooting), (V{4, 5, 3, 1, 2}));
  EXPECT_EQ(flatten(policy->order(kPairs, context)), (V{1, 2, 4, 5, 3}));
}

TEST(StudyPolicies, RoundRobinRotatesTheFirstProcessorEveryCycle) {
  const auto policy = make_policy("round-robin");
  EXPECT_TRUE(policy->varies_by_cycle());
  // Joint order: center shoulder, right elbow, right wrist, left knee.
  EXPECT_EQ(at_cycle(*policy, 0), (V{5, 3, 2, 1, 4}));
  EXPECT_EQ(at_cycle(*policy, 1), (V{3, 2, 1, 4, 5}));
  EXPECT_EQ(at_cycle(*policy, 2), (V{2, 1, 4, 5, 3}));
  EXPECT_EQ(at_cycle(*policy, 3), (V{4, 5, 3, 2, 1}));
  EXPECT_EQ(at_cycle(*policy, 4), at_cycle(*policy, 0));
  EXPECT_TRUE(at_cycle(*policy, 7, {}).empty());
}

TEST(StudyPolicies, RandomIsFixedBySeedAndCycleAndNamesItsSeed) {
  const auto a = make_policy("random", PolicyParameters{7});
  const auto b = make_policy("random", PolicyParameters{7});
  EXPECT_TRUE(a->varies_by_cycle());
  EXPECT_EQ(a->parameters(), "seed=7");
  EXPECT_EQ(policy_label(*a), "random seed=7");
  EXPECT_EQ(policy_label(*make_policy("paper")), "paper");
  std::set<std::vector<int>> orders;
  std::set<int> firsts;
  for (std::uint64_t cycle = 0; cycle < 64; ++cycle) {
    const auto order = at_cycle(*a, cycle);
    EXPECT_EQ(order, at_cycle(*b, cycle)) << cycle;
    auto sorted = order;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, (V{1, 2, 3, 4, 5})) << cycle;  // every id once
    const auto wrist = std::find(order.begin(), order.end(), 2);
    ASSERT_NE(wrist, order.end());
    EXPECT_EQ(*(wrist + 1), 1);  // one processor's group stays in §4.3 order
    orders.insert(order);
    firsts.insert(order.front());
  }
  EXPECT_GE(orders.size(), 12u);  // of the 24 orders of four groups
  EXPECT_EQ(firsts, (std::set<int>{2, 3, 4, 5}));
  std::size_t differ = 0;
  const auto other = make_policy("random", PolicyParameters{8});
  for (std::uint64_t cycle = 0; cycle < 16; ++cycle) differ += at_cycle(*a, cycle) != at_cycle(*other, cycle);
  EXPECT_GE(differ, 8u);
}

TEST(StudyPolicies, EveryPolicyOrdersEveryIdOnceInAnyInputOrder) {
  for (auto name : policy_names()) {
    const auto policy = make_policy(name, PolicyParameters{3});
    auto shuffled = kPairs;
    std::reverse(shuffled.begin(), shuffled.end());
    for (std::uint64_t cycle = 0; cycle < 5; ++cycle) {
      EXPECT_EQ(at_cycle(*policy, cycle), at_cycle(*policy, cycle, shuffled)) << name;
    }
  }
}

}  // namespace
}  // namespace labansim::monitor
