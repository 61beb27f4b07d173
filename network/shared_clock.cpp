#include "network/shared_clock.hpp"

#include <algorithm>
#include <mutex>

namespace labansim::network {

using messages::Rational;

SharedClock::SharedClock(std::size_t figures, Rational frame_step,
                         std::function<void(const Rational&)> progress)
    : figures_(figures),
      frame_step_(frame_step),
      progress_(std::move(progress)),
      next_frame_(frame_step) {}

monitor::ClockAgreement SharedClock::agree(std::optional<Rational> proposal) {
  std::unique_lock<boost::fibers::mutex> lock(mutex_);
  const std::uint64_t generation = generation_;
  if (proposal && (!best_ || *proposal < *best_)) best_ = proposal;
  if (++arrived_ == figures_) {
    monitor::ClockAgreement a;
    if (best_) {
      const Rational to_frame = next_frame_ - now_;
      a.over = false;
      a.interval = std::min(*best_, to_frame);
      now_ += a.interval;
      a.frame = now_ == next_frame_;
      if (a.frame) next_frame_ += frame_step_;
      if (progress_) progress_(now_);
    }
    last_ = a;
    arrived_ = 0;
    best_.reset();
    ++generation_;
    lock.unlock();
    all_.notify_all();
    return a;
  }
  all_.wait(lock, [&] { return generation_ != generation; });
  return last_;
}

}  // namespace labansim::network
