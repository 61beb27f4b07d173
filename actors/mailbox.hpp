#pragma once
// What travels between actors, and the mailbox it waits in. A mailbox keeps one queue per
// sender, so that its owner can take the next message of one conversation partner while
// others wait: the monitor opens step 2's conversations with every processor at once and then
// serves them one at a time, in joint order (docs/architecture.md, "Step 2").
#include <boost/fiber/condition_variable.hpp>
#include <boost/fiber/context.hpp>
#include <boost/fiber/mutex.hpp>
#include <cstdint>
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

/// An actor's mailbox. Blocks the receiving fiber, not the thread. When every actor of the
/// router runs on one thread (`concurrent` false), rings and the waiting fiber's context, with
/// no lock or atomic; otherwise the rings under a fiber mutex and condition variable.
class Mailbox {
 public:
  explicit Mailbox(bool concurrent) : concurrent_(concurrent) {}
  void push(Envelope&& e);
  /// The oldest message from `from` (from anyone: nullopt), waiting until there is one.
  void pop(Envelope& into, std::optional<messages::ActorId> from);

 private:
  // One sender's messages in arrival order: a ring that doubles when full.
  struct Ring {
    std::vector<Envelope> slots;
    std::vector<std::uint64_t> stamps;  // arrival rank in the whole mailbox
    std::size_t head = 0;
    std::size_t size = 0;
  };

  void put(Envelope&& e);
  // The ring holding the wanted message, nullptr if none is there yet.
  Ring* holding(const std::optional<messages::ActorId>& from);
  static void take(Ring& r, Envelope& into);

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
