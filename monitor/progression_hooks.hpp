#pragma once
// The monitor's conversations with the progression processor (§2.3 steps 2, 3 and 5, §6):
// CycleHooks that send it BeginCycle, Progress and Balance and assimilate the contact
// instructions it generates in advance into the support ledger (monitor/support_ledger.hpp).
#include <memory>

#include "monitor/monitor.hpp"
#include "monitor/support_ledger.hpp"

namespace labansim::monitor {

/// The hooks for one figure's monitor; `ledger` is that figure's.
CycleHooks progression_hooks(std::shared_ptr<SupportLedger> ledger);

}  // namespace labansim::monitor
