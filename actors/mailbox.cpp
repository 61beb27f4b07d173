#include "actors/mailbox.hpp"

#include <algorithm>
#include <boost/fiber/scheduler.hpp>

namespace labansim::actors {

EnvelopePool::~EnvelopePool() {
  for (Envelope* e : free_) delete e;
}

Letter EnvelopePool::letter_locked() {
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

void EnvelopePool::give_back_locked(Envelope* e) {
  std::lock_guard<std::mutex> lock(mutex_);
  free_.push_back(e);
}

void Mailbox::grow(Ring& r) {
  // Full: unroll into a ring twice the size.
  const std::size_t n = std::max<std::size_t>(2, r.slots.size() * 2);
  std::vector<Slot> slots(n);
  for (std::size_t i = 0; i < r.size; ++i)
    slots[i] = std::move(r.slots[(r.head + i) & (r.slots.size() - 1)]);
  r.slots = std::move(slots);
  r.head = 0;
}

Mailbox::Ring* Mailbox::oldest() {
  Ring* oldest = nullptr;
  for (Ring& r : rings_) {
    if (r.size > 0 &&
        (oldest == nullptr || r.slots[r.head].stamp < oldest->slots[oldest->head].stamp))
      oldest = &r;
  }
  return oldest;
}

void Mailbox::wake() {
  boost::fibers::context* w = waiting_;
  waiting_ = nullptr;
  // Ready again. Every fiber of a non-concurrent router runs on one thread, under one
  // scheduler: what context::schedule does for a context of its own scheduler.
  w->get_scheduler()->schedule(w);
}

void Mailbox::wait(const std::optional<messages::ActorId>& from) {
  waiting_ = boost::fibers::context::active();
  waiting_for_ = from;
  waiting_->suspend();  // until a push from the awaited sender schedules it
}

void Mailbox::push_locked(Letter&& e) {
  {
    std::lock_guard<boost::fibers::mutex> lock(mutex_);
    put(std::move(e));
  }
  arrived_.notify_all();
}

Letter Mailbox::pop_locked(const std::optional<messages::ActorId>& from) {
  std::unique_lock<boost::fibers::mutex> lock(mutex_);
  Ring* r = nullptr;
  arrived_.wait(lock, [&] { return (r = holding(from)) != nullptr; });
  return take(*r);
}

}  // namespace labansim::actors
