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
// The record keeps compact typed entries (recorded_payload.hpp); payloads are formatted as
// JSON only when `record()` is asked for, after the run.
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "actors/mailbox.hpp"
#include "actors/recorded_payload.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// One recorded message, formatted.
struct RecordEntry {
  std::uint64_t sequence = 0;  // rank in the deterministic order, from 1
  messages::Rational time{0};
  std::uint64_t cycle = 0;
  CycleStep step = CycleStep::start;
  std::uint32_t slot = 0;
  std::uint32_t position = 0;  // within the slot
  messages::ActorId from = 0;
  messages::ActorId to = 0;
  std::string type;
  std::string payload;
  /// The receiver took the message from its mailbox: the rank of that receipt among
  /// everything the receiver took (its logical order, from 1), and the receipt's own rank in
  /// the record's order (sequences of sends and receipts interleave: a receipt follows its
  /// send). nullopt: never taken (e.g. a Stop to a processor that had already returned).
  std::optional<std::uint64_t> receipt_order;
  std::optional<std::uint64_t> receipt_sequence;
};

/// An append-only sequence in fixed chunks: growing it never copies what it holds (a vector
/// of the record's size doubled and copied tens of megabytes, most of recording's cost).
template <typename T>
class Chunked {
 public:
  Chunked() = default;
  Chunked(Chunked&&) noexcept = default;
  Chunked& operator=(Chunked&&) noexcept = default;
  Chunked(const Chunked& other) { *this = other; }
  Chunked& operator=(const Chunked& other) {
    if (this == &other) return *this;
    chunks_.clear();
    size_ = 0;
    for (std::size_t i = 0; i < other.size(); ++i) push_back(T(other[i]));
    return *this;
  }
  void push_back(T&& t) {
    if (size_ % kChunk == 0) chunks_.push_back(std::make_unique<T[]>(kChunk));
    chunks_.back()[size_ % kChunk] = std::move(t);
    ++size_;
  }
  const T& operator[](std::size_t i) const { return chunks_[i / kChunk][i % kChunk]; }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kChunk = 4096;
  std::vector<std::unique_ptr<T[]>> chunks_;
  std::size_t size_ = 0;
};

/// The routing point's record: compact typed entries of every send and every receipt,
/// formatted only when `entries()` is asked for.
class Record {
 public:
  /// The record in its deterministic order, sequence numbers assigned, payloads formatted.
  std::vector<RecordEntry> entries() const;
  /// Sends recorded.
  std::size_t size() const { return sent_.size(); }
  /// Receipts recorded.
  std::size_t receipts() const { return received_.size(); }

 private:
  friend class Router;
  struct Sent {
    Conversation conversation;
    std::uint32_t position = 0;
    messages::ActorId from = 0;
    messages::ActorId to = 0;
    RecordedPayload payload;
  };
  struct Received {
    std::uint64_t cycle = 0;
    CycleStep step = CycleStep::start;
    std::uint32_t slot = 0;
    std::uint32_t position = 0;
    std::uint64_t order = 0;  // the receiver's logical order
  };
  Chunked<Sent> sent_;
  Chunked<Received> received_;
  RecordedLists lists_;
};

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
  /// The record so far, moved out (call when the actors are done).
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
  Record record_data_;
  // Next position per (step, slot), valid for the cycle it names.
  static constexpr std::size_t kSteps = 8;
  std::array<std::vector<Counter>, kSteps> counters_;
  // Messages taken so far, per actor.
  std::vector<std::uint64_t> taken_;
  std::uint64_t count_ = 0;
};

}  // namespace labansim::actors
