#pragma once
// §5.2.2 contact implementation on the joint processor's side: the five steps a delegate
// performs after its normal step (as pure functions of the block's registers), and the move of
// the virtual contact point "as if the joint itself were situated at the virtual contact
// point". docs/contacts.md gives the formulas and every choice.
#include <cstdint>

#include "actors/body_port.hpp"
#include "actors/contact_chain.hpp"
#include "actors/execution.hpp"
#include "messages/contact_block.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// §5.2.2 step 2's "minimum influence", "some small positive number such as 0.01".
inline constexpr double kMinimumInfluence = 0.01;

/// §5.2.1 facing: the angle (radians) within which two contact directions count as opposed
/// (our tolerance: 2°), and the face-and-move rounds of the cycle in which the facing is due.
inline constexpr double kFacingTolerance = 2.0 * 3.14159265358979323846 / 180.0;
inline constexpr int kFacingRounds = 4;

/// The MOVEs that carry a contact displacement once the whole chain moved (the near chain
/// alone: 6), while the point approaches its target.
inline constexpr int kLongChainMoves = 24;

/// The rounds in which a sliding active place, once moved, finds its nearest point again and
/// moves it onto the other place (docs/contacts.md, "Sliding active places").
inline constexpr int kSlideMoves = 8;

/// §5.2.2 step 1: the difference vector (from my point to the other) and its length.
struct Difference {
  body::Vec3 vector{0.0};
  double distance = 0;
};
Difference difference_of(const body::Vec3& mine, const body::Vec3& other);

/// §5.2.2 step 2 (Figure 5.8): max(1 - min(current difference / starting difference, 1),
/// minimum), the differences being |distance - lower limit|. A starting difference of zero (the
/// points began in relation) gives 1.
double distance_influence(double initial_distance, double current_distance, double lower_limit,
                          double minimum = kMinimumInfluence);

/// §5.2.2 step 3 (Figure 5.9): 1 - duration remaining / duration interval, in [0, 1]; 1 when the
/// interval is zero.
double time_influence(const messages::Rational& duration_remaining,
                      const messages::Rational& duration_interval);

/// §5.2.2 step 4: distance influence x time influence x 1/2 ("associating half of the resulting
/// weight with each contact"; the scanned formula prints the 1/2 like an exponent).
double combined_influence(double distance_influence, double time_influence);

/// §5.2.2 step 5: difference vector x (current distance - lower limit) / current distance x
/// influence; zero when the distance is zero.
body::Vec3 contact_displacement(const body::Vec3& difference, double current_distance,
                                double lower_limit, double influence);

/// The room position of a body virtual contact: its segment's anatomical proximal joint plus
/// the segment's cross times `point`.
body::Vec3 contact_point(BodyPort& port, const messages::VirtualContact& contact);

/// §5.2 "a sliding location will allow a contact to occur anywhere on the sphere": the
/// delegate's place is free on its sphere when it is a sliding body place with a sphere and no
/// contact direction (the monitor sends a place that must keep the sign's point as fixed, and
/// the direction only when the block aligns: docs/contacts.md, "Sliding and fixed places").
bool free_on_sphere(const messages::VirtualContact& contact);

/// A body place that slides over its segment's surface after the contact time: sliding with a
/// contact direction (the monitor sends the location as sliding only then, or when the place is
/// free on its sphere, which has no direction: docs/contacts.md, "Sliding active places").
bool slides_on_segment(const messages::VirtualContact& contact);

/// Moves the virtual contact point to `target` by MOVEs of `joint` from `chain.near`, and,
/// when the target is out of its reach, on from `chain.whole` (contact_chain), repeated while the
/// point approaches (at most 6 times, kLongChainMoves once the whole chain moved: the segments
/// beyond the joint turn with it, so one MOVE by the displacement is not exact).
void move_contact_point(BodyPort& port, body::JointName joint, const ContactChain& chain,
                        const messages::VirtualContact& contact, const body::Vec3& target,
                        StepReport& report);

/// What a delegate needs to run the steps in one cycle.
struct ContactCycle {
  /// Simulation time at the end of this cycle.
  messages::Rational end{0};
  messages::Rational interval{0};
  /// For a generated instruction (§5.2.1): its duration remaining before this cycle; nullopt for
  /// a direction instruction of the score.
  std::optional<messages::Rational> generated_remaining;
  /// Another turn after step 4 (AchieveContacts with blocks): influence 1, ½ when the other
  /// place moves in the same round.
  bool turn = false;
};

/// §5.2.2 steps 1-5 and the move, for one attached block: approach until the contact time
/// (influence from steps 2-4; 1 on the last cycle for the processor moving last), then
/// §5.2.3 maintenance (influence 1 for the last mover, 1/2 for the first). Before step 1 the
/// §5.2.1 facing turns by the cycle's fraction (facing_fraction); with all of it due, face and
/// move alternate up to kFacingRounds times, then a touch or support that a limit still cuts
/// short tries both together (face_with_point); a sliding place's point is found on its
/// segment's surface again and moved onto the other place up to kSlideMoves times.
/// With `apply` false the displacement is computed and reported, not applied. `fixed_end` is
/// the direction instruction's (the facing's twists), `chain` the chains that move the point
/// (contact_chain).
messages::ContactProgress contact_step(BodyPort& port, body::JointName joint,
                                       body::JointName fixed_end, const ContactChain& chain,
                                       const messages::AttachContact& attached,
                                       const ContactCycle& cycle, StepReport& report,
                                       bool apply = true);

}  // namespace labansim::actors
