#include "frontends/directions.hpp"

#include <array>
#include <cmath>

#include "frontends/numbers.hpp"

namespace labansim::frontends {
namespace {

using messages::Horizontal;
using messages::Level;
using messages::Sagittal;

constexpr double kDegree = body::kPi / 180;

/// The eight horizontal triples by azimuth (0 forward, 45 left forward, ... counterclockwise).
messages::CoordinateTriple horizontal(int eighth, Level level) {
  static constexpr std::array<std::pair<Horizontal, Sagittal>, 8> kAround = {{
      {Horizontal::place, Sagittal::forward},
      {Horizontal::left, Sagittal::forward},
      {Horizontal::left, Sagittal::place},
      {Horizontal::left, Sagittal::backward},
      {Horizontal::place, Sagittal::backward},
      {Horizontal::right, Sagittal::backward},
      {Horizontal::right, Sagittal::place},
      {Horizontal::right, Sagittal::forward},
  }};
  const auto& [h, s] = kAround[static_cast<std::size_t>(((eighth % 8) + 8) % 8)];
  return messages::CoordinateTriple{h, level, s};
}

}  // namespace

messages::DirectionDescription direction_of(const body::Vec3& v) {
  const double length = glm::length(v);
  const body::Vec3 u = length > 0 ? v / length : body::Vec3(0, 0, 1);
  const double elevation = std::asin(std::clamp(u.z, -1.0, 1.0)) / kDegree;
  const double azimuth = std::atan2(u.y, u.x) / kDegree;
  // Both to 1/1000 degree: what the score writes.
  const double el = std::round(elevation * 1000) / 1000;
  double az = std::round(azimuth * 1000) / 1000;
  if (el >= 90) return messages::CoordinateTriple{Horizontal::place, Level::high, Sagittal::place};
  if (el <= -90) return messages::CoordinateTriple{Horizontal::place, Level::low, Sagittal::place};
  if (std::hypot(u.x, u.y) < 1e-9) az = 0;
  const int eighth = static_cast<int>(std::lround(az / 45));
  const double rest = az - 45.0 * eighth;
  const bool on_level = el == 0 || el == 45 || el == -45;
  if (rest == 0 && on_level) {
    return horizontal(eighth, el > 0 ? Level::high : el < 0 ? Level::low : Level::middle);
  }
  messages::ModifiedCoordinateTriple m;
  m.head = horizontal(eighth, Level::middle);
  if (rest != 0) {
    m.tail.push_back(messages::AngularModifier{
        nearest_rational(std::abs(rest) / 45, kQuarterDenominator / 2),
        horizontal(rest > 0 ? eighth + 1 : eighth - 1, Level::middle)});
  }
  if (el != 0) {
    m.tail.push_back(messages::AngularModifier{
        nearest_rational(std::abs(el) / 90, kQuarterDenominator),
        messages::CoordinateTriple{Horizontal::place, el > 0 ? Level::high : Level::low,
                                   Sagittal::place}});
  }
  return m;
}

}  // namespace labansim::frontends
