#pragma once
// An alternative to §5.1 for studying scheduling heuristics: the processor whose augmented
// scope tree (§5.1) is smallest acts first.
#include "monitor/priority.hpp"

namespace labansim::monitor {

/// `narrowest-scope-first`: all pairs of one processor form one group; a group's width is the
/// joint count of the smallest augmented scope tree among its pairs under the current rooting;
/// narrower groups first, equal widths in joint enum order. Supports and contacts are not read.
class NarrowestScopePolicy final : public PriorityPolicy {
 public:
  std::string_view name() const override { return "narrowest-scope-first"; }
  std::string_view summary() const override {
    return "processors with the smallest augmented scope tree first (by joint count)";
  }
  ExecutionOrder order(std::span<const ScopedInstruction> pairs,
                       const PriorityContext& context) const override;
};

}  // namespace labansim::monitor
