#pragma once
// The one routing point of the network (§2.1: "all information exchanged among processors is
// transferred through a common monitor"): every message between actors passes `Router::send`,
// which records it (sequence, simulation time, sender, receiver, type, payload) and delivers it
// to the receiver's mailbox; the receiver takes it with `Router::take`, which records the
// receipt. The record is made deterministic by its key, not by arrival order: (cycle, step,
// slot, position within the slot's conversation, send before receipt). A slot is one conversation
// of the monitor with one processor (step 2: one slot per processor; step 4: one slot per priority
// group, in execution order); within a slot messages alternate strictly, so their order is fixed
// whatever the threads do.
//
// The record keeps every field of every message in the codec's binary form (messages/codec.hpp),
// cycle by cycle: the messages of a cycle are put in the key's order and handed to the record's
// sink (actors/record_sink.hpp) once two later cycles have begun (no conversation outlives its
// cycle), so that the router holds about two cycles of the record whatever the run's length.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "actors/mailbox.hpp"
#include "actors/record_sink.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// Holds the letters of a router between their send and their delivery, so that a test can
/// run a network one message at a time (network/stepping.hpp, after CAF's deterministic test
/// fixture). A letter the router hands to its gate is recorded; it reaches its receiver only
/// when the gate gives it to `Router::deliver`.
class Gate {
 public:
  virtual ~Gate() = default;
  virtual void hold(Letter&& l) = 0;
};

class Router {
 public:
  /// `actors` mailboxes (ids 0 .. actors-1); `record` keeps the message record; `concurrent`:
  /// actors run on more than one OS thread (the router's counters are then locked).
  Router(std::size_t actors, bool record, bool concurrent = true);

  /// A blank letter from the pool (every field to be set by the sender), for `send`.
  Letter letter() { return pool_.letter(); }
  /// Records a filled letter (its position in the conversation is assigned here) and delivers
  /// it to its receiver's mailbox.
  void send(Letter&& l);
  /// `m` (a NetworkMessage or one of its types) from `from` to `to` in `conversation`: put
  /// into a letter from the pool and sent.
  template <typename M>
  void send(messages::ActorId from, messages::ActorId to, const Conversation& conversation, M&& m) {
    Letter l = pool_.letter();
    l->from = from;
    l->to = to;
    l->conversation = conversation;
    fill(l->message, std::forward<M>(m));
    send(std::move(l));
  }
  /// From now on `send` hands every letter to `gate` (nullptr: delivers at once). The gate
  /// must outlive the router's use of it; only for a router of one thread.
  void set_gate(Gate* gate) { gate_ = gate; }
  /// Puts a letter the gate held into its receiver's mailbox.
  void deliver(Letter&& l) { mailboxes_[l->to]->push(std::move(l)); }
  /// The actor `self` waits in `take` for a letter that has not arrived (one thread only).
  bool waiting(messages::ActorId self) const { return mailboxes_[self]->owner_waiting(); }
  /// The next letter of `self`'s mailbox (waits for it), its receipt recorded: the oldest one
  /// from `from`, or from anyone. The receiver gives it back by dropping it, or replies in it.
  Letter take(messages::ActorId self, std::optional<messages::ActorId> from = std::nullopt);
  /// The record goes to `sink` too (set before the first message; the sink must outlive the
  /// router's use of it); `keep`: the router's own Record keeps it as well.
  void set_record_sink(RecordSink* sink, bool keep) {
    sink_ = sink;
    keep_ = keep;
  }
  /// Hands every message still held to the sink and finishes it (call when the actors are
  /// done); the router's own Record, moved out (empty when the record went to a sink).
  Record take_record();
  std::size_t message_count() const;

 private:
  struct Counter {
    std::uint64_t cycle = ~std::uint64_t{0};
    std::uint32_t next = 0;
  };

  std::uint32_t next_position(const Conversation& c) {
    // Within one (cycle, step, slot) messages strictly alternate, so counting them in arrival
    // order is deterministic; a counter is valid for the cycle it names.
    auto& step = counters_[std::min<std::size_t>(static_cast<std::size_t>(c.step), kSteps - 1)];
    if (step.size() <= c.slot) step.resize(c.slot + 1);
    Counter& k = step[c.slot];
    if (k.cycle != c.cycle) k = Counter{c.cycle, 0};
    return k.next++;
  }

  // Declared before the mailboxes, whose letters go back to it when they are destroyed.
  EnvelopePool pool_;
  std::vector<std::unique_ptr<Mailbox>> mailboxes_;
  bool record_;
  bool concurrent_;
  Gate* gate_ = nullptr;
  mutable std::mutex mutex_;
  // The record: the messages of the cycles not yet handed to the sink (each with its receipt
  // order once taken), their fields in `fields_`, their serials (ascending).
  void flush(std::uint64_t through);
  Record own_;
  RecordSink* sink_ = nullptr;
  bool keep_ = true;
  std::vector<RecordedMessage> pending_;
  std::vector<RecordedMessage> flushed_;
  std::vector<std::uint32_t> offsets_;  // of each pending message's fields in fields_
  std::string fields_;
  std::string spare_fields_;  // fields_'s next buffer, reused
  std::vector<std::uint64_t> serials_;
  std::uint64_t next_serial_ = 0;
  std::uint64_t newest_cycle_ = 0;
  std::uint64_t oldest_cycle_ = 0;
  // Next position per (step, slot), valid for the cycle it names.
  static constexpr std::size_t kSteps = 8;
  std::array<std::vector<Counter>, kSteps> counters_;
  // Messages taken so far, per actor.
  std::vector<std::uint64_t> taken_;
  std::uint64_t count_ = 0;
};

}  // namespace labansim::actors
