#include "actors/runtime.hpp"

#include <algorithm>
#include <boost/fiber/algo/round_robin.hpp>
#include <boost/fiber/algo/shared_work.hpp>
#include <boost/fiber/all.hpp>
#include <thread>

namespace labansim::actors {

void run_fibers(const std::vector<std::function<void()>>& actors, int threads) {
  if (threads <= 1) {
    std::vector<boost::fibers::fiber> fibers;
    for (const auto& a : actors) fibers.emplace_back(a);
    for (auto& f : fibers) f.join();
    return;
  }
  // After the work_sharing example of Boost.Fiber's documentation, on fresh threads (a
  // thread's scheduler can be chosen only once): every thread installs the shared_work
  // scheduler; thread 0 launches the actor fibers and joins them; the others lend their time
  // until all are done.
  boost::fibers::mutex mutex;
  boost::fibers::condition_variable_any done;
  bool finished = false;
  boost::fibers::barrier ready(static_cast<std::size_t>(threads));
  auto body = [&](int index) {
    // suspend = true: a thread with no ready fiber sleeps on a condition variable instead of
    // spinning (the spinning thread took the core from the thread with work).
    boost::fibers::use_scheduling_algorithm<boost::fibers::algo::shared_work>(true);
    ready.wait();
    if (index == 0) {
      std::vector<boost::fibers::fiber> fibers;
      for (const auto& a : actors) fibers.emplace_back(a);
      for (auto& f : fibers) f.join();
      {
        std::unique_lock<boost::fibers::mutex> lock(mutex);
        finished = true;
      }
      done.notify_all();
    } else {
      std::unique_lock<boost::fibers::mutex> lock(mutex);
      done.wait(lock, [&] { return finished; });
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(body, i);
  for (auto& t : pool) t.join();
}

void run_fiber_groups(const std::vector<std::vector<std::function<void()>>>& groups, int threads) {
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)),
                                              std::max<std::size_t>(groups.size(), 1));
  auto run_share = [&](std::size_t index) {
    std::vector<boost::fibers::fiber> fibers;
    for (std::size_t g = index; g < groups.size(); g += n)
      for (const auto& a : groups[g]) fibers.emplace_back(a);
    for (auto& f : fibers) f.join();
  };
  if (n <= 1) {
    run_share(0);
    return;
  }
  // Fresh threads (each with its own round_robin scheduler): a fiber joins only fibers of its
  // own thread; the clock's fiber mutex and condition variable work across threads.
  std::vector<std::thread> pool;
  for (std::size_t i = 0; i < n; ++i) pool.emplace_back(run_share, i);
  for (auto& t : pool) t.join();
}

}  // namespace labansim::actors
