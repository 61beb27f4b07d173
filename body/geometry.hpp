#pragma once
// Small vector and rotation helpers over GLM's double-precision types. Room coordinates are
// metres, Z up, X forward, Y left (§3). Rotations are orthonormal 3x3 matrices whose columns
// are a cross of axes' X, Y and Z in the enclosing system.
#include <glm/glm.hpp>

namespace labansim::body {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180.0;

/// The rotation by `angle` radians about the unit `axis` (right-hand rule).
Mat3 rotation_about(const Vec3& axis, double angle);
/// minimal_rotation for nearly opposite vectors (from . to <= -0.9), by axis and angle.
Mat3 minimal_rotation_opposite(const Vec3& from, const Vec3& to, const Vec3& fallback_axis);
/// The minimal rotation taking unit vector `from` to unit vector `to`. For opposite vectors
/// the axis is `fallback_axis` made perpendicular to `from`.
inline Mat3 minimal_rotation(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) {
  const double d = glm::dot(from, to);
  if (!(d > -0.9)) return minimal_rotation_opposite(from, to, fallback_axis);
  // Rodrigues without trigonometry: R = I + [c]x + [c]x^2 / (1 + d), c = from x to.
  const Vec3 c = glm::cross(from, to);
  const double k = 1.0 / (1.0 + d);
  Mat3 m;
  m[0] = Vec3(d + k * c.x * c.x, k * c.x * c.y + c.z, k * c.x * c.z - c.y);
  m[1] = Vec3(k * c.x * c.y - c.z, d + k * c.y * c.y, k * c.y * c.z + c.x);
  m[2] = Vec3(k * c.x * c.z + c.y, k * c.y * c.z - c.x, d + k * c.z * c.z);
  return m;
}
/// Angle in [0, pi] between two non-zero vectors.
double angle_between(const Vec3& a, const Vec3& b);
/// Re-orthonormalises a nearly orthonormal rotation (Gram-Schmidt on Z, then X).
Mat3 orthonormalized(const Mat3& m);
/// The same for a rotation orthonormal to rounding (a product of such rotations): each
/// normalisation is one Newton step of 1/sqrt from 1, equal to the square root's to rounding
/// when a squared length is within 1e-8 of 1; otherwise orthonormalized().
Mat3 orthonormalized_near(const Mat3& m);
/// The rotation's axis-angle: returns the angle in [0, pi] and writes the unit axis.
double axis_angle(const Mat3& r, Vec3& axis);
/// Interpolates from the identity to `r` by `t` in [0, 1] along the shortest arc.
Mat3 partial_rotation(const Mat3& r, double t);
/// A unit vector perpendicular to unit `v`, chosen deterministically.
Vec3 any_perpendicular(const Vec3& v);

}  // namespace labansim::body
