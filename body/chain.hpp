#pragma once
// Internal to MOVE (§3.3): a linkage from a fixed end to a joint, the limit-respecting descent
// that every linkage falls back on, and the MOVE of a linkage longer than three segments
// (docs/body.md, "MOVE", "Long chains").
#include <boost/container/static_vector.hpp>

#include "body/candidate.hpp"

namespace labansim::body::detail {

/// The linkage from a fixed end to a joint along the tree (no allocation: MOVE runs many times
/// per cycle).
struct Chain {
  boost::container::static_vector<JointName, kJointCount> joints;  // fixed end first
  /// segs[i] joins joints[i] and joints[i + 1]; len[i] is its length.
  boost::container::static_vector<SegmentName, kBodySegmentCount> segs;
  boost::container::static_vector<double, kBodySegmentCount> len;
};

/// The chain along `joints` (fixed end first, as chain_between gives them).
Chain make_chain(const BodyDataBase& db, const JointPath& joints);

/// MOVE's distance within which a target counts as reached (metres).
inline constexpr double kReachTolerance = 1e-6;

/// Limit-respecting descent of the chain's last joint toward `target`: cyclic coordinate
/// descent about each chain joint (hinges about their axis), then a pattern search of small
/// rotations. Every step is admissible (linkage.cpp's fallback, for any number of segments).
void descend(BodyDataBase& db, const Chain& ch, const Vec3& target);

/// MOVE over more than three segments (long_chain.cpp, docs/body.md "Long chains"): §3.3's
/// three-segment MOVE from the joint three segments up first; when it does not reach, the
/// intermediate joints between the fixed end and that joint share the rest ("whatever bending
/// is necessary", §4.1.1), then the three segments finish. `joints` is chain_between's path.
PrimitiveResult move_long(BodyDataBase& db, JointName joint, const Vec3& target,
                          const JointPath& joints);

}  // namespace labansim::body::detail
