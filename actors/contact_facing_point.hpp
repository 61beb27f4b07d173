#pragma once
// §5.2.1 / §5.2.2 a touch or support block that a limit still cuts short after the
// face-and-move rounds of its cycle: the facing's search and the MOVE of the point together
// (docs/contacts.md, "Touch and support: the facing and the point together"). The paper is
// silent; every choice is ours. The trials run on private copies of the data base (a
// snapshot); the monitor's data base changes once, by the primitives of the round kept.
#include "actors/body_port.hpp"
#include "actors/contact_chain.hpp"
#include "actors/execution.hpp"
#include "messages/contact_block.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// The trials' first turns, as fractions of the search's turn (then whole turns), and the
/// rounds of each trial (a round: face_contact with the search, then move_contact_point).
inline constexpr double kTrialFractions[] = {1.0, 0.5, 0.25};
inline constexpr int kTrialRounds = 4;
/// The point counts as on its target within this (m, the rounds' own criterion) or as near as
/// the rounds left it, whichever is larger.
inline constexpr double kPointHeld = 1e-5;
/// A round must gain this much (radians: 0.01 deg) on the angle left to be kept.
inline constexpr double kTrialGain = 0.01 * 3.14159265358979323846 / 180.0;

/// For the body place `own` (its contact direction turned toward the unit room `goal`, its
/// point held on the room `target` by MOVEs of `joint` along `chain`; `fixed_end` the
/// direction instruction's): from a snapshot of the data base as it stands, one trial per
/// kTrialFractions entry, each on a fresh private copy (kTrialRounds rounds, the first turn by
/// that fraction), the angle left and the point's distance from `target` measured after every
/// round. The round of all that leaves the point within max(kPointHeld, its distance now) of
/// `target` and the smallest angle, kTrialGain below the angle now at least, is kept: its
/// primitives go to the port as one sequence (BodyPort::apply), so the port's data base ends as
/// that round left the copy; `report` gets what those primitives reported, `out.facing_left`
/// the angle that round left and `out.facing_limit` the last limit its facing met (nullopt:
/// none). No round kept (or `own` not a body place with a direction, or `chain.whole` not
/// toward the root from its segment): nothing is sent and nothing changes. Nothing is asked of
/// the contact processing: the other point is `target` throughout.
void face_with_point(BodyPort& port, body::JointName joint, body::JointName fixed_end,
                     const ContactChain& chain, const messages::VirtualContact& own,
                     const body::Vec3& goal, const body::Vec3& target, StepReport& report,
                     messages::ContactProgress& out);

}  // namespace labansim::actors
