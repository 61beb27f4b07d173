#include "body/collision.hpp"

#include <gtest/gtest.h>

#include <random>

#include "body/primitives.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

TEST(Collision, AdjacencyIncludesTheRigidLinks) {
  EXPECT_TRUE(adjacent(SegmentName::left_upper_arm, SegmentName::left_forearm));
  EXPECT_TRUE(adjacent(SegmentName::pelvis, SegmentName::left_thigh));       // via the pelvic link
  EXPECT_TRUE(adjacent(SegmentName::thorax, SegmentName::left_collarbone));  // via the sternal link
  EXPECT_FALSE(adjacent(SegmentName::left_hand, SegmentName::left_thigh));
  EXPECT_FALSE(adjacent(SegmentName::left_forearm, SegmentName::thorax));
}

TEST(Collision, HandIntoTheThighIsReportedWithFeatures) {
  auto db = BodyDataBase::standard();
  // Swing the left arm in toward the body's midline (adduction) until the hand meets the thigh.
  const auto r = rotate(db, JointName::left_end_of_hand, Vec3(1, 0, 0), -10 * kDegree,
                        JointName::left_shoulder);
  ASSERT_TRUE(r.completed);
  const auto c = find_collisions(db);
  ASSERT_FALSE(c.empty());
  bool hand_thigh = false;
  for (const auto& x : c) {
    if (x.a == SegmentName::left_hand && x.b == SegmentName::left_thigh) {
      hand_thigh = true;
      EXPECT_GT(x.depth, 0);
      EXPECT_EQ(x.feature_b, "outer_thigh");
    }
  }
  EXPECT_TRUE(hand_thigh);
}

TEST(Collision, EnclosureContainsTheSurface) {
  const auto db = BodyDataBase::standard();
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const Segment& s = db.segment(segment_at(i));
    for (const Sphere& sp : s.surface) {
      EXPECT_LE(glm::length(sp.origin - s.enclosure.origin) + sp.radius, s.enclosure.radius + 1e-9)
          << name(s.name);
    }
  }
}

// The feature of a sphere whose direction (room axes) is nearest to `toward`: the first of the
// best.
std::string nearest_feature(const BodyDataBase& db, SegmentName s, std::size_t sphere,
                            const Vec3& toward) {
  std::string best;
  double best_dot = -2;
  for (const Feature& f : db.segment(s).surface[sphere].features) {
    const double d = glm::dot(db.cross(s) * f.direction, toward);
    if (d > best_dot) {
      best_dot = d;
      best = f.name;
    }
  }
  return best;
}

// The definition, pair by pair: every non-adjacent pair whose enclosures overlap, every pair
// of their surface spheres, the centres computed for each pair afresh (point_on, not what the
// data base keeps for the pose), the features named at every deeper pair.
std::vector<Collision> brute_force(const BodyDataBase& db, double tolerance = 1e-6) {
  std::vector<Collision> out;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    for (int k = i + 1; k < kBodySegmentCount; ++k) {
      const SegmentName a = segment_at(i), b = segment_at(k);
      const Segment &sa = db.segment(a), &sb = db.segment(b);
      if (sa.surface.empty() || sb.surface.empty() || adjacent(a, b)) continue;
      const Vec3 ea = db.point_on(a, sa.enclosure.origin), eb = db.point_on(b, sb.enclosure.origin);
      if (glm::length(ea - eb) >= sa.enclosure.radius + sb.enclosure.radius) continue;
      Collision deepest;
      for (std::size_t p = 0; p < sa.surface.size(); ++p) {
        for (std::size_t q = 0; q < sb.surface.size(); ++q) {
          const Vec3 ca = db.sphere_centre(a, p), cb = db.sphere_centre(b, q);
          const double depth = sa.surface[p].radius + sb.surface[q].radius - glm::length(ca - cb);
          if (depth > tolerance && depth > deepest.depth) {
            deepest.a = a;
            deepest.b = b;
            deepest.sphere_a = p;
            deepest.sphere_b = q;
            deepest.depth = depth;
            deepest.feature_a = nearest_feature(db, a, p, cb - ca);
            deepest.feature_b = nearest_feature(db, b, q, ca - cb);
          }
        }
      }
      if (deepest.depth > 0) out.push_back(deepest);
    }
  }
  return out;
}

// find_collisions as brute_force finds them: the same pairs, spheres, features and depths
// (the same arithmetic: the same bits).
void expect_same_as_pair_by_pair(const std::vector<Collision>& fast, const BodyDataBase& db,
                                 int step) {
  const auto slow = brute_force(db);
  ASSERT_EQ(fast.size(), slow.size()) << "step " << step;
  for (std::size_t c = 0; c < fast.size(); ++c) {
    EXPECT_EQ(fast[c].a, slow[c].a);
    EXPECT_EQ(fast[c].b, slow[c].b);
    EXPECT_EQ(fast[c].sphere_a, slow[c].sphere_a);
    EXPECT_EQ(fast[c].sphere_b, slow[c].sphere_b);
    EXPECT_EQ(fast[c].depth, slow[c].depth);
    EXPECT_EQ(fast[c].feature_a, slow[c].feature_a);
    EXPECT_EQ(fast[c].feature_b, slow[c].feature_b);
  }
}
TEST(Collision, SameAsPairByPairOnRandomPoses) {
  auto db = BodyDataBase::standard();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  int with_collisions = 0;
  for (int step = 0; step < 400; ++step) {
    // Large random rotations of whole limbs and the trunk from their roots: limbs cross the
    // body and each other.
    const JointName j = joint_at(std::uniform_int_distribution<int>(1, kBodyJointCount - 1)(rng));
    const auto up = db.rooting().parent(j);
    if (!up) continue;
    rotate(db, j, testing::random_unit(rng), (u(rng) - 0.5) * 2 * kPi, *up);
    const auto fast = find_collisions(db);
    expect_same_as_pair_by_pair(fast, db, step);
    if (!fast.empty()) ++with_collisions;
  }
  EXPECT_GT(with_collisions, 50);  // the comparison saw many collisions
}

