#include "monitor/priority.hpp"

#include <algorithm>
#include <array>
#include <set>

#include "monitor/contacts_first_policy.hpp"
#include "monitor/depth_policy.hpp"
#include "monitor/narrowest_scope_policy.hpp"
#include "monitor/paper_policy.hpp"
#include "monitor/random_policy.hpp"
#include "monitor/round_robin_policy.hpp"

namespace labansim::monitor {

namespace {

bool body_joint(JointName j) { return body::index(j) < body::kBodyJointCount; }

using PolicyPtr = std::unique_ptr<PriorityPolicy>;

// The registry: one line per policy, the default first. A new policy is a class in a file of
// its own and one line here (docs/priorities.md, "Plugging in a policy").
struct Registration {
  std::string_view name;
  PolicyPtr (*make)(const PolicyParameters&);
};
// A policy made from its constructor's constant arguments, ignoring the parameters.
template <class P, auto... Arguments>
PolicyPtr plain(const PolicyParameters&) {
  return std::make_unique<P>(Arguments...);
}
PolicyPtr seeded_random(const PolicyParameters& p) { return std::make_unique<RandomPolicy>(p.seed); }

constexpr std::array<Registration, 7> kPolicies{{
    {"paper", plain<PaperPolicy>},
    {"proximal-first", plain<DepthPolicy, DepthPolicy::proximal_first>},
    {"distal-first", plain<DepthPolicy, DepthPolicy::distal_first>},
    {"narrowest-scope-first", plain<NarrowestScopePolicy>},
    {"contacts-first", plain<ContactsFirstPolicy>},
    {"round-robin", plain<RoundRobinPolicy>},
    {"random", seeded_random},
}};

constexpr std::array<std::string_view, kPolicies.size()> kPolicyNames = [] {
  std::array<std::string_view, kPolicies.size()> names{};
  for (std::size_t i = 0; i < kPolicies.size(); ++i) names[i] = kPolicies[i].name;
  return names;
}();

}  // namespace

Scope scope_of(const ScopedInstruction& s, const Rooting& rooting) {
  return scope_tree(rooting, s.fixed_end, s.processor);
}

Scope augmented_scope_of(const ScopedInstruction& s, const Rooting& rooting) {
  // §5.1: "an augmented scope tree if the initial path is rooted at the augmented scope joint".
  return scope_tree(rooting, s.augmented_scope_joint, s.processor);
}

std::vector<int> flatten(const ExecutionOrder& order) {
  std::vector<int> ids;
  for (const auto& g : order.groups) ids.insert(ids.end(), g.ids.begin(), g.ids.end());
  return ids;
}

std::vector<std::string> validate(std::span<const ScopedInstruction> pairs) {
  std::vector<std::string> problems;
  std::set<int> ids;
  for (const auto& p : pairs) {
    const std::string which = "pair " + std::to_string(p.id) + ": ";
    if (!ids.insert(p.id).second) problems.push_back(which + "id used twice");
    if (!body_joint(p.processor) || !body_joint(p.fixed_end) ||
        !body_joint(p.augmented_scope_joint)) {
      problems.push_back(which + "center_of_gravity is not a joint processor's joint here");
    } else if (p.processor == p.augmented_scope_joint) {
      problems.push_back(which + "augmented scope joint is the processor's own joint");
    }
    if (p.local_order < local_order::shape_movement ||
        p.local_order > local_order::direction_position) {
      problems.push_back(which + "local_order outside 1..7 (§4.3)");
    }
  }
  return problems;
}

ExecutionGroup make_group(std::span<const ScopedInstruction> pairs,
                          std::span<const std::size_t> members, Standing standing) {
  ExecutionGroup g;
  g.processor = pairs[members.front()].processor;
  g.standing = standing;
  const auto before = [&](std::size_t a, std::size_t b) {
    if (pairs[a].local_order != pairs[b].local_order) {
      return pairs[a].local_order < pairs[b].local_order;
    }
    return pairs[a].id < pairs[b].id;
  };
  // §4.3: "the processor itself establishes the order of execution within the set" (§2.3);
  // equal ranks (two instructions of one kind) go by id, our choice.
  g.ids.reserve(members.size());
  if (std::is_sorted(members.begin(), members.end(), before)) {
    for (std::size_t i : members) g.ids.push_back(pairs[i].id);
    return g;
  }
  std::vector<std::size_t> sorted(members.begin(), members.end());
  std::sort(sorted.begin(), sorted.end(), before);
  for (std::size_t i : sorted) g.ids.push_back(pairs[i].id);
  return g;
}

std::vector<std::vector<std::size_t>> pairs_by_processor(std::span<const ScopedInstruction> pairs) {
  std::array<std::vector<std::size_t>, body::kJointCount> by_joint;
  for (std::size_t i = 0; i < pairs.size(); ++i) by_joint[body::index(pairs[i].processor)].push_back(i);
  std::vector<std::vector<std::size_t>> groups;
  for (auto& members : by_joint)
    if (!members.empty()) groups.push_back(std::move(members));
  return groups;
}

std::unique_ptr<PriorityPolicy> make_policy(std::string_view name,
                                            const PolicyParameters& parameters) {
  for (const Registration& r : kPolicies)
    if (r.name == name) return r.make(parameters);
  return nullptr;
}

std::string policy_label(const PriorityPolicy& policy) {
  const std::string parameters = policy.parameters();
  return std::string(policy.name()) + (parameters.empty() ? "" : " " + parameters);
}

std::span<const std::string_view> policy_names() { return kPolicyNames; }

}  // namespace labansim::monitor
