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
