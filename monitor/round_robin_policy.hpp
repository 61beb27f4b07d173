#pragma once
// An alternative to §5.1 for studying scheduling heuristics: fairness. Each cycle a different
// processor acts first.
#include "monitor/priority.hpp"

namespace labansim::monitor {

/// `round-robin`: all pairs of one processor form one group; the groups in joint enum order,
/// rotated left by `PriorityContext::cycle` modulo their number, so that over n cycles with
/// the same n processors each acts first once. Body structure, supports and contacts are not
/// read.
class RoundRobinPolicy final : public PriorityPolicy {
 public:
  std::string_view name() const override { return "round-robin"; }
  std::string_view summary() const override {
    return "processors in joint order, the first one rotating by one every cycle (fairness)";
  }
  ExecutionOrder order(std::span<const ScopedInstruction> pairs,
                       const PriorityContext& context) const override;
  bool varies_by_cycle() const override { return true; }
};

}  // namespace labansim::monitor
