#include "actors/mailbox.hpp"

#include <algorithm>
#include <boost/fiber/scheduler.hpp>

namespace labansim::actors {

EnvelopePool::~EnvelopePool() {
  for (Envelope* e : free_) delete e;
}

Letter EnvelopePool::letter() {
  Envelope* e = nullptr;
  if (concurrent_) mutex_.lock();
  if (!free_.empty()) {
    e = free_.back();
    free_.pop_back();
  }
  if (concurrent_) mutex_.unlock();
  if (e == nullptr) e = new Envelope();
  return Letter(e, LetterReturn{this});
}

Letter EnvelopePool::letter_of(Envelope&& e) {
  Letter l = letter();
  l->from = e.from;
  l->to = e.to;
  l->conversation = e.conversation;
  l->position = e.position;
  l->message = std::move(e.message);
  return l;
}

void EnvelopePool::give_back(Envelope* e) {
  if (!concurrent_) {
    free_.push_back(e);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(e);
}

void Mailbox::put(Letter&& e) {
  if (rings_.size() <= e->from) rings_.resize(e->from + 1u);
  Ring& r = rings_[e->from];
  if (r.size == r.slots.size()) {  // full: unroll into a ring twice the size
    const std::size_t n = std::max<std::size_t>(2, r.slots.size() * 2);
    std::vector<Letter> slots(n);
    std::vector<std::uint64_t> stamps(n);
    for (std::size_t i = 0; i < r.size; ++i) {
      const std::size_t from = (r.head + i) & (r.slots.size() - 1);
      slots[i] = std::move(r.slots[from]);
      stamps[i] = r.stamps[from];
    }
    r.slots = std::move(slots);
    r.stamps = std::move(stamps);
    r.head = 0;
  }
  const std::size_t at = (r.head + r.size) & (r.slots.size() - 1);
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

Letter Mailbox::take(Ring& r) {
  Letter l = std::move(r.slots[r.head]);
  r.head = (r.head + 1) & (r.slots.size() - 1);
  --r.size;
  return l;
}

void Mailbox::push(Letter&& e) {
  if (concurrent_) {
    {
      std::lock_guard<boost::fibers::mutex> lock(mutex_);
      put(std::move(e));
    }
    arrived_.notify_all();
    return;
  }
  const messages::ActorId from = e->from;
  put(std::move(e));
  if (waiting_ != nullptr && (!waiting_for_ || *waiting_for_ == from)) {
    boost::fibers::context* w = waiting_;
    waiting_ = nullptr;
    // Ready again. Every fiber of a non-concurrent router runs on one thread, under one
    // scheduler: what context::schedule does for a context of its own scheduler.
    w->get_scheduler()->schedule(w);
  }
}

Letter Mailbox::pop(std::optional<messages::ActorId> from) {
  if (concurrent_) {
    std::unique_lock<boost::fibers::mutex> lock(mutex_);
    Ring* r = nullptr;
    arrived_.wait(lock, [&] { return (r = holding(from)) != nullptr; });
    return take(*r);
  }
  Ring* r = nullptr;
  while ((r = holding(from)) == nullptr) {
    waiting_ = boost::fibers::context::active();
    waiting_for_ = from;
    waiting_->suspend();  // until a push from the awaited sender schedules it
  }
  return take(*r);
}

}  // namespace labansim::actors
