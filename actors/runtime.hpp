#pragma once
// The fiber runtime: every actor is a Boost.Fiber. With one thread the fibers share the
// calling thread under a worker-first algorithm (round_robin's order for the actors, the
// dispatcher when none is ready: runtime.cpp). With N threads:
// `run_fiber_groups` gives each group of actors (a figure's network) to one of N OS threads,
// where its fibers stay (the same algorithm on each thread), so that a message never crosses
// threads and only the clock, shared by the networks, synchronises them; `run_fibers` runs loose
// actors under the shared_work scheduler (fibers migrate between threads; idle threads sleep).
// Determinism does not depend on the scheduler: every exchange is a request and its reply
// through the monitor, and the record is ordered by its key (router.hpp).
#include <functional>
#include <vector>

namespace labansim::actors {

/// Runs `actors` (each the body of one fiber) to completion on `threads` OS threads
/// (1 = the calling thread only). Returns when every fiber has returned.
void run_fibers(const std::vector<std::function<void()>>& actors, int threads);

/// The thread of group `group` of `groups` under run_fiber_groups(…, threads).
std::size_t thread_of_group(std::size_t group, std::size_t groups, int threads);

/// Runs every group's actors to completion, group g on thread g mod min(threads, groups)
/// (1 = all on the calling thread). The fibers of one group never leave its thread.
void run_fiber_groups(const std::vector<std::vector<std::function<void()>>>& groups, int threads);

}  // namespace labansim::actors