// The same with twists, moves and reroots between the frames, and a collision query after
// each change (what the data base keeps for a pose must follow every change).
TEST(Collision, SameAsPairByPairAfterTwistsMovesAndReroots) {
  auto db = BodyDataBase::standard();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int with_collisions = 0, with_features = 0;
  for (int step = 0; step < 400; ++step) {
    const JointName j = joint_at(std::uniform_int_distribution<int>(1, kBodyJointCount - 1)(rng));
    const auto up = db.rooting().parent(j);
    if (!up) continue;
    switch (step % 4) {
      case 0:
        rotate(db, j, testing::random_unit(rng), (u(rng) - 0.5) * 2 * kPi, *up);
        break;
      case 1:
        twist(db, j, (u(rng) - 0.5) * kPi, *up);
        break;
      case 2:
        move(db, j, db.position(j) + testing::random_unit(rng) * 0.3 * u(rng), *up);
        break;
      default:
        db.reroot(j);
    }
    const auto fast = find_collisions(db);
    expect_same_as_pair_by_pair(fast, db, step);
    for (const auto& c : fast) {
      if (!c.feature_a.empty() || !c.feature_b.empty()) ++with_features;
    }
    if (!fast.empty()) ++with_collisions;
  }
  EXPECT_GT(with_collisions, 50);
  EXPECT_GT(with_features, 10);  // features were compared, not only empty names
}

// What find_collisions keeps between calls (the pairs of segments whose centres kept their
// bits, collision.cpp) gives what the definition computes: after single limbs move (the other
// pairs come from the memo), after no change at all, after a copy goes its own way and after
// the data base is assigned an earlier copy (its own memo and generations come with it).
TEST(Collision, MemoIsThePairByPairDefinition) {
  auto db = BodyDataBase::standard();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  BodyDataBase saved = db;
  int with_collisions = 0, unchanged = 0;
  for (int step = 0; step < 400; ++step) {
    const JointName j = joint_at(std::uniform_int_distribution<int>(1, kBodyJointCount - 1)(rng));
    const auto up = db.rooting().parent(j);
    if (!up) continue;
    std::array<std::uint32_t, kBodySegmentCount> before{};
    for (std::size_t i = 0; i < before.size(); ++i) before[i] = db.placed_generation(i);
    const int kind = step % 6;
    if (kind == 0 || kind == 1) {
      rotate(db, j, testing::random_unit(rng), (u(rng) - 0.5) * 2 * kPi, *up);
    } else if (kind == 2) {
      twist(db, j, (u(rng) - 0.5) * kPi, *up);
    } else if (kind == 3) {
      // Nothing changes: every pair comes from the memo, and no centre got other bits.
      db.begin_cycle();
      db.begin_step();
    } else if (kind == 4) {
      saved = db;
      rotate(saved, j, testing::random_unit(rng), 1.0, *up);
      expect_same_as_pair_by_pair(find_collisions(saved), saved, step);
    } else if (step % 12 == 5) {
      db = saved;
    } else {
      db.reroot(j);
    }
    const auto fast = find_collisions(db);
    expect_same_as_pair_by_pair(fast, db, step);
    if (kind == 3) {
      for (std::size_t i = 0; i < before.size(); ++i)
        EXPECT_EQ(db.placed_generation(i), before[i]) << "step " << step;
      ++unchanged;
    }
    if (!fast.empty()) ++with_collisions;
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(with_collisions, 50);
  EXPECT_GT(unchanged, 50);
  // A limb's rotation gives other bits to its own segments only.
  auto still = BodyDataBase::standard();
  find_collisions(still);
  const std::uint32_t leg =
      still.placed_generation(static_cast<std::size_t>(index(SegmentName::right_shank)));
  const std::uint32_t hand =
      still.placed_generation(static_cast<std::size_t>(index(SegmentName::left_hand)));
  ASSERT_TRUE(
      rotate(still, JointName::left_wrist, Vec3(0, 1, 0), -1.0, JointName::left_elbow).completed);
  find_collisions(still);
  EXPECT_EQ(still.placed_generation(static_cast<std::size_t>(index(SegmentName::right_shank))),
            leg);
  EXPECT_NE(still.placed_generation(static_cast<std::size_t>(index(SegmentName::left_hand))), hand);
  // Another tolerance is computed afresh.
  EXPECT_EQ(find_collisions(still, 1e-3).size(), brute_force(still, 1e-3).size());
}

}  // namespace
}  // namespace labansim::body
