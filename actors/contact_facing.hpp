#pragma once
// §5.2.1 "Any difference between the contact directions is adjusted by generating facing
// instructions for each active delegate joint processor": the facing that turns the segment
// holding a virtual contact so that its contact direction (§5.2 `direction` register) is
// opposed to the other contact's: the touching surfaces face each other (Figure 5.4).
// docs/contacts.md ("Facing") gives the goal, the fraction, the primitives and the tolerance.
#include <optional>

#include "actors/body_port.hpp"
#include "actors/execution.hpp"
#include "messages/contact_block.hpp"

namespace labansim::actors {

/// The room direction of a body virtual contact: its segment's cross times `direction`
/// (unit); nullopt for an object or a nil direction.
std::optional<body::Vec3> contact_direction(BodyPort& port, const messages::VirtualContact& c);

/// The facing's §4.1.3 "goal" (room, unit) for my contact direction `mine` against the other
/// contact's `other`: -other when the other does not turn again this cycle (`other_last`: it is
/// passive or it has turned already); otherwise the half-way direction normalize(mine - other),
/// so that each of two active delegates turns half of the difference (our choice, after
/// §5.2.2's "half of the resulting weight with each contact"). Opposed already: `mine`.
body::Vec3 facing_goal(const body::Vec3& mine, const body::Vec3& other, bool other_last);

/// The fraction of the remaining angle turned in a cycle: NPRI toward the contact time, the
/// facing lasting as its direction instruction until the contact (§5.2.1 "the same fixed ends
/// and durations"): interval / (contact time - start of the cycle); 1 at and after the
/// contact time.
double facing_fraction(const messages::Rational& cycle_end, const messages::Rational& interval,
                       const messages::Rational& at);

/// Turns the segment of `contact` by `fraction` of the angle between its contact direction and
/// `goal`: first a TWIST about the segment's own axis (of its distal joint from `fixed_end`,
/// the direction instruction's fixed end, so that what the segment's twist limit does not admit
/// twists the segments above it: the forearm's pronation for a palm), then a ROTATE of the
/// distal joint about the §4.1.3 axis from the segment's proximal joint (the processor's joint
/// for a wrist delegate, §4.1.3 "the joint processor itself is used"). With `search`, when a
/// limit stops either, `fraction` of the turn to the orientation the chain's limits admit
/// nearest `goal` follows (nearest_admissible_facing); without it, with `transmit`, what the
/// segment's limits leave of the ROTATE is passed on through the hinges above
/// (rotate_transmitted). Returns the angle (radians) left between the direction
/// and `goal`.
double face_contact(BodyPort& port, const messages::VirtualContact& contact,
                    body::JointName fixed_end, const body::Vec3& goal, double fraction,
                    bool transmit, bool search, StepReport& report);

}  // namespace labansim::actors
