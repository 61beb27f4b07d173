// Any random sequence of primitives keeps every segment length and every limit; MOVE reaches
// every reachable target.
#include <gtest/gtest.h>

#include <random>

#include "body/primitives.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using testing::random_unit;

JointName random_joint(std::mt19937_64& rng) {
  return joint_at(std::uniform_int_distribution<int>(0, kBodyJointCount - 1)(rng));
}

// An ancestor 1..max_up segments toward the root, or nullopt for the root.
std::optional<JointName> ancestor(const Rooting& r, JointName j, int up) {
  std::optional<JointName> a = j;
  for (int k = 0; k < up && a; ++k) a = r.parent(*a);
  return a;
}

TEST(RandomPrimitives, TenThousandKeepLengthsAndLimits) {
  auto db = BodyDataBase::standard();
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  int refused = 0, limited = 0;
  for (int step = 0; step < 10000; ++step) {
    db.begin_cycle();
    const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
    JointName j = random_joint(rng);
    while (j == db.rooting().root()) j = random_joint(rng);
    const int depth = db.rooting().depth(j);
    const int up = std::uniform_int_distribution<int>(1, std::min(3, depth))(rng);
    const JointName fixed = *ancestor(db.rooting(), j, up);
    PrimitiveResult r;
    if (kind < 4) {
      double reach = 0;
      for (auto a = std::optional<JointName>(j); a && *a != fixed; a = db.rooting().parent(*a)) {
        reach += db.segment(*db.rooting().proximal_segment(*a)).distance;
      }
      r = move(db, j, db.position(fixed) + random_unit(rng) * reach * 1.1 * u(rng), fixed);
    } else if (kind < 6) {
      r = rotate(db, j, random_unit(rng), (u(rng) - 0.5) * kPi, fixed);
    } else if (kind < 8) {
      r = twist(db, j, (u(rng) - 0.5) * kPi, fixed);
    } else if (kind < 9) {
      const auto& distal = db.rooting().distal_segments(j);
      if (distal.empty()) continue;
      const SegmentName s =
          distal[std::uniform_int_distribution<std::size_t>(0, distal.size() - 1)(rng)];
      r = bend(db, j, db.rooting().distal_of(s), u(rng));
    } else {
      db.reroot(random_joint(rng) == J::head ? J::center_hip : random_joint(rng));
      continue;
    }
    refused += r.refused.has_value();
    limited += !r.completed && !r.refused;
    ASSERT_NO_FATAL_FAILURE(testing::expect_lengths_kept(db)) << "step " << step;
    ASSERT_NO_FATAL_FAILURE(testing::expect_within_limits(db)) << "step " << step;
  }
  // The sequence exercised limits, not only free movement.
  EXPECT_GT(limited, 100);
  EXPECT_LT(refused, 2000);
}

// A random admissible arm or leg configuration, made with BEND and TWIST.
void randomise_limb(BodyDataBase& db, std::mt19937_64& rng, const std::vector<JointName>& chain) {
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const SegmentName s = *segment_between(chain[i], chain[i + 1]);
    const StopFunction& stop = db.segment(s).stop;
    const Vec3 dir =
        glm::normalize(std::cos(u(rng) * 2 * kPi) * stop.x + std::sin(u(rng) * 2 * kPi) * stop.y);
    bend(db, chain[i], chain[i + 1], u(rng) * 0.8, dir);
    twist(db, chain[i + 1], (u(rng) - 0.5) * 0.8, chain[i]);
  }
}

void expect_reaches(const std::vector<JointName>& chain, int cases, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int reached = 0;
  for (int c = 0; c < cases; ++c) {
    auto model = BodyDataBase::standard();
    model.set_forbidden(J::left_ankle, {});
    model.set_forbidden(J::left_end_of_foot, {});
    auto db = model;
    randomise_limb(model, rng, chain);
    randomise_limb(db, rng, chain);  // start from another configuration
    const Vec3 target = model.position(chain.back());
    const auto r = move(db, chain.back(), target, chain.front());
    EXPECT_LE(glm::length(db.position(chain.back()) - target), 1e-6)
        << "case " << c << " residual " << r.residual;
    reached += r.completed;
    ASSERT_NO_FATAL_FAILURE(testing::expect_within_limits(db));
  }
  EXPECT_EQ(reached, cases);
}

TEST(RandomPrimitives, MoveReachesReachableTargetsOneSegment) {
  expect_reaches({J::left_elbow, J::left_wrist}, 200, 1);
  expect_reaches({J::left_ankle, J::left_end_of_foot}, 200, 2);
}

TEST(RandomPrimitives, MoveReachesReachableTargetsTwoSegments) {
  expect_reaches({J::left_shoulder, J::left_elbow, J::left_wrist}, 300, 3);
  expect_reaches({J::left_hip, J::left_knee, J::left_ankle}, 300, 4);
  expect_reaches({J::left_elbow, J::left_wrist, J::left_end_of_hand}, 200, 5);
}

TEST(RandomPrimitives, MoveReachesReachableTargetsThreeSegments) {
  expect_reaches({J::left_clavicle, J::left_shoulder, J::left_elbow, J::left_wrist}, 200, 6);
  expect_reaches({J::left_hip, J::left_knee, J::left_ankle, J::left_end_of_foot}, 200, 7);
}

}  // namespace
}  // namespace labansim::body
