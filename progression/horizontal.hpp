#pragma once
// The floor plane's small geometry, shared by the progression processor's sources (included
// by .cpp files only).
#include <cmath>

#include "body/geometry.hpp"

namespace labansim::progression {

/// `v` projected on the floor (z = 0).
inline body::Vec3 flat(const body::Vec3& v) { return {v.x, v.y, 0.0}; }

/// The unit horizontal direction of `v`; `fallback` when `v` is vertical (within 1e-12).
inline body::Vec3 horizontal_unit(const body::Vec3& v, const body::Vec3& fallback) {
  const body::Vec3 f = flat(v);
  return glm::length(f) > 1e-12 ? glm::normalize(f) : fallback;
}

/// 3u² − 2u³: 0 at 0, 1 at 1, flat at both (not clamped).
inline double smoothstep(double u) { return u * u * (3 - 2 * u); }

}  // namespace labansim::progression
