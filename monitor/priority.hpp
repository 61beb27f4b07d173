#pragma once
// §2.3 step 2 and §5.1: the priority ordering of the cycle's (joint processor, instruction)
// pairs, as an interchangeable policy. Input: the active pairs with their augmented scope
// joints and §4.3 ranks; output: the execution order of step 4, groups of one processor each.
// Higher priority executes earlier (§2.4: the arms "receive a low priority and are executed
// after support movements"). docs/priorities.md gives the algorithm and every choice.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "monitor/scope.hpp"

namespace labansim::monitor {

/// One active (joint processor, instruction) pair of the cycle, as the monitor sees it after
/// interrogating the processor (§4.1: "to determine the 'scope' of each ... pair").
struct ScopedInstruction {
  /// Caller's identifier of the pair; unique within one call.
  int id = 0;
  /// The joint receiving the instruction.
  JointName processor = JointName::center_hip;
  /// §4.1.1 "fixed end": the instruction's proximal joint.
  JointName fixed_end = JointName::center_hip;
  /// §4.1.1 "augmented scope joint": normally the fixed end, moved by inclusions.
  JointName augmented_scope_joint = JointName::center_hip;
  /// §4.3 default order within one processor, 1 (shape movement) .. 7 (direction position).
  int local_order = 1;

  bool operator==(const ScopedInstruction&) const = default;
};

/// §4.3's seven ranks, for building `local_order`.
namespace local_order {
inline constexpr int shape_movement = 1;
inline constexpr int shape_position = 2;
inline constexpr int rotation = 3;
inline constexpr int twist = 4;
inline constexpr int facing = 5;
inline constexpr int direction_movement = 6;
inline constexpr int direction_position = 7;
}  // namespace local_order

/// What the priorities depend on besides the pairs.
struct PriorityContext {
  PriorityContext(const Rooting& rooting_, JointSet supporting = {}, JointSet passive = {},
                  JointSet delegated = {}, std::uint64_t cycle_ = 0)
      : rooting(rooting_),
        supporting_joints(supporting),
        passive_contact_points(passive),
        delegated_processors(delegated),
        cycle(cycle_) {}

  /// The body tree's current rooting (§3: any joint may be the root).
  const Rooting& rooting;
  /// §5.1 heuristic 1: joints that carry weight this cycle.
  JointSet supporting_joints;
  /// §5.1 heuristic 2 (§5.2.1): passive contact points, each given as the joint nearest it.
  JointSet passive_contact_points;
  /// §5.2.1: the joint processors delegated by a contact block in force (`contacts-first`).
  JointSet delegated_processors;
  /// How many orders this figure's monitor asked for before this one (0, 1, ...): the cycle
  /// count of the policies whose order changes from cycle to cycle (`round-robin`, `random`).
  std::uint64_t cycle = 0;
};

/// The plain scope (from the fixed end) and the augmented scope tree of a pair.
Scope scope_of(const ScopedInstruction& s, const Rooting& rooting);
Scope augmented_scope_of(const ScopedInstruction& s, const Rooting& rooting);

/// Why a group stands where it does (for reports and tests).
enum class Standing : std::uint8_t {
  overlapping_maximal,  // §5.1: maximal, shares an edge with another maximal instruction
  isolated_maximal,     // §5.1: maximal and isolated, "receives the lowest priority"
  contained,            // §5.1: inside the augmented scope of the maximal group before it
  by_depth,             // an alternative policy: placed by the processor's depth
  by_scope,             // `narrowest-scope-first`: placed by the width of its scope tree
  by_turn,              // `round-robin`, `random`: placed by the cycle's turn
};

/// Pairs of equal priority: one joint processor, executed together by it (§2.3 step 4).
struct ExecutionGroup {
  JointName processor = JointName::center_hip;
  /// Ids of the pairs, in §4.3 order (local_order, then id).
  std::vector<int> ids;
  Standing standing = Standing::by_depth;

  bool operator==(const ExecutionGroup&) const = default;
};

/// Step 4's schedule: the groups from highest priority (executed first) to lowest.
struct ExecutionOrder {
  std::vector<ExecutionGroup> groups;

  bool operator==(const ExecutionOrder&) const = default;
};

/// The group of `members` (indices into `pairs`, all of one processor), its ids in §4.3 order:
/// local_order, then id.
ExecutionGroup make_group(std::span<const ScopedInstruction> pairs,
                          std::span<const std::size_t> members, Standing standing);

/// The pairs' indices grouped by processor, the groups in joint enum order, each group's
/// indices in input order: the units of the policies that give a processor one priority.
std::vector<std::vector<std::size_t>> pairs_by_processor(std::span<const ScopedInstruction> pairs);

/// The ids of an order, group after group: the sequence the processors run in.
std::vector<int> flatten(const ExecutionOrder& order);

/// Problems with a policy's input, one line each; empty when it is well formed (ids unique,
/// processors and augmented scope joints body joints, processor != augmented scope joint,
/// local_order in 1..7). Policies assert this.
std::vector<std::string> validate(std::span<const ScopedInstruction> pairs);

/// A priority policy: a pure, deterministic function of its inputs (the context's `cycle`
/// included) and of its parameters.
class PriorityPolicy {
 public:
  virtual ~PriorityPolicy() = default;
  /// The name `--policy` selects it by.
  virtual std::string_view name() const = 0;
  /// One line for the help text.
  virtual std::string_view summary() const = 0;
  /// The execution order of the cycle's pairs; every id appears exactly once.
  virtual ExecutionOrder order(std::span<const ScopedInstruction> pairs,
                               const PriorityContext& context) const = 0;
  /// True when the order depends on `PriorityContext::cycle`: the scheduler then asks every
  /// cycle instead of keeping the last order while the pairs stay the same.
  virtual bool varies_by_cycle() const { return false; }
  /// The parameters that select this instance, "key=value" joined by ",", for the outputs'
  /// headers ("" when it has none; `random`: "seed=N").
  virtual std::string parameters() const { return ""; }
};

/// What a policy may be made with (`--seed`). Policies that take no parameter ignore it.
struct PolicyParameters {
  /// `random`: the seed of its generator.
  std::uint64_t seed = 1;
};

/// The policy called `name` (one of `policy_names()`); nullptr if unknown.
std::unique_ptr<PriorityPolicy> make_policy(std::string_view name,
                                            const PolicyParameters& parameters = {});
/// Every name make_policy accepts, the default ("paper") first, in registration order.
std::span<const std::string_view> policy_names();
/// "paper" or, with parameters, "random seed=7": how the outputs' headers name a policy.
std::string policy_label(const PriorityPolicy& policy);

}  // namespace labansim::monitor
