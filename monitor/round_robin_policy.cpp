#include "monitor/round_robin_policy.hpp"

#include <algorithm>
#include <cassert>

namespace labansim::monitor {

ExecutionOrder RoundRobinPolicy::order(std::span<const ScopedInstruction> pairs,
                                       const PriorityContext& context) const {
  assert(validate(pairs).empty());
  auto units = pairs_by_processor(pairs);
  ExecutionOrder order;
  if (units.empty()) return order;
  const auto shift = static_cast<std::ptrdiff_t>(context.cycle % units.size());
  std::rotate(units.begin(), units.begin() + shift, units.end());
  for (const auto& u : units) order.groups.push_back(make_group(pairs, u, Standing::by_turn));
  return order;
}

}  // namespace labansim::monitor
