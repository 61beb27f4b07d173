#include "actors/runtime.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <boost/fiber/all.hpp>
#include <string>

namespace labansim::actors {
namespace {

// run_fiber_groups' scheduling algorithm (WorkersFirst) runs ready actors first come, first
// served, as round_robin does: three fibers that yield after each step interleave in order.
TEST(Runtime, ReadyActorsRunInTheOrderTheyBecameReady) {
  std::string trace;
  std::vector<std::function<void()>> group;
  for (char c : std::string("abc")) {
    group.push_back([c, &trace] {
      for (int i = 0; i < 3; ++i) {
        trace.push_back(c);
        boost::this_fiber::yield();
      }
    });
  }
  run_fiber_groups({group}, 1);
  EXPECT_EQ(trace, "abcabcabc");
}

// The dispatcher (which takes in wake-ups from other threads) runs only when no actor is ready,
// or after a bounded number of actor turns: a thread whose actors never stop being ready still
// sees a fiber woken from another thread. Here thread A's `spinner` yields until `waiter`
// (also on A) has been woken by thread B; if the dispatcher never ran on A the test would hang.
TEST(Runtime, AWakeUpFromAnotherThreadReachesABusyThread) {
  boost::fibers::mutex mutex;
  boost::fibers::condition_variable_any cv;
  bool signalled = false;
  std::atomic<bool> waiting{false}, woken{false};
  std::atomic<long> spins{0};
  std::vector<std::function<void()>> a{[&] {  // waiter
                                         std::unique_lock<boost::fibers::mutex> lock(mutex);
                                         waiting = true;
                                         cv.wait(lock, [&] { return signalled; });
                                         woken = true;
                                       },
                                       [&] {  // spinner: always ready
                                         while (!woken) {
                                           ++spins;
                                           boost::this_fiber::yield();
                                         }
                                       }};
  std::vector<std::function<void()>> b{[&] {
    while (!waiting) boost::this_fiber::yield();
    {
      std::unique_lock<boost::fibers::mutex> lock(mutex);
      signalled = true;
    }
    cv.notify_all();
  }};
  run_fiber_groups({a, b}, 2);
  EXPECT_TRUE(woken);
  EXPECT_GT(spins.load(), 0);
}

}  // namespace
}  // namespace labansim::actors
