#include "monitor/contacts_first_policy.hpp"

#include <algorithm>

namespace labansim::monitor {

ExecutionOrder ContactsFirstPolicy::order(std::span<const ScopedInstruction> pairs,
                                          const PriorityContext& context) const {
  ExecutionOrder order = paper_.order(pairs, context);
  std::stable_partition(order.groups.begin(), order.groups.end(), [&](const ExecutionGroup& g) {
    return contains(context.delegated_processors, g.processor);
  });
  return order;
}

}  // namespace labansim::monitor
