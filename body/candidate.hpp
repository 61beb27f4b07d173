#pragma once
// Internal to the primitives: a candidate pose built from rigid rotations of parts of the body,
// with the bookkeeping that tells which segments' relations changed.
#include <array>
#include <bitset>
#include <functional>

#include <boost/container/static_vector.hpp>

#include "body/data_base.hpp"
#include "body/primitives.hpp"

namespace labansim::body::detail {

struct Candidate {
  Pose pose;
  /// Which rigid motion moved each segment (0: none). A relation changed when a segment and
  /// its reference moved differently.
  std::array<std::uint8_t, kBodySegmentCount> group{};

  explicit Candidate(const BodyDataBase& db) : pose(db.pose()) {}
  std::bitset<kBodySegmentCount> changed(const BodyDataBase& db) const;
};

/// Applies `q` to the proximal segment of every joint in the subtree of `top` (so the part
/// beyond `top`'s parent turns about the parent), marking them with `group`.
void rotate_beyond(const BodyDataBase& db, Candidate& c, JointName top, const Mat3& q,
                   std::uint8_t group);

/// Limits violated by a candidate (empty: admissible).
std::vector<LimitHit> violations(const BodyDataBase& db, const Candidate& c);

/// violations(db, c).empty(), deciding at the first limit violated (the same checks in the
/// same order, without the list).
bool admissible(const BodyDataBase& db, const Candidate& c);

/// Commits a candidate.
void commit(BodyDataBase& db, const Candidate& c);

/// Largest t in [0, 1] for which make(t) is admissible, assuming make(0) is (bisection, 40
/// steps). Writes the limits met at the first inadmissible t to `hits`.
double admissible_fraction(const BodyDataBase& db, const std::function<Candidate(double)>& make,
                           std::vector<LimitHit>& hits);

/// Joints along the tree, in place (no allocation: primitives run many times per cycle).
using JointPath = boost::container::static_vector<JointName, kJointCount>;

/// The joints from `fixed_end` to `joint` along the tree (fixed end first); empty when
/// `fixed_end` is not toward the root from `joint`.
JointPath chain_between(const Rooting& r, JointName fixed_end, JointName joint);

/// MOVE's in-place path for the common two-segment linkage (two_segment.cpp): true when it
/// applied and moved `joint` to `target`; false, with nothing changed, when the general path
/// must run.
bool move_two_in_place(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end);

/// MOVE's in-place path for one segment (one_segment.cpp): true when it applied, with what
/// the general path would have done (the same pose, bit for bit) and its result in `result`;
/// false, with nothing changed, when the general path must run.
bool move_one_in_place(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end,
                       PrimitiveResult& result);

/// MOVE without the in-place paths (linkage.cpp): what move() does when that path does not
/// apply. For tests that compare the two.
PrimitiveResult move_general(BodyDataBase& db, JointName joint, const Vec3& target,
                             JointName fixed_end);

}  // namespace labansim::body::detail
