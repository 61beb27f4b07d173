#include "actors/interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::actors {

body::Vec3 nvri(const body::Vec3& current, const body::Vec3& destination, double amount,
                const std::optional<body::Vec3>& fallback_axis) {
  const double lc = glm::length(current), ld = glm::length(destination);
  const double length = lc + amount * (ld - lc);
  if (lc < 1e-12 && ld < 1e-12) return body::Vec3(0.0);
  if (lc < 1e-12) return destination / ld * length;
  if (ld < 1e-12) return current / lc * length;
  const body::Vec3 u = current / lc, v = destination / ld;
  const body::Vec3 c = glm::cross(u, v);
  const double angle = body::angle_between(u, v);
  body::Vec3 axis;
  if (glm::length(c) > 1e-9) {
    axis = glm::normalize(c);  // the positive rotation from current to destination
  } else if (glm::dot(u, v) > 0) {
    return u * length;  // same direction: only the length changes
  } else {
    const body::Vec3 f = fallback_axis ? *fallback_axis : body::any_perpendicular(u);
    const body::Vec3 p = f - glm::dot(f, u) * u;
    axis = glm::length(p) > 1e-9 ? glm::normalize(p) : body::any_perpendicular(u);
  }
  return body::rotation_about(axis, amount * angle) * u * length;
}

body::Vec3 nvli(const body::Vec3& current, const body::Vec3& destination, double amount) {
  return current + amount * (destination - current);
}

body::Vec3 npri(const body::Vec3& current, const body::Vec3& axis, double total, double amount) {
  return body::rotation_about(glm::normalize(axis), amount * total) * current;
}

std::vector<body::Vec3> catmull_rom(const std::vector<body::Vec3>& points, int per_span) {
  if (points.size() < 3 || per_span < 2) return points;
  std::vector<body::Vec3> out;
  out.reserve((points.size() - 1) * static_cast<std::size_t>(per_span) + 1);
  const std::size_t n = points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const body::Vec3& p0 = points[i == 0 ? 0 : i - 1];
    const body::Vec3& p1 = points[i];
    const body::Vec3& p2 = points[i + 1];
    const body::Vec3& p3 = points[i + 2 < n ? i + 2 : n - 1];
    for (int k = 0; k < per_span; ++k) {
      const double t = static_cast<double>(k) / per_span, t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 * ((2.0 * p1) + (p2 - p0) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                           (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3));
    }
  }
  out.push_back(points.back());
  return out;
}

double ease(Easing f, double x) {
  x = std::clamp(x, 0.0, 1.0);
  switch (f) {
    case Easing::identity:
      return x;
    case Easing::smoothstep:
      return x * x * (3 - 2 * x);
    case Easing::smootherstep:
      return x * x * x * (x * (6 * x - 15) + 10);
  }
  return x;
}

double step_fraction(const messages::Rational& elapsed, const messages::Rational& interval,
                     const messages::Rational& duration, Easing f) {
  const messages::Rational remaining = duration - elapsed;
  // §4.2: "if duration remaining < simulation interval then move all the way".
  if (remaining <= interval || duration <= messages::Rational{0}) return 1.0;
  // The quotients' doubles without the quotients (messages/rational.hpp: the same bits).
  if (f == Easing::identity) return messages::quotient_to_double(interval, remaining);
  const double s0 = messages::quotient_to_double(elapsed, duration);
  const double s1 = messages::quotient_to_double(elapsed + interval, duration);
  const double f0 = ease(f, s0), f1 = ease(f, s1);
  return f0 >= 1.0 ? 1.0 : (f1 - f0) / (1.0 - f0);
}

}  // namespace labansim::actors
