#pragma once
// What travels between actors, and the mailbox it waits in. A mailbox keeps one queue per
// sender, so that its owner can take the next message of one conversation partner while
// others wait: the monitor opens step 2's conversations with every processor at once and then
// serves them one at a time, in joint order (docs/architecture.md, "Step 2").
//
// A message travels in a letter: an envelope lent by the router's pool, filled in place by the
// sender, passed from queue to receiver by pointer and given back to the pool when the
// receiver is done with it (implementation choice: an envelope is never copied or moved
// between queues; docs/performance.md "Fifth round").
#include <boost/fiber/condition_variable.hpp>
#include <boost/fiber/context.hpp>
#include <boost/fiber/mutex.hpp>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "messages/network.hpp"

namespace labansim::actors {

/// §2.3: the step of a simulation cycle a conversation belongs to, and the moments before the
/// first cycle and after the last; the first part of the record's order key after the cycle.
/// Step 6 (the pose for the graphic processor) sends no message.
enum class CycleStep : std::uint8_t {
  start = 0,        // before the first frame: the progression processor's stance (§2.4)
  contacts = 1,     // step 1: the contact processing's conversations (§5.2)
  interrogate = 2,  // step 2: every live processor fetches, interprets, reports its pairs
  progression = 3,  // step 3: the progression processor's support movements (§6)
  execute = 4,      // step 4: the pairs in priority order, then the contacts between figures
  balance = 5,      // step 5: balance (§6.2)
  stop = 6,         // after the last cycle: Stop to every processor
};

/// The slots of a step's conversations (the second part of the order key, actors/router.hpp).
namespace slots {
/// The progression processor's own conversation in the start and in steps 3 and 5; a Stop.
inline constexpr std::uint32_t kFirst = 0;
/// The dispatches the progression processor's reply carries, passed on in the same step, one
/// slot each from here (§6).
inline constexpr std::uint32_t kFirstDispatch = 1;
/// Step 1's conversations of the contact processing with delegates, one slot each from here.
inline constexpr std::uint32_t kFirstContact = 1000;
/// Step 4's conversations of the contact processing after the pairs, one slot each from here.
inline constexpr std::uint32_t kFirstAfterExecute = 2000;
}  // namespace slots

/// The conversation a message belongs to (its key without the position).
struct Conversation {
  messages::Rational time{0};
  std::uint64_t cycle = 0;
  /// The step of the cycle the message belongs to.
  CycleStep step = CycleStep::start;
  /// The conversation slot: in step 2 the processor's actor id, in step 4 the priority
  /// group's rank, elsewhere the `slots` above.
  std::uint32_t slot = 0;
};

/// A message with its routing data.
struct Envelope {
  messages::ActorId from = messages::kMonitor;
  messages::ActorId to = messages::kMonitor;
  Conversation conversation;
  /// Rank within the conversation, assigned by the router when it accepts the message.
  std::uint32_t position = 0;
  messages::NetworkMessage message;
  /// Its place among the messages the router recorded (recorded runs only): how its receipt
  /// finds it.
  std::uint64_t serial = 0;
};

/// `m` from `from` to `to` in `conversation`.
inline Envelope envelope_of(messages::ActorId from, messages::ActorId to,
                            const Conversation& conversation, messages::NetworkMessage m) {
  return Envelope{from, to, conversation, 0, std::move(m)};
}

class EnvelopePool;
/// Gives a letter's envelope back to its pool.
struct LetterReturn {
  EnvelopePool* pool = nullptr;
  void operator()(Envelope* e) const;
};
/// An envelope lent by a pool: owned by one actor (or one mailbox) at a time.
using Letter = std::unique_ptr<Envelope, LetterReturn>;

/// Envelopes for letters, reused: after the first cycles a message allocates nothing. An
/// envelope given back keeps its last message until it is filled again. The pool must outlive
/// its letters (the router declares it before its mailboxes).
class EnvelopePool {
 public:
  /// `concurrent`: letters are taken and given back on more than one OS thread.
  explicit EnvelopePool(bool concurrent) : concurrent_(concurrent) {}
  EnvelopePool(const EnvelopePool&) = delete;
  EnvelopePool& operator=(const EnvelopePool&) = delete;
  ~EnvelopePool();

