#pragma once
// An alternative to §5.1 for studying scheduling heuristics: the processors a contact block
// delegated (§5.2.1) act before all others.
#include "monitor/paper_policy.hpp"

namespace labansim::monitor {

/// `contacts-first`: the paper's order (PaperPolicy), then every group whose processor is in
/// `PriorityContext::delegated_processors` moved before the others, both parts keeping the
/// paper's relative order. With no delegate it is `paper`.
class ContactsFirstPolicy final : public PriorityPolicy {
 public:
  std::string_view name() const override { return "contacts-first"; }
  std::string_view summary() const override {
    return "processors delegated by a contact block first, then the paper's order";
  }
  ExecutionOrder order(std::span<const ScopedInstruction> pairs,
                       const PriorityContext& context) const override;

 private:
  PaperPolicy paper_;
};

}  // namespace labansim::monitor
