#pragma once
// Where the routing point's record goes (actors/router.hpp): every message that passed the
// routing point, handed over cycle by cycle in the record's order, with its fields in the
// codec's binary form (messages/codec.hpp). `Record` keeps them in memory (tests, the stepping
// fixture, benchmarks); actors/record_file.hpp streams them to a record file.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "actors/mailbox.hpp"
#include "messages/network.hpp"

namespace labansim::actors {

/// One message of the record: its key (cycle, step, slot, position), time, ends, type, the
/// receiver's receipt, and its fields.
struct RecordedMessage {
  Conversation conversation;
  std::uint32_t position = 0;
  messages::ActorId from = 0;
  messages::ActorId to = 0;
  /// messages::NetworkMessage::index().
  std::uint8_t type = 0;
  /// The receiver's logical order when it took the message (from 1); 0: never taken.
  std::uint64_t receipt_order = 0;
  /// messages::encode of the message; valid during the sink's `write` call only.
  std::string_view fields;
};

/// Receives one figure's record. `write` gets, in the record's order, the messages of every
/// cycle up to `through` (inclusive) not given before: each cycle once, complete, in cycle
/// order; `finish` ends the record. Called from the figure's thread.
class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void write(std::span<const RecordedMessage> messages, std::uint64_t through) = 0;
  virtual void finish() {}
};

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
  /// The message's fields as a JSON object (messages::append_json).
  std::string payload;
  /// The receiver took the message from its mailbox: the rank of that receipt among
  /// everything the receiver took (its logical order, from 1), and the receipt's own rank in
  /// the record's order (sequences of sends and receipts interleave: a receipt follows its
  /// send). nullopt: never taken (e.g. a Stop to a processor that had already returned).
  std::optional<std::uint64_t> receipt_order;
  std::optional<std::uint64_t> receipt_sequence;
};

/// A figure's record in memory.
class Record final : public RecordSink {
 public:
  void write(std::span<const RecordedMessage> messages, std::uint64_t through) override;
  /// The record in its order, sequence numbers assigned, payloads formatted.
  std::vector<RecordEntry> entries() const;
  /// Sends recorded.
  std::size_t size() const { return messages_.size(); }
  /// Receipts recorded.
  std::size_t receipts() const { return receipts_; }
  /// Message k (its `fields` point into the record).
  RecordedMessage operator[](std::size_t k) const;

 private:
  struct Stored {
    RecordedMessage message;
    std::size_t offset = 0;
  };
  std::vector<Stored> messages_;
  std::string bytes_;
  std::size_t receipts_ = 0;
};

}  // namespace labansim::actors
