#pragma once
// A baseline for studying scheduling heuristics: the processors in a random order that a seed
// fixes, different every cycle.
#include <cstdint>

#include "monitor/priority.hpp"

namespace labansim::monitor {

/// `random` (`--seed N`): all pairs of one processor form one group; the groups, first in
/// joint enum order, are shuffled by Fisher-Yates with a std::mt19937_64 (whose output the C++
/// standard fixes) seeded by std::seed_seq{seed, cycle}, whose algorithm the standard fixes
/// too. Index j of step i is the generator's next output modulo i + 1: written here rather
/// than std::shuffle or std::uniform_int_distribution, whose algorithms the standard leaves to
/// the library, so that an order is the same with every compiler (the modulo's bias, below
/// 24 / 2^64, does not matter for a baseline). The same seed and cycle give the same order.
class RandomPolicy final : public PriorityPolicy {
 public:
  explicit RandomPolicy(std::uint64_t seed) : seed_(seed) {}

  std::string_view name() const override { return "random"; }
  std::string_view summary() const override {
    return "processors in a random order each cycle, fixed by --seed (a baseline)";
  }
  ExecutionOrder order(std::span<const ScopedInstruction> pairs,
                       const PriorityContext& context) const override;
  bool varies_by_cycle() const override { return true; }
  std::string parameters() const override { return "seed=" + std::to_string(seed_); }

 private:
  std::uint64_t seed_;
};

}  // namespace labansim::monitor
