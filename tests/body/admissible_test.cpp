// detail::admissible (the descent's and the bisections' test, deciding at the first limit) is
// what its definition, violations(db, c).empty(), decides: on random candidates of every size
// under several rootings, with and without forbidden directions, the root moved or not.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "body/candidate.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

TEST(Admissible, IsViolationsEmpty) {
  auto db = BodyDataBase::standard();
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0, 1);
  int yes = 0, no = 0, forbidden_only = 0;
  for (int step = 0; step < 4000; ++step) {
    if (step % 500 == 0)
      db.reroot(joint_at(std::uniform_int_distribution<int>(0, kBodyJointCount - 1)(rng)));
    if (step % 700 == 350) db.set_forbidden(JointName::left_wrist, {Vec3(0, 0, 1)});
    const JointName j = joint_at(std::uniform_int_distribution<int>(0, kBodyJointCount - 1)(rng));
    if (!db.rooting().parent(j)) continue;
    detail::Candidate c(db);
    // Small turns (near the limits) and large ones, of one or two parts of the body.
    const double angle = (u(rng) - 0.5) * (step % 2 == 0 ? 0.2 : 3.0);
    detail::rotate_beyond(db, c, j, rotation_about(testing::random_unit(rng), angle), 1);
    if (step % 3 == 0) {
      const JointName k = joint_at(std::uniform_int_distribution<int>(0, kBodyJointCount - 1)(rng));
      if (db.rooting().parent(k))
        detail::rotate_beyond(db, c, k, rotation_about(testing::random_unit(rng), angle), 2);
    }
    if (step % 7 == 0) c.pose.root_position.z -= 1e-3 * u(rng);
    const auto hits = detail::violations(db, c);
    ASSERT_EQ(detail::admissible(db, c), hits.empty()) << "step " << step;
    (hits.empty() ? yes : no) += 1;
    if (!hits.empty() && std::all_of(hits.begin(), hits.end(), [](const LimitHit& h) {
          return h.kind == LimitKind::forbidden;
        }))
      ++forbidden_only;
    // Sometimes go on from an admissible candidate, so that the body leaves the standard pose.
    if (hits.empty() && step % 4 == 1) detail::commit(db, c);
  }
  EXPECT_GT(yes, 400);
  EXPECT_GT(no, 400);
  EXPECT_GT(forbidden_only, 20);  // the forbidden directions alone decided some
}

}  // namespace
}  // namespace labansim::body
