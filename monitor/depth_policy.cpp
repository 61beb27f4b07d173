#include "monitor/depth_policy.hpp"

#include <algorithm>
#include <cassert>

namespace labansim::monitor {

std::string_view DepthPolicy::name() const {
  return direction_ == proximal_first ? "proximal-first" : "distal-first";
}

std::string_view DepthPolicy::summary() const {
  return direction_ == proximal_first
             ? "processors nearer the root of the body tree first (by tree depth)"
             : "processors farther from the root of the body tree first (by tree depth)";
}

ExecutionOrder DepthPolicy::order(std::span<const ScopedInstruction> pairs,
                                  const PriorityContext& context) const {
  assert(validate(pairs).empty());
  const auto by_processor = pairs_by_processor(pairs);
  std::vector<const std::vector<std::size_t>*> groups;
  for (const auto& members : by_processor) groups.push_back(&members);
  const auto depth = [&](const std::vector<std::size_t>* g) {
    return context.rooting.depth(pairs[g->front()].processor);
  };
  // Stable over the enum-ordered groups: equal depths keep joint enum order in both directions.
  std::stable_sort(groups.begin(), groups.end(), [&](const auto* a, const auto* b) {
    return direction_ == proximal_first ? depth(a) < depth(b) : depth(a) > depth(b);
  });
  ExecutionOrder order;
  for (const auto* g : groups) order.groups.push_back(make_group(pairs, *g, Standing::by_depth));
  return order;
}

}  // namespace labansim::monitor
