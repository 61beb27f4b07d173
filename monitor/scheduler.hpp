#pragma once
// Step 2's ordering as the monitor uses it: a PriorityPolicy (priority.hpp) applied to the
// cycle's active pairs, with the supports and passive contact points of the cycle. The order
// is cached while the pairs, the rooting and the context stay the same (it depends on nothing
// else), so that a cycle does not pay for §5.1 when nothing changed; a policy whose order
// varies by cycle is asked every time, with the count of the orders asked before
// (`PriorityContext::cycle`).
#include <memory>

#include "monitor/monitor.hpp"
#include "monitor/priority.hpp"

namespace labansim::monitor {

/// What §5.1's heuristics read of the contacts this cycle: the supporting joints (heuristic 1)
/// and the passive contact points (heuristic 2); and the processors delegated by a contact
/// block (§5.2.1, for `contacts-first`).
struct ContactContext {
  JointSet supporting_joints;
  JointSet passive_contact_points;
  JointSet delegated_processors;
};

/// A Scheduler for one Monitor from a policy (its cache is its own: one per figure).
/// `contacts` gives the supports and passive contact points of the cycle from the monitor's
/// data base (monitor/contact_processor.hpp, monitor/support_ledger.hpp); without it both are
/// empty.
Scheduler make_scheduler(std::shared_ptr<const PriorityPolicy> policy,
                         std::function<ContactContext(const body::BodyDataBase&)> contacts = {});

}  // namespace labansim::monitor
