#pragma once
// Step 2's ordering as the monitor uses it: a PriorityPolicy (priority.hpp) applied to the
// cycle's active pairs, with the supports and passive contact points of the cycle. The order
// is cached while the pairs, the rooting and the context stay the same (it depends on nothing
// else), so that a cycle does not pay for §5.1 when nothing changed.
#include <memory>

#include "monitor/monitor.hpp"
#include "monitor/priority.hpp"

namespace labansim::monitor {

/// The joints that carry weight now (§5.1 heuristic 1), read off the monitor's supports.
using SupportSource = std::function<std::vector<body::JointName>(const body::BodyDataBase&)>;

/// A Scheduler for one Monitor from a policy (its cache is its own: one per figure).
/// `supports` gives the supporting joints of heuristic 1 (none when empty); the passive contact
/// points of heuristic 2 come with the contact processing of §5.2 (another branch).
Scheduler make_scheduler(std::shared_ptr<const PriorityPolicy> policy, SupportSource supports = {});

}  // namespace labansim::monitor
