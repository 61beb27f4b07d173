#pragma once
// Replays of a record (docs/record.md "Replay"): the whole network with the monitor computing
// and every other actor a stand-in that says what the record says it said, or one actor alone
// fed from the record; either stops at the first message that differs from the record's.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "actors/record_sink.hpp"
#include "network/simulation.hpp"

namespace labansim::network {

/// One recorded message, owning its fields.
struct ScriptedMessage {
  /// The message, its `fields` left empty: message() has them.
  actors::RecordedMessage head;
  std::string fields;
  /// The actor took it (else: the actor sent it).
  bool taken = false;
  actors::RecordedMessage message() const {
    actors::RecordedMessage m = head;
    m.fields = fields;
    return m;
  }
};

/// One figure's record by actor: what each actor sent and took, in its own order. An actor
/// took its messages in their receipt order (which may differ from the record's key order: a
/// contact's AttachContact of step 1 can be taken after the cycle's BeginCycle of step 2); each
/// message it sent follows the last message of the same conversation it took before it (the one
/// it answers), or, opening a conversation, the message it took just before it in the record's
/// order.
class ActorScripts {
 public:
  ActorScripts();
  /// Appends a message of the record (in the record's order).
  void add(const actors::RecordedMessage& m);
  /// Puts every actor's messages into its own order (above); call once, after the last add.
  void finish();
  const std::vector<ScriptedMessage>& of(messages::ActorId id) const { return scripts_[id]; }
  std::size_t messages() const { return messages_; }

 private:
  std::vector<std::vector<ScriptedMessage>> scripts_;
  std::size_t messages_ = 0;
};

/// Where a run parts from its record: the message, the field and both values.
struct Divergence {
  std::string figure;
  actors::Conversation conversation;
  std::uint32_t position = 0;
  messages::ActorId from = 0;
  messages::ActorId to = 0;
  std::string type;
  /// The field that differs ("" when the message's place, ends or type differ), the recorded
  /// value and the computed one (JSON text, or the place, ends and type).
  std::string field;
  std::string recorded;
  std::string computed;
};
/// The divergence of a computed message from the recorded one (nullopt: the same message).
std::optional<Divergence> compare(const actors::RecordedMessage& recorded,
                                  const actors::RecordedMessage& computed,
                                  const std::string& figure);
/// The message of `l` as the record has it, its fields encoded into `scratch`.
actors::RecordedMessage recorded_of(const actors::Envelope& l, std::string& scratch);
/// "cycle C (time T), step S, slot K, position P: FROM -> TO TYPE: field F: recorded R,
/// computed C".
std::string describe(const Divergence& d);

/// What a replay found.
struct ReplayResult {
  SimulationResult run;
  std::optional<Divergence> divergence;
};
/// Runs `networks` with every joint processor and progression processor replaced by a stand-in
/// that plays `scripts[figure]` (one thread): the monitor decides and computes, and every
/// message it sends a stand-in is compared with the record's; after the first difference the
/// stand-ins only close their conversations (the run ends at once, the result is not to be
/// written).
ReplayResult replay(ScoreNetworks& networks, const std::vector<ActorScripts>& scripts,
                    SimulationOptions options);
/// Runs actor `id` of figure `figure` alone on the calling thread, no other fiber: its inbox
/// fed from `script` (every message it took, in order), each message it sends compared with
/// the record's. nullopt: its whole outbox was the record's.
std::optional<Divergence> replay_actor(ScoreNetworks& networks, std::size_t figure,
                                       messages::ActorId id, const ActorScripts& script);

}  // namespace labansim::network
