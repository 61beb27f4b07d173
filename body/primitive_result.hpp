#pragma once
// What a §3.3 primitive did (primitives.hpp): plain data, for the primitives' callers and the
// messages that carry their results.
#include <optional>
#include <string>
#include <vector>

#include "body/limit_hit.hpp"

namespace labansim::body {

/// What a primitive did.
struct PrimitiveResult {
  /// True when the primitive did all that was asked (within 1e-6 m or 1e-9 rad).
  bool completed = true;
  /// The limits that stopped it (empty when completed), in the order met.
  std::vector<LimitHit> limits;
  /// What was not done: metres from the MOVE target, radians of ROTATE/TWIST, fraction of BEND.
  double residual = 0;
  /// Set when the request itself is malformed (e.g. the fixed end is not proximal to the
  /// joint); nothing moved.
  std::optional<std::string> refused;
  bool operator==(const PrimitiveResult&) const = default;
};

}  // namespace labansim::body
