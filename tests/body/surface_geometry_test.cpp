// The surface geometry the joint processors and the monitor share (body/surface_geometry.hpp):
// a sphere's point toward a point, §2.2.1's place along a body path and its direction from
// bone to skin.
#include "body/surface_geometry.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace labansim::body {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tolerance) {
  EXPECT_LE(glm::length(a - b), tolerance) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                           << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(SpherePointToward, IsTheCentrePushedOutByTheRadiusTowardThePoint) {
  Sphere s;
  s.origin = Vec3(0, 0, 0.1);
  s.radius = 0.02;
  const Vec3 origin(1, 2, 3);
  const Mat3 cross = rotation_about(Vec3(0, 0, 1), kPi / 2);  // X -> Y
  // The centre in the room: origin + cross * (0, 0, 0.1) = (1, 2, 3.1).
  expect_near(sphere_point_toward(s, origin, cross, Vec3(1, 5, 3.1)), Vec3(1, 2.02, 3.1), 1e-15);
  expect_near(sphere_point_toward(s, origin, cross, Vec3(1, 2, 2)), Vec3(1, 2, 3.08), 1e-15);
  // At the centre: the centre itself.
  expect_near(sphere_point_toward(s, origin, cross, Vec3(1, 2, 3.1)), Vec3(1, 2, 3.1), 0.0);
}

TEST(PlaceAlong, FindsTheSegmentAndTheFractionOfItAtAnArcLength) {
  const std::vector<double> lengths{0.3, 0.25, 0.2};  // 0.75 in all
  PlaceAlong p = place_along(lengths, 0.0);
  EXPECT_EQ(p.k, 0u);
  EXPECT_EQ(p.t, 0.0);
  p = place_along(lengths, 0.2);  // 0.15 m: half the first
  EXPECT_EQ(p.k, 0u);
  EXPECT_NEAR(p.t, 0.5, 1e-12);
  p = place_along(lengths, 0.6);  // 0.45 m: 0.15 into the second
  EXPECT_EQ(p.k, 1u);
  EXPECT_NEAR(p.t, 0.6, 1e-12);
  p = place_along(lengths, 1.0);  // the end of the last
  EXPECT_EQ(p.k, 2u);
  EXPECT_NEAR(p.t, 1.0, 1e-12);
  p = place_along(lengths, 1.5);  // beyond: the last, at its end
  EXPECT_EQ(p.k, 2u);
  EXPECT_EQ(p.t, 1.0);
  const std::vector<double> nil{0.0};
  EXPECT_EQ(place_along(nil, 0.5).t, 0.0);
}

TEST(SurfaceNormal, TurnsTheSegmentsFrontAboutThePartsAxisMirroredOnTheRight) {
  const Vec3 axis(0, 0, -1);      // a part hanging down
  const Mat3 cross(1.0);          // its segment's cross as the room's
  const Vec3 forward(1, 0, 0.5);  // not perpendicular to the axis: made so
  expect_near(surface_normal(axis, cross, forward, 0.0, false), Vec3(1, 0, 0), 1e-15);
  // A quarter turn about -Z: X goes to -Y on the left, +Y on the right (medial on both).
  expect_near(surface_normal(axis, cross, forward, 0.25, false), Vec3(0, -1, 0), 1e-15);
  expect_near(surface_normal(axis, cross, forward, 0.25, true), Vec3(0, 1, 0), 1e-15);
  expect_near(surface_normal(axis, cross, forward, 0.5, false), Vec3(-1, 0, 0), 1e-15);
  // A front along the axis: any perpendicular, still unit and perpendicular.
  const Vec3 n = surface_normal(axis, cross, Vec3(0, 0, 1), 0.1, false);
  EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(n, axis), 0.0, 1e-15);
}

}  // namespace
}  // namespace labansim::body
