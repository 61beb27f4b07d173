// move_fixed_end walks the tree without vectors: it must name the joint that the path of
// body_path names (three segments back from the moved joint), for every pair and rooting.
#include <gtest/gtest.h>

#include "actors/body_geometry.hpp"
#include "actors/execution.hpp"

namespace labansim::actors {
namespace {

using body::JointName;

JointName by_path(const body::Rooting& r, JointName fixed_end, JointName joint) {
  const auto path = body_path(r, fixed_end, joint);
  return path.size() <= 4 ? fixed_end : path[path.size() - 4];
}

TEST(MoveFixedEnd, SameAsThePathForEveryPairAndRoot) {
  int beyond_three = 0;
  for (int root = 0; root < body::kBodyJointCount; ++root) {
    const body::Rooting r(body::joint_at(root));
    for (int f = 0; f < body::kBodyJointCount; ++f) {
      for (int j = 0; j < body::kBodyJointCount; ++j) {
        const JointName fixed = body::joint_at(f), joint = body::joint_at(j);
        const JointName expected = by_path(r, fixed, joint);
        EXPECT_EQ(move_fixed_end(r, fixed, joint), expected)
            << body::name(fixed) << " -> " << body::name(joint) << " rooted at "
            << body::name(r.root());
        if (expected != fixed) ++beyond_three;
      }
    }
  }
  EXPECT_GT(beyond_three, 1000);  // most pairs are more than three segments apart
}

}  // namespace
}  // namespace labansim::actors
