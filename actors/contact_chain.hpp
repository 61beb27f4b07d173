#pragma once
// §5.2.2 contact achievement: the chain that carries a contact displacement (the delegate's
// augmented scope, as its direction sign's MOVE). docs/contacts.md gives every choice.
#include "actors/engine.hpp"
#include "body/skeleton.hpp"

namespace labansim::actors {

/// §5.2.2 "as if the joint itself were situated at the virtual contact point": the MOVEs that
/// carry a contact displacement. The paper is silent; our choice: first from `near`, the
/// direction instruction's fixed end cut to three segments (`move_fixed_end`); when the target
/// lies out of that chain's reach, on from `whole`, the delegate's augmented scope joint (its
/// sign's proximal joint, or the included joint nearest the root): the whole chain the sign's
/// MOVE and bends move, any length (the long-chain MOVE of body/). `whole` is `near` when the
/// augmented scope joint does not lie toward the root from the joint under the rooting.
struct ContactChain {
  body::JointName near;
  body::JointName whole;
};
ContactChain contact_chain(const body::Rooting& rooting, body::JointName fixed_end,
                           body::JointName augmented_scope_joint, body::JointName joint);
/// The same for a delegate's pair: its fixed end and augmented scope joint.
ContactChain contact_chain(const body::Rooting& rooting, const ExecutionState& pair,
                           body::JointName joint);

}  // namespace labansim::actors
