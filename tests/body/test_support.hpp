#pragma once
// Shared checks for the body tests.
#include <gtest/gtest.h>

#include <random>

#include "body/data_base.hpp"

namespace labansim::body::testing {

/// Every segment's length, measured between its joints' room positions, equals its distance.
inline void expect_lengths_kept(const BodyDataBase& db, double relative = 1e-9) {
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const Segment& s = db.segment(segment_at(i));
    const double d = glm::length(db.position(s.distal) - db.position(s.proximal));
    ASSERT_NEAR(d, s.distance, relative * s.distance) << name(s.name);
  }
}

/// Every segment's relation to its reference is admissible by its stop function and twist
/// limits.
inline void expect_within_limits(const BodyDataBase& db, double tolerance = 1e-8) {
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    const Segment& seg = db.segment(s);
    const auto r = db.relation_of(db.pose(), s);
    ASSERT_TRUE(seg.stop(r.direction, tolerance)) << name(s) << " outside its stop function";
    if (seg.stop.kind == StopKind::free) continue;
    ASSERT_LE(r.twist, seg.twist.positive_limit + tolerance) << name(s);
    ASSERT_GE(r.twist, seg.twist.negative_limit - tolerance) << name(s);
  }
}

/// A direction drawn uniformly on the unit sphere.
inline Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  for (;;) {
    const Vec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-6) return glm::normalize(v);
  }
}

}  // namespace labansim::body::testing
