#pragma once
// §2.3 the one clock of a whole run: each figure's monitor proposes its shortest delay at the
// end of step 2; when the last of them has proposed, the interval is the smallest proposal,
// cut at the next output frame time, so that every instruction begins and ends exactly on a
// cycle and frames come at the fixed rate. A fiber barrier: the agreement is the same
// whichever monitor arrives first, on whichever thread.
#include <boost/fiber/condition_variable.hpp>
#include <boost/fiber/mutex.hpp>
#include <cstdint>
#include <functional>
#include <optional>

#include "monitor/clock.hpp"

namespace labansim::network {

class SharedClock final : public monitor::Clock {
 public:
  /// `figures` monitors agree each cycle; frames every `frame_step` time units from 0;
  /// `progress` (may be empty) is called with the new time of every agreed cycle, from the
  /// fiber that completes the agreement, under the clock's lock.
  SharedClock(std::size_t figures, messages::Rational frame_step,
              std::function<void(const messages::Rational&)> progress);

  monitor::ClockAgreement agree(std::optional<messages::Rational> proposal) override;

 private:
  std::size_t figures_;
  messages::Rational frame_step_;
  std::function<void(const messages::Rational&)> progress_;
  messages::Rational now_{0};
  messages::Rational next_frame_;
  boost::fibers::mutex mutex_;
  boost::fibers::condition_variable all_;
  std::size_t arrived_ = 0;
  std::uint64_t generation_ = 0;
  std::optional<messages::Rational> best_;
  monitor::ClockAgreement last_;
};

}  // namespace labansim::network
