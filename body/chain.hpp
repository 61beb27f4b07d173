#pragma once
// Internal to MOVE (§3.3): a linkage from a fixed end to a joint, the candidate poses and the
// closed-form swivel search of one to three segments (linkage_candidate.cpp,
// linkage_swivel.cpp), the limit-respecting descent that every linkage falls back on, and the
// MOVE of a linkage longer than three segments (docs/body.md, "MOVE", "Long chains").
#include <array>
#include <optional>
#include <vector>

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

/// How many candidate poses a MOVE may build in its closed-form search before it falls back to
/// the descent (a bound on the cost of targets that limits make unreachable).
inline constexpr int kSearchBudget = 3000;        // two segments
inline constexpr int kSearchBudgetThree = 12000;  // three segments

/// The joint positions of a chain of up to three segments, fixed end first (held in place: no
/// allocation, MOVE runs many times per cycle).
using Points = boost::container::static_vector<Vec3, 4>;

/// Twists to give chain segments whose spin is free (nullopt: keep the current twist).
using TwistChoice = std::array<std::optional<double>, 3>;

/// A candidate in which the chain's joints (up to three segments) take the positions `p`
/// (p[0] is the fixed end): each chain segment turned to point along its new direction (a
/// hinge between two chain segments fixes the spin of the one above, unless straight; a
/// segment whose reference is not moved takes the twist `twists` gives it, else its own),
/// every other segment beyond the fixed end moved rigidly with the nearest chain segment
/// toward the root, re-orthonormalised.
Candidate chain_candidate(const BodyDataBase& db, const Chain& ch, const Points& p,
                          const TwistChoice& twists = {});

/// The twists to try for a chain segment whose spin is free: the current one (nullopt), then
/// 7 over its whole admissible range.
std::vector<std::optional<double>> twist_variants(const BodyDataBase& db, SegmentName s);

/// Closed-form search for the last two segments of the chain (positions p[0..k-2] given) to
/// `target`: the swivel nearest the current middle joint first, then every `step` degrees both
/// ways; when none is admissible, the most promising local maxima of the limit margin refined
/// by golden-section search (a narrow admissible window between samples); all of it for the
/// current twists, then for other twists of the segment before the last (twist_variants; not
/// when a hinge at the last joint fixes its spin). True with the first admissible candidate in
/// `out`; the limits of the first inadmissible one go to `first_hits` when it is empty. Each
/// candidate built costs one of `budget`; none is built when it is spent.
bool solve_last_two(const BodyDataBase& db, const Chain& ch, const Points& p, const Vec3& target,
                    int step, TwistChoice twists, std::vector<LimitHit>& first_hits, Candidate& out,
                    int& budget);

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
