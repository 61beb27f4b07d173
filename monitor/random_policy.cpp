#include "monitor/random_policy.hpp"

#include <cassert>
#include <random>
#include <utility>

namespace labansim::monitor {

ExecutionOrder RandomPolicy::order(std::span<const ScopedInstruction> pairs,
                                   const PriorityContext& context) const {
  assert(validate(pairs).empty());
  auto units = pairs_by_processor(pairs);
  // seed_seq takes 32-bit words: both halves of the seed and of the cycle.
  std::seed_seq seq{static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32),
                    static_cast<std::uint32_t>(context.cycle),
                    static_cast<std::uint32_t>(context.cycle >> 32)};
  std::mt19937_64 generator(seq);
  for (std::size_t i = units.size(); i > 1; --i) {
    const std::size_t j = generator() % i;
    std::swap(units[i - 1], units[j]);
  }
  ExecutionOrder order;
  for (const auto& u : units) order.groups.push_back(make_group(pairs, u, Standing::by_turn));
  return order;
}

}  // namespace labansim::monitor
