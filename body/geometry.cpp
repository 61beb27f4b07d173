#include "body/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::body {

Mat3 rotation_about(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  // GLM matrices are column-major: m[col][row].
  Mat3 m;
  m[0] = Vec3(t * x * x + c, t * x * y + s * z, t * x * z - s * y);
  m[1] = Vec3(t * x * y - s * z, t * y * y + c, t * y * z + s * x);
  m[2] = Vec3(t * x * z + s * y, t * y * z - s * x, t * z * z + c);
  return m;
}

Vec3 any_perpendicular(const Vec3& v) {
  const Vec3 a = std::abs(v.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  return glm::normalize(glm::cross(v, a));
}

Mat3 minimal_rotation_opposite(const Vec3& from, const Vec3& to, const Vec3& fallback_axis) {
  const Vec3 c = glm::cross(from, to);
  const double d = glm::dot(from, to);
  const double s = glm::length(c);
  if (s < 1e-12) {
    if (d > 0) return Mat3(1.0);
    Vec3 axis = fallback_axis - glm::dot(fallback_axis, from) * from;
    axis = glm::length(axis) < 1e-9 ? any_perpendicular(from) : glm::normalize(axis);
    return rotation_about(axis, kPi);
  }
  return rotation_about(c / s, std::atan2(s, d));
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

Mat3 orthonormalized(const Mat3& m) {
  const Vec3 z = glm::normalize(m[2]);
  Vec3 x = m[0] - glm::dot(m[0], z) * z;
  x = glm::normalize(x);
  return Mat3(x, glm::cross(z, x), z);
}

Mat3 orthonormalized_near(const Mat3& m) {
  // 1/sqrt(1 + e) = 1 - e/2 + 3e^2/8 - ...: below 4e-17 off for |e| <= 1e-8.
  constexpr double kNear = 1e-8;
  const double zz = glm::dot(m[2], m[2]);
  if (std::abs(zz - 1) > kNear) return orthonormalized(m);
  const Vec3 z = m[2] * (1.5 - 0.5 * zz);
  Vec3 x = m[0] - glm::dot(m[0], z) * z;
  const double xx = glm::dot(x, x);
  if (std::abs(xx - 1) > kNear) return orthonormalized(m);
  x *= 1.5 - 0.5 * xx;
  return Mat3(x, glm::cross(z, x), z);
}

double axis_angle(const Mat3& r, Vec3& axis) {
  const double trace = r[0][0] + r[1][1] + r[2][2];
  const double cos_angle = std::clamp((trace - 1.0) / 2.0, -1.0, 1.0);
  // Skew part: (R - R^T)/2 = sin(angle) [axis]x ; column-major m[col][row].
  const Vec3 v(r[1][2] - r[2][1], r[2][0] - r[0][2], r[0][1] - r[1][0]);
  const double sin2 = glm::length(v);
  if (sin2 > 1e-9) {
    axis = v / sin2;
    return std::atan2(sin2 / 2.0, cos_angle);
  }
  if (cos_angle > 0) {
    axis = Vec3(0, 0, 1);
    return 0.0;
  }
  // Angle pi: axis from the symmetric part R + I = 2 a a^T.
  const Mat3 s = r + Mat3(1.0);
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (glm::length(s[i]) > glm::length(s[best])) best = i;
  }
  axis = glm::normalize(s[best]);
  return kPi;
}

Mat3 partial_rotation(const Mat3& r, double t) {
  Vec3 axis;
  const double angle = axis_angle(r, axis);
  if (angle == 0.0) return Mat3(1.0);
  return rotation_about(axis, angle * t);
}

}  // namespace labansim::body