  /// A letter whose envelope holds anything (the sender sets every field).
  Letter letter() {
    if (concurrent_ || free_.empty()) return letter_locked();
    Envelope* e = free_.back();
    free_.pop_back();
    return Letter(e, LetterReturn{this});
  }
  /// A letter holding `e`.
  Letter letter_of(Envelope&& e);
  void give_back(Envelope* e) {
    if (concurrent_) return give_back_locked(e);
    free_.push_back(e);
  }

 private:
  Letter letter_locked();
  void give_back_locked(Envelope* e);

  bool concurrent_;
  std::mutex mutex_;
  std::vector<Envelope*> free_;
};

inline void LetterReturn::operator()(Envelope* e) const { pool->give_back(e); }

/// Puts `m` into `slot`: assigned when the slot holds that type already, constructed otherwise.
template <typename M>
void fill(messages::NetworkMessage& slot, M&& m) {
  using T = std::decay_t<M>;
  if constexpr (std::is_same_v<T, messages::NetworkMessage>) {
    slot = std::forward<M>(m);
  } else if (T* held = std::get_if<T>(&slot)) {
    *held = std::forward<M>(m);
  } else {
    slot.template emplace<T>(std::forward<M>(m));
  }
}

/// An actor's mailbox. Blocks the receiving fiber, not the thread. When every actor of the
/// router runs on one thread (`concurrent` false), rings and the waiting fiber's context, with
/// no lock or atomic; otherwise the rings under a fiber mutex and condition variable.
class Mailbox {
 public:
  /// `senders`: the actor ids that will write to it are below this (rings made at once;
  /// another sender gets its ring when it first writes).
  explicit Mailbox(bool concurrent, std::size_t senders = 0)
      : concurrent_(concurrent), rings_(senders) {}
  void push(Letter&& e) {
    if (concurrent_) return push_locked(std::move(e));
    const messages::ActorId from = e->from;
    put(std::move(e));
    if (waiting_ != nullptr && (!waiting_for_ || *waiting_for_ == from)) wake();
  }
  /// Its owner waits in `pop` for a message that has not arrived (one thread only: with
  /// `concurrent` always false).
  bool owner_waiting() const { return waiting_ != nullptr; }
  /// The oldest message from `from` (from anyone: nullopt), waiting until there is one.
  Letter pop(std::optional<messages::ActorId> from) {
    if (concurrent_) return pop_locked(from);
    Ring* r = nullptr;
    while ((r = holding(from)) == nullptr) wait(from);
    return take(*r);
  }

 private:
  struct Slot {
    Letter letter;
    std::uint64_t stamp = 0;  // arrival rank in the whole mailbox
  };
  // One sender's letters in arrival order: a ring (a power of two) that doubles when full.
  struct Ring {
    std::vector<Slot> slots;
    std::size_t head = 0;
    std::size_t size = 0;
  };

  // The one-thread path is inline (a message's cost is mostly calls; docs/performance.md
  // "Sixth round"); growing, waiting and the locked path are not.
  void put(Letter&& e) {
    if (rings_.size() <= e->from) rings_.resize(e->from + 1u);
    Ring& r = rings_[e->from];
    if (r.size == r.slots.size()) grow(r);
    Slot& s = r.slots[(r.head + r.size) & (r.slots.size() - 1)];
    s.letter = std::move(e);
    s.stamp = arrivals_++;
    ++r.size;
  }
  // The ring holding the wanted message, nullptr if none is there yet.
  Ring* holding(const std::optional<messages::ActorId>& from) {
    if (from) return *from < rings_.size() && rings_[*from].size > 0 ? &rings_[*from] : nullptr;
    return oldest();
  }
  static Letter take(Ring& r) {
    Letter l = std::move(r.slots[r.head].letter);
    r.head = (r.head + 1) & (r.slots.size() - 1);
    --r.size;
    return l;
  }
  static void grow(Ring& r);
  Ring* oldest();
  void wake();
  void wait(const std::optional<messages::ActorId>& from);
  void push_locked(Letter&& e);
  Letter pop_locked(const std::optional<messages::ActorId>& from);

  bool concurrent_;
  std::vector<Ring> rings_;  // by sender id
  std::uint64_t arrivals_ = 0;
  // One thread: the owner's fiber while it waits, and for whom.
  boost::fibers::context* waiting_ = nullptr;
  std::optional<messages::ActorId> waiting_for_;
  // Several threads.
  boost::fibers::mutex mutex_;
  boost::fibers::condition_variable arrived_;
};

}  // namespace labansim::actors
