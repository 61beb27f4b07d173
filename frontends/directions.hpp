#pragma once
// Directions as the score language writes them (sphere convention: docs/language.md rule 11):
// the coordinate triple when a direction is one of the 26, otherwise a modified triple of a
// horizontal triple turned by angular modifiers to 1/1000 degree.
#include "body/geometry.hpp"
#include "messages/direction_description.hpp"

namespace labansim::frontends {

/// The direction description of unit vector `v` in a cross of axes (X forward, Y left, Z up),
/// read with the sphere convention: within 1/2000 degree of `v`.
messages::DirectionDescription direction_of(const body::Vec3& v);

/// A coordinate triple.
inline messages::CoordinateTriple triple(messages::Horizontal h, messages::Level l,
                                         messages::Sagittal s) {
  return messages::CoordinateTriple{h, l, s};
}

}  // namespace labansim::frontends
