#include "actors/contact_chain.hpp"

#include <optional>

#include "actors/execution.hpp"

namespace labansim::actors {

ContactChain contact_chain(const body::Rooting& rooting, body::JointName fixed_end,
                           body::JointName augmented_scope_joint, body::JointName joint) {
  const body::JointName near = move_fixed_end(rooting, fixed_end, joint);
  // Toward the root from the joint: the whole augmented scope may carry the displacement.
  for (std::optional<body::JointName> p = rooting.parent(joint); p; p = rooting.parent(*p))
    if (*p == augmented_scope_joint) return {near, augmented_scope_joint};
  return {near, near};
}

ContactChain contact_chain(const body::Rooting& rooting, const ExecutionState& pair,
                           body::JointName joint) {
  return contact_chain(rooting, pair.fixed_end(), pair.augmented_scope_joint(), joint);
}

}  // namespace labansim::actors
