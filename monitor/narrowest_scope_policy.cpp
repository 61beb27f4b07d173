#include "monitor/narrowest_scope_policy.hpp"

#include <algorithm>
#include <cassert>

namespace labansim::monitor {

ExecutionOrder NarrowestScopePolicy::order(std::span<const ScopedInstruction> pairs,
                                           const PriorityContext& context) const {
  assert(validate(pairs).empty());
  struct Unit {
    std::vector<std::size_t> members;
    std::size_t width = 0;
  };
  std::vector<Unit> units;
  for (auto& members : pairs_by_processor(pairs)) {
    std::size_t width = body::kJointCount + 1;
    for (std::size_t i : members)
      width = std::min(width, augmented_scope_of(pairs[i], context.rooting).joints.count());
    units.push_back({std::move(members), width});
  }
  // Stable over the enum-ordered units: equal widths keep joint enum order.
  std::stable_sort(units.begin(), units.end(),
                   [](const Unit& a, const Unit& b) { return a.width < b.width; });
  ExecutionOrder order;
  for (const Unit& u : units) order.groups.push_back(make_group(pairs, u.members, Standing::by_scope));
  return order;
}

}  // namespace labansim::monitor
