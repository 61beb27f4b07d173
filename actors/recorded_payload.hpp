#pragma once
// What the routing point keeps of a message's payload: a compact typed copy of the fields
// `messages::payload_json` prints, taken when the message is sent and given back to
// payload_json as a message when the record is read (after the run), so that no text is made
// while the network runs. Message types without a compact form here are formatted at once.
#include <cstdint>
#include <string>
#include <vector>

#include "messages/network.hpp"

namespace labansim::actors {

/// Lists of ids the entries share, so that an entry holds no allocation of its own.
struct RecordedLists {
  std::vector<std::uint32_t> ids;
  /// Payloads of the types without a compact form, formatted when sent.
  std::vector<std::string> texts;
};

struct RecordedPayload {
  /// messages::NetworkMessage::index() of the message.
  std::uint8_t type = 0;
  /// Query / Mutation kind.
  std::uint8_t kind = 0;
  /// Query joint and segment; Mutation joint and other.
  std::uint8_t first = 0;
  std::uint8_t second = 0;
  /// CycleReport dormant; MutationReply completed; Execute has an answer (its position in
  /// `vector`); whether `r1` is set (CycleReport delay).
  bool flag = false;
  bool has_r1 = false;
  /// CycleReport active ids / Execute ids (a range of RecordedLists::ids); ExecuteDone: the
  /// number of events; a type without a compact form: its text in RecordedLists::texts.
  std::uint32_t list_begin = 0;
  std::uint32_t list_size = 0;
  /// BeginCycle time and elapsed; Execute interval; CycleReport shortest delay.
  messages::Rational r1{0};
  messages::Rational r2{0};
  /// QueryReply and Mutation vector; Execute answer's position.
  body::Vec3 vector{0.0};
  /// Mutation amount; MutationReply residual.
  double amount = 0;
  /// A type with no compact form: its payload_json was taken at once.
  bool formatted = false;
};

/// The compact form of `m`; ids go to `lists`.
RecordedPayload recorded_payload(const messages::NetworkMessage& m, RecordedLists& lists);
/// messages::type_name of the recorded message.
std::string_view recorded_type(const RecordedPayload& p);
/// messages::payload_json of the recorded message, byte for byte.
std::string recorded_json(const RecordedPayload& p, const RecordedLists& lists);

}  // namespace labansim::actors
