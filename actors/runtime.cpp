#include "actors/runtime.hpp"

#include <algorithm>
#include <boost/fiber/algo/round_robin.hpp>
#include <boost/fiber/algo/shared_work.hpp>
#include <boost/fiber/all.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <utility>

namespace labansim::actors {
namespace {

// Boost.Fiber's round_robin keeps the scheduler's dispatcher context in the ready queue like
// any fiber, so that the queue is never empty: with one fiber ready at a time (a request, then
// its reply) every other switch went through the dispatcher (its remote-ready, sleeper and
// terminated queues, and one more stack switch), about 28 of the 79 switches of a holds cycle
// (docs/performance.md, "Sixth round"). This order is round_robin's for the worker fibers; the
// dispatcher runs when no worker is ready, or after kDispatcherEvery worker turns in a row (so
// that wake-ups from other threads and sleepers are still taken in while workers keep busy).
// Which ready fiber runs first never changes what is computed (runtime.hpp).
class WorkersFirst final : public boost::fibers::algo::algorithm {
 public:
  void awakened(boost::fibers::context* ctx) noexcept override {
    if (ctx->is_context(boost::fibers::type::dispatcher_context)) {
      dispatcher_ = ctx;
      return;
    }
    ctx->ready_link(ready_);
  }
  boost::fibers::context* pick_next() noexcept override {
    if (!ready_.empty() && (dispatcher_ == nullptr || turns_ < kDispatcherEvery)) {
      boost::fibers::context* next = &ready_.front();
      ready_.pop_front();
      ++turns_;
      return next;
    }
    turns_ = 0;
    return std::exchange(dispatcher_, nullptr);
  }
  bool has_ready_fibers() const noexcept override {
    return !ready_.empty() || dispatcher_ != nullptr;
  }
  void suspend_until(std::chrono::steady_clock::time_point const& until) noexcept override {
    // As round_robin: sleep until notified or `until`.
    std::unique_lock<std::mutex> lock(mutex_);
    if (until == std::chrono::steady_clock::time_point::max()) {
      woken_.wait(lock, [&] { return notified_; });
    } else {
      woken_.wait_until(lock, until, [&] { return notified_; });
    }
    notified_ = false;
  }
  void notify() noexcept override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      notified_ = true;
    }
    woken_.notify_all();
  }

 private:
  static constexpr int kDispatcherEvery = 64;
  boost::fibers::scheduler::ready_queue_type ready_;
  boost::fibers::context* dispatcher_ = nullptr;
  int turns_ = 0;
  std::mutex mutex_;
  std::condition_variable woken_;
  bool notified_ = false;
};

// Installs WorkersFirst on the calling thread once (the benchmark runs many simulations on one
// thread; a thread that installed another algorithm keeps it).
void use_workers_first() {
  thread_local bool installed = false;
  if (installed) return;
  installed = true;
  boost::fibers::use_scheduling_algorithm<WorkersFirst>();
}

}  // namespace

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

namespace {

std::size_t thread_count(std::size_t groups, int threads) {
  return std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)),
                               std::max<std::size_t>(groups, 1));
}

}  // namespace

std::size_t thread_of_group(std::size_t group, std::size_t groups, int threads) {
  return group % thread_count(groups, threads);
}

void run_fiber_groups(const std::vector<std::vector<std::function<void()>>>& groups, int threads) {
  const std::size_t n = thread_count(groups.size(), threads);
  auto run_share = [&](std::size_t index) {
    use_workers_first();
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
