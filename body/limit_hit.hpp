#pragma once
// What stops a §3.3 primitive short: a limit of the body data base, named by kind, segment and
// joint. Plain data, for the primitives' results and the messages that carry them.
#include "body/skeleton.hpp"

namespace labansim::body {

/// Why a primitive stopped short.
enum class LimitKind {
  stop,       // the stop function of a segment
  twist,      // a twist limit
  forbidden,  // a joint's forbidden direction
  reach,      // the target is out of the linkage's reach
};

/// One limit met by a primitive.
struct LimitHit {
  LimitKind kind = LimitKind::stop;
  /// The segment whose stop or twist limit was met (reach: the linkage's last segment).
  SegmentName segment = SegmentName::room;
  /// The joint involved (forbidden: the joint; others: the segment's distal joint).
  JointName joint = JointName::center_hip;
  bool operator==(const LimitHit&) const = default;
};

}  // namespace labansim::body
