#pragma once
// What travels between actors, and the mailbox it waits in. A mailbox keeps one queue per
// sender, so that its owner can take the next message of one conversation partner while
// others wait: the monitor opens step 2's conversations with every processor at once and then
// serves them one at a time, in joint order (docs/architecture.md, "Step 2").
//
// A message travels in a letter: an envelope lent by the router's pool, filled in place by the
// sender, passed from queue to receiver by pointer and given back to the pool when the
// receiver is done with it (implementation choice, docs/performance.md "Fifth round": moving
// a 576-byte envelope into and out of every queue was most of a message's cost).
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

/// The conversation a message belongs to (its key without the position).
struct Conversation {
  messages::Rational time{0};
  std::uint64_t cycle = 0;
  /// §2.3 step of the cycle (1..6) the message belongs to.
  std::uint8_t phase = 0;
  /// The conversation slot (actors/router.hpp).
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
  Letter letter();
  /// A letter holding `e`.
  Letter letter_of(Envelope&& e);
  void give_back(Envelope* e);

 private:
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
  explicit Mailbox(bool concurrent) : concurrent_(concurrent) {}
  void push(Letter&& e);
  /// The oldest message from `from` (from anyone: nullopt), waiting until there is one.
  Letter pop(std::optional<messages::ActorId> from);

 private:
  // One sender's letters in arrival order: a ring (a power of two) that doubles when full.
  struct Ring {
    std::vector<Letter> slots;
    std::vector<std::uint64_t> stamps;  // arrival rank in the whole mailbox
    std::size_t head = 0;
    std::size_t size = 0;
  };

  void put(Letter&& e);
  // The ring holding the wanted message, nullptr if none is there yet.
  Ring* holding(const std::optional<messages::ActorId>& from);
  static Letter take(Ring& r);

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
