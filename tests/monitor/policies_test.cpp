// The policy interface: the factory behind `--policy`, the two alternatives, validation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "monitor/priority.hpp"
#include "tests/monitor/priority_fixture.hpp"

namespace labansim::monitor {
namespace {

using testing::ids_in_order;
using testing::J;
using testing::pair;
using V = std::vector<int>;

TEST(Policies, NamesRoundTripThroughTheFactory) {
  const auto names = policy_names();
  ASSERT_EQ(names.size(), 7u);
  EXPECT_EQ(names[0], "paper");  // the default
  EXPECT_EQ(names[1], "proximal-first");
  EXPECT_EQ(names[2], "distal-first");
  EXPECT_EQ(names[3], "narrowest-scope-first");
  EXPECT_EQ(names[4], "contacts-first");
  EXPECT_EQ(names[5], "round-robin");
  EXPECT_EQ(names[6], "random");
  for (auto n : names) {
    const auto policy = make_policy(n);
    ASSERT_NE(policy, nullptr) << n;
    EXPECT_EQ(policy->name(), n);
    EXPECT_FALSE(policy->summary().empty());
  }
  EXPECT_EQ(make_policy("Paper"), nullptr);
  EXPECT_EQ(make_policy(""), nullptr);
}

// Two instructions of the right wrist, one of the elbow, the left knee and the center shoulder.
const std::vector<ScopedInstruction> kPairs{
    pair(1, J::right_wrist, J::right_shoulder, {}, local_order::direction_position),
    pair(2, J::right_wrist, J::right_elbow, {}, local_order::twist),
    pair(3, J::right_elbow, J::right_shoulder), pair(4, J::left_knee, J::left_hip),
    pair(5, J::center_shoulder, J::center_hip)};

TEST(Policies, ProximalFirstByTreeDepthOneGroupPerProcessor) {
  const auto policy = make_policy("proximal-first");
  const auto order = policy->order(kPairs, {Rooting(), {}, {}});
  ASSERT_EQ(order.groups.size(), 4u);  // depths 2, 3, 6, 7
  EXPECT_EQ(order.groups[0].processor, J::left_knee);
  EXPECT_EQ(order.groups[1].processor, J::center_shoulder);
  EXPECT_EQ(order.groups[2].processor, J::right_elbow);
  EXPECT_EQ(order.groups[3].processor, J::right_wrist);
  EXPECT_EQ(order.groups[3].ids, (V{2, 1}));  // §4.3: twist before direction position
  EXPECT_EQ(order.groups[3].standing, Standing::by_depth);
}

TEST(Policies, DistalFirstIsTheReverseDepthOrder) {
  EXPECT_EQ(ids_in_order(*make_policy("distal-first"), kPairs, Rooting()), (V{2, 1, 3, 5, 4}));
}

TEST(Policies, EqualDepthsGoByJointOrderInBothDirections) {
  const std::vector pairs{pair(1, J::right_wrist, J::right_shoulder),
                          pair(2, J::left_wrist, J::left_shoulder)};
  EXPECT_EQ(ids_in_order(*make_policy("proximal-first"), pairs, Rooting()), (V{2, 1}));
  EXPECT_EQ(ids_in_order(*make_policy("distal-first"), pairs, Rooting()), (V{2, 1}));
}

TEST(Policies, RerootingAtTheLeftAnkleChangesTheDepthOrder) {
  const std::vector pairs{pair(1, J::right_knee, J::right_hip),
                          pair(2, J::center_shoulder, J::center_hip),
                          pair(3, J::left_end_of_foot, J::left_ankle)};
  const auto proximal = make_policy("proximal-first");
  EXPECT_EQ(ids_in_order(*proximal, pairs, Rooting()), (V{1, 2, 3}));               // 2, 3, 4
  EXPECT_EQ(ids_in_order(*proximal, pairs, Rooting(J::left_ankle)), (V{3, 1, 2}));  // 1, 5, 6
  EXPECT_EQ(ids_in_order(*make_policy("distal-first"), pairs, Rooting(J::left_ankle)),
            (V{2, 1, 3}));
}

TEST(Policies, ThePoliciesDisagreeOnTheSameCycle) {
  // The paper: the knee and the spine are isolated maximal (the knee nearer the root first);
  // inside the spine's tree case 2 puts the elbow (3) before the wrist from the shoulder (1),
  // case 5 the elbow before the wrist from the elbow (2), case 3 puts 1 before 2. Distal-first
  // runs the wrist first. The point of having alternatives.
  const auto paper = ids_in_order(*make_policy("paper"), kPairs, Rooting());
  const auto distal = ids_in_order(*make_policy("distal-first"), kPairs, Rooting());
  EXPECT_EQ(paper, (V{4, 5, 3, 1, 2}));
  EXPECT_NE(paper, distal);
}

TEST(Policies, ValidateNamesEveryProblem) {
  EXPECT_TRUE(validate(kPairs).empty());
  const std::vector bad{pair(1, J::right_wrist, J::right_shoulder),
                        pair(1, J::center_of_gravity, J::center_hip), pair(2, J::neck, J::neck),
                        pair(3, J::head, J::neck, {}, 8)};
  const auto problems = validate(bad);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_EQ(problems[0], "pair 1: id used twice");
  EXPECT_NE(problems[1].find("center_of_gravity"), std::string::npos);
  EXPECT_NE(problems[2].find("augmented scope joint"), std::string::npos);
  EXPECT_NE(problems[3].find("1..7"), std::string::npos);
}

}  // namespace
}  // namespace labansim::monitor
