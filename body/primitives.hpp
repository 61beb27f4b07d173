#pragma once
// §3.3 the data base primitives, the only way anything in the body moves:
//   MOVE a joint to a point from a given fixed end (one-, two- and three-segment linkages, and
//     longer chains whose intermediate joints share the rest);
//   ROTATE a joint by an angle about an axis from a given fixed end;
//   TWIST a joint by an amount from a given fixed end (overflow twists proximal segments);
//   BEND a joint to an angle given as a fraction of its full bend.
// All respect stop functions, twist limits and forbidden directions and say which limit
// stopped them instead of clamping silently. Points and axes are in room coordinates;
// reference.hpp converts from any other system of reference.
#include <optional>

#include "body/data_base.hpp"
#include "body/primitive_result.hpp"

namespace labansim::body {

/// MOVE `joint` toward room point `target` keeping `fixed_end` in place; `fixed_end` must lie
/// toward the root from `joint`. §3.3's linkages have one to three segments; over a longer
/// chain the three segments nearest the joint move first and the joints between the fixed end
/// and them share what those cannot reach (docs/body.md, "Long chains"). MOVE of
/// center_of_gravity (fixed end ignored: the room) translates the whole body.
PrimitiveResult move(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end);

/// ROTATE the body part from `fixed_end` through `joint` rigidly by `angle` radians about the
/// room direction `axis` through `fixed_end`. ROTATE of center_of_gravity (fixed end ignored)
/// turns the whole body and its stance about `axis` through the centre of gravity. ROTATE of the
/// root with fixed end center_of_gravity turns the body tree about `axis` through the root and
/// keeps the stance (the twist of the hips, §4.2.1).
PrimitiveResult rotate(BodyDataBase& db, JointName joint, const Vec3& axis, double angle,
                       JointName fixed_end);

/// TWIST the segment ending at `joint` by `amount` radians about its own axis (right-hand rule
/// about the direction from the fixed end toward the joint); what its twist limit does not
/// admit twists the next segment toward `fixed_end`, and so on.
PrimitiveResult twist(BodyDataBase& db, JointName joint, double amount, JointName fixed_end);

/// BEND `joint` so that the segment toward `distal_joint` makes `fraction` of the largest
/// admissible angle with its standard-position direction, toward `toward` (a unit direction in
/// the reference segment's cross, perpendicular to the rest direction; default: the flexion
/// direction of a hinge, else the current bend direction, else the segment's +X).
PrimitiveResult bend(BodyDataBase& db, JointName joint, JointName distal_joint, double fraction,
                     std::optional<Vec3> toward = std::nullopt);

}  // namespace labansim::body
