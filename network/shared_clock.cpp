#include "network/shared_clock.hpp"

#include <algorithm>
#include <mutex>

namespace labansim::network {

using messages::Rational;

class SharedClock::Port final : public monitor::Clock {
 public:
  Port(SharedClock& clock, Slot& slot) : clock_(clock), slot_(slot) {}
  monitor::ClockAgreement agree(std::optional<Rational> proposal) override {
    return clock_.agree(slot_, std::move(proposal));
  }

 private:
  SharedClock& clock_;
  Slot& slot_;
};

SharedClock::SharedClock(const std::vector<std::size_t>& thread_of, Rational frame_step,
                         std::function<void(const Rational&)> progress)
    : frame_step_(frame_step), progress_(std::move(progress)), next_frame_(frame_step) {
  for (const std::size_t t : thread_of) {
    while (slots_.size() <= t) slots_.push_back(std::make_unique<Slot>());
    ++slots_[t]->figures;
  }
  for (const std::size_t t : thread_of) ports_.push_back(std::make_unique<Port>(*this, *slots_[t]));
  if (slots_.size() > 1) {
    threads_ = std::make_unique<std::barrier<Complete>>(static_cast<std::ptrdiff_t>(slots_.size()),
                                                        Complete{this});
  }
}

monitor::ClockAgreement SharedClock::agree(Slot& slot, std::optional<Rational> proposal) {
  std::unique_lock<boost::fibers::mutex> lock(slot.mutex);
  const std::uint64_t generation = slot.generation;
  if (proposal && (!slot.best || *proposal < *slot.best)) slot.best = proposal;
  if (++slot.arrived < slot.figures) {
    slot.all.wait(lock, [&] { return slot.generation != generation; });
    return slot.agreed;
  }
  // The slot's last monitor: the other threads' slots, then the agreement.
  if (threads_) {
    threads_->arrive_and_wait();
  } else {
    complete();
  }
  slot.agreed = last_;
  slot.arrived = 0;
  slot.best.reset();
  ++slot.generation;
  lock.unlock();
  slot.all.notify_all();
  return slot.agreed;
}

void SharedClock::complete() {
  // Every slot has its best proposal in place and waits: nothing else reads or writes them.
  std::optional<Rational> best;
  for (const auto& s : slots_) {
    if (s->best && (!best || *s->best < *best)) best = s->best;
  }
  monitor::ClockAgreement a;
  if (best) {
    const Rational to_frame = next_frame_ - now_;
    a.over = false;
    a.interval = std::min(*best, to_frame);
    now_ += a.interval;
    a.frame = now_ == next_frame_;
    if (a.frame) next_frame_ += frame_step_;
    if (progress_) progress_(now_);
  }
  last_ = a;
}

}  // namespace labansim::network
