// What the data base keeps for a pose (the sphere centres, the enclosure centres, the centre of
// gravity; data_base.hpp) is, after every kind of change, what the definitions compute afresh,
// bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "body/primitives.hpp"
#include "test_support.hpp"

namespace labansim::body {
namespace {

using J = JointName;
using testing::random_unit;

// Figure 3.7 written out: the proximal joint's position plus the segment's frame times the
// point twisted in proportion to its distance along the segment.
Vec3 placed(const BodyDataBase& db, SegmentName s, const Vec3& local) {
  const Segment& seg = db.segment(s);
  const double frac = seg.distance > 0 ? local.z / seg.distance : 1.0;
  const Mat3 twist = rotation_about(Vec3(0, 0, 1), seg.twist.current * (frac - 1.0));
  return db.position(anatomical_ends(s).proximal) + db.cross(s) * (twist * local);
}

// The centre of gravity from its definition: the mass-weighted mean of the centroids.
Vec3 weighted_centroids(const BodyDataBase& db) {
  Vec3 sum(0.0);
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const Segment& s = db.segment(segment_at(i));
    if (s.mass > 0) sum += s.mass * placed(db, s.name, s.centroid);
  }
  return sum / db.total_mass();
}

void expect_same_bits(const Vec3& a, const Vec3& b, const std::string& what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.z, b.z) << what;
}

// Reads every kept value (so that the next change finds them kept) and compares it.
void expect_fresh(const BodyDataBase& db, const std::string& after) {
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    const Segment& seg = db.segment(s);
    const auto centres = db.sphere_centres(s);
    ASSERT_EQ(centres.size(), seg.surface.size());
    for (std::size_t k = 0; k < centres.size(); ++k) {
      const std::string what = after + ": " + std::string(name(s)) + " sphere " + std::to_string(k);
      expect_same_bits(centres[k], placed(db, s, seg.surface[k].origin), what);
      expect_same_bits(centres[k], db.sphere_centre(s, k), what);
    }
    expect_same_bits(db.enclosure_centre(s), placed(db, s, seg.enclosure.origin),
                     after + ": " + std::string(name(s)) + " enclosure");
  }
  const Vec3 cg = weighted_centroids(db);
  expect_same_bits(db.center_of_gravity(), cg, after + ": center_of_gravity");
  expect_same_bits(db.position(J::center_of_gravity), cg, after + ": its location");
}

TEST(PoseCache, FreshAfterEveryKindOfChange) {
  auto db = BodyDataBase::standard();
  expect_fresh(db, "standard");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int step = 0; step < 600; ++step) {
    if (step % 7 == 0) db.begin_cycle();
    const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
    JointName j = joint_at(std::uniform_int_distribution<int>(0, kBodyJointCount - 1)(rng));
    const auto up = db.rooting().parent(j);
    const std::string after = "step " + std::to_string(step) + " kind " + std::to_string(kind);
    if (!up) continue;
    if (kind < 3) {
      move(db, j, db.position(j) + random_unit(rng) * 0.2 * u(rng), *up);
    } else if (kind < 5) {
      rotate(db, j, random_unit(rng), (u(rng) - 0.5) * kPi, *up);
    } else if (kind < 7) {
      twist(db, j, (u(rng) - 0.5) * kPi, *up);
    } else if (kind == 7) {
      // The whole body: ROTATE and MOVE of center_of_gravity.
      rotate(db, J::center_of_gravity, Vec3(0, 0, 1), (u(rng) - 0.5) * kPi, J::center_of_gravity);
      move(db, J::center_of_gravity, db.center_of_gravity() + random_unit(rng) * 0.05,
           J::center_of_gravity);
    } else if (kind == 8) {
      db.reroot(j);
    } else {
      db.set_stance(rotation_about(Vec3(0, 0, 1), u(rng) * kPi));
    }
    expect_fresh(db, after);
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(PoseCache, ACopyKeepsItsOwnPose) {
  auto db = BodyDataBase::standard();
  expect_fresh(db, "standard");
  const BodyDataBase copy = db;
  const Vec3 before = copy.sphere_centres(SegmentName::left_hand)[0];
  ASSERT_TRUE(rotate(db, J::left_end_of_hand, Vec3(0, 1, 0), kPi / 3, J::left_shoulder).completed);
  expect_fresh(db, "rotated");
  expect_fresh(copy, "copy");
  expect_same_bits(copy.sphere_centres(SegmentName::left_hand)[0], before, "copy's hand");
  // The rotated arm's hand moved (so the comparison above could have failed).
  EXPECT_GT(glm::length(db.sphere_centres(SegmentName::left_hand)[0] - before), 0.1);
}

TEST(PoseCache, TwistOfTheArmMovesItsSpheres) {
  auto db = BodyDataBase::standard();
  // Bend the elbow so that the forearm's spheres are off the upper arm's axis, then twist it.
  ASSERT_TRUE(rotate(db, J::left_wrist, Vec3(0, 1, 0), -kPi / 2, J::left_elbow).completed);
  const auto centres = db.sphere_centres(SegmentName::left_forearm);
  const std::vector<Vec3> before(centres.begin(), centres.end());
  const double twist_before = db.segment(SegmentName::left_upper_arm).twist.current;
  ASSERT_TRUE(twist(db, J::left_elbow, 0.5, J::left_shoulder).completed);
  EXPECT_NE(db.segment(SegmentName::left_upper_arm).twist.current, twist_before);
  expect_fresh(db, "twisted");
  const auto after = db.sphere_centres(SegmentName::left_forearm);
  EXPECT_GT(glm::length(after[0] - before[0]), 1e-3);
}

}  // namespace
}  // namespace labansim::body
