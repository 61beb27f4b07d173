#pragma once
// §4.1.1 systems of reference as plain data: `reference = (origin: (joint, vector, local
// vector); orientation: (forward; left; up: direction))` and `direction = (fixed: (vector,
// local vector), body: (from; to), tangent: (real; real))`, and a resolved reference (a frame).
// reference.hpp resolves them against the body data base.
#include <optional>
#include <variant>

#include "body/geometry.hpp"
#include "body/skeleton.hpp"

namespace labansim::body {

/// §4.1.1 `local vector = (segment; vector)`: a vector in a segment's cross of axes.
struct LocalVector {
  SegmentName segment = SegmentName::room;
  Vec3 vector{0.0};
  bool operator==(const LocalVector&) const = default;
};

/// An absolute (room) vector.
struct AbsoluteVector {
  Vec3 vector{0.0};
  bool operator==(const AbsoluteVector&) const = default;
};

/// A point of the body: a joint or a point given in a segment's cross.
using BodyPoint = std::variant<JointName, LocalVector>;

/// §4.1.1 `fixed: (vector, local vector)`.
struct FixedDirection {
  std::variant<AbsoluteVector, LocalVector> vector;
  bool operator==(const FixedDirection&) const = default;
};
/// §4.1.1 `body: (from; to)`: the line from one body point to another.
struct BodyDirection {
  BodyPoint from;
  BodyPoint to;
  bool operator==(const BodyDirection&) const = default;
};
/// §4.1.1 `tangent: (real; real)`: the tangent to the current path as a vector in the floor.
struct TangentDirection {
  double x = 1;
  double y = 0;
  bool operator==(const TangentDirection&) const = default;
};
using Direction = std::variant<FixedDirection, BodyDirection, TangentDirection>;

/// §4.1.1 `reference`. Axes left empty are completed to a right-handed orthonormal cross;
/// given axes are orthogonalised with priority up, then forward, then left (docs/body.md).
struct Reference {
  std::variant<JointName, AbsoluteVector, LocalVector> origin = AbsoluteVector{};
  std::optional<Direction> forward;
  std::optional<Direction> left;
  std::optional<Direction> up;
  bool operator==(const Reference&) const = default;
};

/// A resolved reference: room origin and orthonormal axes (columns: forward, left, up).
struct Frame {
  Vec3 origin{0.0};
  Mat3 axes{1.0};
};

}  // namespace labansim::body
