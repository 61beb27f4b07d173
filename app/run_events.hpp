#pragma once
// The report's events of a run (§2.3: instructions started and finished, limits, collisions,
// contacts), as `labansim run` writes them into the report; `labansim serve` sends the same
// report (app/run_command.cpp defines it).
#include <vector>

#include "exporters/records.hpp"
#include "network/simulation.hpp"

namespace labansim::app {

/// Every event of `r`, in time order (a stable sort: figure order, then each figure's own).
std::vector<exporters::ReportEvent> events_of(const network::SimulationResult& r);

}  // namespace labansim::app
