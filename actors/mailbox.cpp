#include "actors/mailbox.hpp"

#include <algorithm>
#include <mutex>

namespace labansim::actors {

void Mailbox::put(Envelope&& e) {
  if (rings_.size() <= e.from) rings_.resize(e.from + 1u);
  Ring& r = rings_[e.from];
  if (r.size == r.slots.size()) {  // full: unroll into a ring twice the size
    const std::size_t n = std::max<std::size_t>(2, r.slots.size() * 2);
    std::vector<Envelope> slots(n);
    std::vector<std::uint64_t> stamps(n);
    for (std::size_t i = 0; i < r.size; ++i) {
      const std::size_t from = (r.head + i) % r.slots.size();
      slots[i] = std::move(r.slots[from]);
      stamps[i] = r.stamps[from];
    }
    r.slots = std::move(slots);
    r.stamps = std::move(stamps);
    r.head = 0;
  }
  const std::size_t at = (r.head + r.size) % r.slots.size();
  r.slots[at] = std::move(e);
  r.stamps[at] = arrivals_++;
  ++r.size;
}

Mailbox::Ring* Mailbox::holding(const std::optional<messages::ActorId>& from) {
  if (from) return *from < rings_.size() && rings_[*from].size > 0 ? &rings_[*from] : nullptr;
  Ring* oldest = nullptr;
  for (Ring& r : rings_) {
    if (r.size > 0 && (oldest == nullptr || r.stamps[r.head] < oldest->stamps[oldest->head]))
      oldest = &r;
  }
  return oldest;
}

void Mailbox::take(Ring& r, Envelope& into) {
  into = std::move(r.slots[r.head]);
  r.head = (r.head + 1) % r.slots.size();
  --r.size;
}

void Mailbox::push(Envelope&& e) {
  if (concurrent_) {
    {
      std::lock_guard<boost::fibers::mutex> lock(mutex_);
      put(std::move(e));
    }
    arrived_.notify_all();
    return;
  }
  const messages::ActorId from = e.from;
  put(std::move(e));
  if (waiting_ != nullptr && (!waiting_for_ || *waiting_for_ == from)) {
    boost::fibers::context* w = waiting_;
    waiting_ = nullptr;
    boost::fibers::context::active()->schedule(w);  // ready again, on this thread
  }
}

void Mailbox::pop(Envelope& into, std::optional<messages::ActorId> from) {
  if (concurrent_) {
    std::unique_lock<boost::fibers::mutex> lock(mutex_);
    Ring* r = nullptr;
    arrived_.wait(lock, [&] { return (r = holding(from)) != nullptr; });
    take(*r, into);
    return;
  }
  Ring* r = nullptr;
  while ((r = holding(from)) == nullptr) {
    waiting_ = boost::fibers::context::active();
    waiting_for_ = from;
    waiting_->suspend();  // until a push from the awaited sender schedules it
  }
  take(*r, into);
}

}  // namespace labansim::actors
