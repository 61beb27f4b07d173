#pragma once
// §4.1.3 / §5.2.1 a facing the limits cut short: the admissible orientation of the chain that
// turns nearest the goal. The paper's facing is "a rotation or twist of the distal joint of the
// segment containing the surface" and says nothing of limits; our facing's primitives (twist,
// then rotate) stop where a limit stops them, which can leave the area further from its goal
// than it began. This search looks, within the stop function and twist limits of the chain
// (the twists of the segments between the twist's fixed end and the area's segment, and the
// area segment's whole relation to its reference), for the orientation that brings the area
// nearest the goal, so that a facing never ends further from its goal than the limits oblige
// (docs/contacts.md, "Facing beyond the limits").
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "actors/execution.hpp"

namespace labansim::actors {

/// One admissible turn of the facing chain, found by nearest_admissible_facing.
struct FacingTurn {
  /// The twisted segments, top first: (the segment's distal joint, its proximal joint) under
  /// the current rooting, and the room angle about the segment's own axis (right-handed about
  /// the direction from the proximal joint to the distal one, as body::twist turns).
  struct Twist {
    body::JointName joint;
    body::JointName from;
    double angle = 0;
  };
  std::vector<Twist> twists;
  /// The area segment's cross (room) after the turn.
  body::Mat3 area_frame{1.0};
  /// The angle (radians) left between the area and the goal after the turn.
  double left = 0;
};

/// The admissible turn of the chain from `twist_from` to the segment `area_segment` bringing
/// the room direction of `area_local` (in the segment's cross) nearest the unit room `goal`
/// (ties: the smaller motion): a grid over the twists' ranges and the segment's stop function
/// (its twist about its own axis in closed form), refined by coordinate descent. nullopt when
/// the segment has no reference to turn in (whole_body, room).
std::optional<FacingTurn> nearest_admissible_facing(BodyPort& port, body::SegmentName area_segment,
                                                    const body::Vec3& area_local,
                                                    body::JointName twist_from,
                                                    const body::Vec3& goal);

/// Carries out `fraction` of `turn` with the primitives: the twists (top first), then the
/// ROTATE of the area segment about its proximal joint toward `turn.area_frame`.
void apply_facing_turn(BodyPort& port, body::SegmentName area_segment, const FacingTurn& turn,
                       double fraction, StepReport& report);

}  // namespace labansim::actors
