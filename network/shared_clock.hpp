#pragma once
// §2.3 the one clock of a whole run: each figure's monitor proposes its shortest delay at the
// end of step 2; when the last of them has proposed, the interval is the smallest proposal,
// cut at the next output frame time, so that every instruction begins and ends exactly on a
// cycle and frames come at the fixed rate. The agreement is the same whichever monitor
// arrives first, on whichever thread.
//
// Two levels, so that no fiber primitive is shared between OS threads (Boost.Fiber's mutex
// and condition variable spin on a spinlock when used across threads): the monitors of one
// thread meet at their thread's slot (a fiber mutex and condition variable of that thread
// only); the last of them to arrive carries the slot's best proposal to a std::barrier of the
// threads, which blocks its thread (every other fiber of the thread is waiting at the slot, so
// nothing else could run) and whose completion computes the agreement once.
#include <barrier>
#include <boost/fiber/condition_variable.hpp>
#include <boost/fiber/mutex.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "monitor/clock.hpp"

namespace labansim::network {

class SharedClock {
 public:
  /// Figure f's monitor runs on thread `thread_of[f]` (0 .. threads-1, as
  /// actors::run_fiber_groups places them); frames every `frame_step` time units from 0;
  /// `progress` (may be empty) is called with the new time of every agreed cycle, once, from
  /// the thread that completes the agreement.
  SharedClock(const std::vector<std::size_t>& thread_of, messages::Rational frame_step,
              std::function<void(const messages::Rational&)> progress);
  SharedClock(const SharedClock&) = delete;
  SharedClock& operator=(const SharedClock&) = delete;

  /// The clock as figure f's monitor sees it.
  monitor::Clock& clock_of(std::size_t figure) { return *ports_[figure]; }

 private:
  /// The monitors of one thread.
  struct Slot {
    std::size_t figures = 0;
    boost::fibers::mutex mutex;
    boost::fibers::condition_variable all;
    std::size_t arrived = 0;
    std::uint64_t generation = 0;
    std::optional<messages::Rational> best;  // of the slot's monitors this cycle
    monitor::ClockAgreement agreed;
  };
  class Port;
  struct Complete {
    SharedClock* clock;
    void operator()() noexcept { clock->complete(); }
  };

  monitor::ClockAgreement agree(Slot& slot, std::optional<messages::Rational> proposal);
  // The agreement from every slot's best proposal (the barrier's completion, or the one slot's).
  void complete();

  messages::Rational frame_step_;
  std::function<void(const messages::Rational&)> progress_;
  messages::Rational now_{0};
  messages::Rational next_frame_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::vector<std::unique_ptr<monitor::Clock>> ports_;
  std::unique_ptr<std::barrier<Complete>> threads_;  // null with one thread
  monitor::ClockAgreement last_;
};

}  // namespace labansim::network
