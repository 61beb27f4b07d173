#include "network/replay.hpp"

#include <map>
#include <tuple>

#include "actors/router.hpp"
#include "actors/step_name.hpp"
#include "messages/actor_name.hpp"
#include "messages/codec.hpp"

namespace labansim::network {
namespace {

using actors::RecordedMessage;
using messages::ActorId;

std::string place_text(const RecordedMessage& m) {
  return "cycle " + std::to_string(m.conversation.cycle) + " step " +
         std::string(actors::step_name(m.conversation.step)) + " slot " +
         std::to_string(m.conversation.slot) + " position " + std::to_string(m.position) + " " +
         messages::actor_name(m.from) + " -> " + messages::actor_name(m.to) + " " +
         std::string(messages::type_name(messages::decode(m.fields, m.type, nullptr).value()));
}

bool is_request(const messages::NetworkMessage& m) {
  return std::holds_alternative<messages::BeginCycle>(m) ||
         std::holds_alternative<messages::Execute>(m) ||
         std::holds_alternative<messages::AchieveContacts>(m) ||
         std::holds_alternative<messages::AttachContact>(m) ||
         std::holds_alternative<messages::Dispatch>(m) ||
         std::holds_alternative<messages::ProgressionStart>(m) ||
         std::holds_alternative<messages::Progress>(m) ||
         std::holds_alternative<messages::Balance>(m);
}

bool is_reply(const messages::NetworkMessage& m) {
  return std::holds_alternative<messages::CycleReport>(m) ||
         std::holds_alternative<messages::ExecuteDone>(m) ||
         std::holds_alternative<messages::ContactAck>(m) ||
         std::holds_alternative<messages::DispatchAck>(m) ||
         std::holds_alternative<messages::ProgressReport>(m) ||
         std::holds_alternative<messages::BalanceReport>(m);
}

// The reply that closes a conversation opened by `request` and changes nothing: a processor
// that stops playing its part reports itself dormant and done.
messages::NetworkMessage closing_reply(const messages::NetworkMessage& request) {
  if (std::holds_alternative<messages::BeginCycle>(request)) {
    messages::CycleReport r;
    r.dormant = true;
    return r;
  }
  if (std::holds_alternative<messages::AttachContact>(request)) return messages::ContactAck{};
  if (std::holds_alternative<messages::Dispatch>(request)) return messages::DispatchAck{};
  if (std::holds_alternative<messages::ProgressionStart>(request) ||
      std::holds_alternative<messages::Progress>(request))
    return messages::ProgressReport{};
  if (std::holds_alternative<messages::Balance>(request)) return messages::BalanceReport{};
  return messages::ExecuteDone{};
}

// A joint processor's or the progression processor's stand-in in a replay.
class StandIn {
 public:
  StandIn(actors::Router& router, ActorId self, const std::vector<ScriptedMessage>& script,
          const std::string& figure, std::optional<Divergence>& divergence)
      : router_(router), self_(self), script_(script), figure_(figure), divergence_(divergence) {}

  void run() {
    std::string scratch;
    for (const ScriptedMessage& s : script_) {
      if (divergence_) break;
      if (!s.taken) {
        auto m = messages::decode(s.message().fields, s.message().type, nullptr);
        if (is_reply(m.value())) open_.reset();
        router_.send(self_, s.message().to, s.message().conversation, std::move(m).value());
        continue;
      }
      actors::Letter l = router_.take(self_);
      // The first divergence of the run stays the one reported (another stand-in's may come
      // first: then this message, even a Stop, is the monitor's answer to a closing reply).
      if (!divergence_) divergence_ = compare(s.message(), recorded_of(*l, scratch), figure_);
      if (std::holds_alternative<messages::Stop>(l->message)) return;
      if (divergence_) return close(std::move(l));
      if (is_request(l->message)) open_.emplace(*l);
    }
    close(nullptr);
  }

 private:
  // Closes the open conversation, then answers every request with a closing reply until Stop.
  void close(actors::Letter pending) {
    if (pending && is_request(pending->message)) open_.emplace(*pending);
    if (open_) reply(*open_);
    open_.reset();
    for (;;) {
      actors::Letter l = router_.take(self_);
      if (std::holds_alternative<messages::Stop>(l->message)) return;
      if (!divergence_) {
        std::string scratch;
        const RecordedMessage computed = recorded_of(*l, scratch);
        divergence_ =
            Divergence{figure_,
                       computed.conversation,
                       computed.position,
                       computed.from,
                       computed.to,
                       std::string(messages::type_name(l->message)),
                       "",
                       "nothing (the record has no more messages to " + messages::actor_name(self_) + ")",
                       place_text(computed)};
      }
      if (is_request(l->message)) reply(*l);
    }
  }
  void reply(const actors::Envelope& request) {
    router_.send(self_, request.from, request.conversation, closing_reply(request.message));
  }

  actors::Router& router_;
  ActorId self_;
  const std::vector<ScriptedMessage>& script_;
  const std::string& figure_;
  std::optional<Divergence>& divergence_;
  std::optional<actors::Envelope> open_;
};

// Raised by the gate of a replayed actor at its first message that is not the record's.
struct Diverged {
  Divergence divergence;
};

// The routing point of one actor replayed alone: each message it sends is compared with the
// record's next one; then the messages the record has it take next are put in its mailbox.
class ActorGate final : public actors::Gate {
 public:
  ActorGate(actors::Router& router, ActorId self, const std::vector<ScriptedMessage>& script,
            const std::string& figure)
      : router_(router), self_(self), script_(script), figure_(figure) {}
  void hold(actors::Letter&& l) override {
    std::string scratch;
    RecordedMessage computed = recorded_of(*l, scratch);
    // Its place in its conversation, as the network's router would count it: after the
    // messages of that conversation delivered here and sent before.
    const auto key = std::tuple(computed.conversation.cycle, computed.conversation.step,
                                computed.conversation.slot);
    const auto seen = positions_.find(key);
    computed.position = seen == positions_.end() ? 0 : seen->second + 1;
    positions_[key] = computed.position;
    if (next_ == script_.size() || script_[next_].taken) {
      throw Diverged{Divergence{
          figure_, computed.conversation, computed.position, computed.from, computed.to,
          std::string(messages::type_name(l->message)), "",
          next_ == script_.size()
              ? "nothing (the record has no more messages from " + messages::actor_name(self_) + ")"
              : "it takes " + place_text(script_[next_].message()),
          place_text(computed)}};
    }
    if (auto d = compare(script_[next_].message(), computed, figure_)) throw Diverged{*d};
    ++next_;
    feed();
  }
  // Delivers the messages the record has the actor take before its next send.
  void feed() {
    for (; next_ < script_.size() && script_[next_].taken; ++next_) {
      const RecordedMessage m = script_[next_].message();
      actors::Letter l = router_.letter();
      l->from = m.from;
      l->to = m.to;
      l->conversation = m.conversation;
      l->position = m.position;
      l->message = messages::decode(m.fields, m.type, nullptr).value();
      positions_[std::tuple(m.conversation.cycle, m.conversation.step, m.conversation.slot)] =
          m.position;
      router_.deliver(std::move(l));
    }
  }
  bool done() const { return next_ == script_.size(); }

 private:
  actors::Router& router_;
  ActorId self_;
  const std::vector<ScriptedMessage>& script_;
  const std::string& figure_;
  std::size_t next_ = 0;
  std::map<std::tuple<std::uint64_t, actors::CycleStep, std::uint32_t>, std::uint32_t> positions_;
};

// One actor's messages, in the record's order, put into the actor's own order (ActorScripts).
std::vector<ScriptedMessage> in_own_order(std::vector<ScriptedMessage> script) {
  using Key = std::tuple<std::uint64_t, actors::CycleStep, std::uint32_t>;
  const auto key = [](const ScriptedMessage& s) {
    const auto& c = s.head.conversation;
    return Key{c.cycle, c.step, c.slot};
  };
  std::vector<std::size_t> takes;
  for (std::size_t i = 0; i < script.size(); ++i)
    if (script[i].taken) takes.push_back(i);
  std::stable_sort(takes.begin(), takes.end(), [&](std::size_t a, std::size_t b) {
    return script[a].head.receipt_order < script[b].head.receipt_order;
  });
  // Each send's anchor: the rank (in receipt order) of the take it follows, + 1 (0: none).
  std::vector<std::size_t> rank_of(script.size(), 0);
  std::map<Key, std::vector<std::size_t>> taken_in;  // conversation -> its takes, by position
  for (std::size_t r = 0; r < takes.size(); ++r) {
    rank_of[takes[r]] = r + 1;
    taken_in[key(script[takes[r]])].push_back(takes[r]);
  }
  std::vector<std::pair<std::size_t, std::size_t>> sends;  // (anchor, index in the record)
  std::size_t previous_take = 0;
  for (std::size_t i = 0; i < script.size(); ++i) {
    if (script[i].taken) {
      previous_take = rank_of[i];
      continue;
    }
    std::size_t anchor = previous_take;
    if (const auto c = taken_in.find(key(script[i])); c != taken_in.end()) {
      for (std::size_t t : c->second)
        if (script[t].head.position < script[i].head.position) anchor = rank_of[t];
    }
    sends.emplace_back(anchor, i);
  }
  std::stable_sort(sends.begin(), sends.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ScriptedMessage> out;
  out.reserve(script.size());
  std::size_t s = 0;
  for (std::size_t r = 0; r <= takes.size(); ++r) {
    if (r > 0) out.push_back(std::move(script[takes[r - 1]]));
    for (; s < sends.size() && sends[s].first == r; ++s)
      out.push_back(std::move(script[sends[s].second]));
  }
  return out;
}

}  // namespace

ActorScripts::ActorScripts() : scripts_(messages::kActorCount) {}

void ActorScripts::add(const RecordedMessage& m) {
  ++messages_;
  for (const bool taken : {false, true}) {
    if (taken && m.receipt_order == 0) continue;
    auto& s = scripts_[taken ? m.to : m.from];
    s.push_back(ScriptedMessage{m, std::string(m.fields), taken});
  }
}

void ActorScripts::finish() {
  for (auto& script : scripts_) script = in_own_order(std::move(script));
}

RecordedMessage recorded_of(const actors::Envelope& l, std::string& scratch) {
  scratch.clear();
  messages::encode(l.message, scratch);
  return RecordedMessage{
      l.conversation, l.position, l.from, l.to, static_cast<std::uint8_t>(l.message.index()), 0,
      scratch};
}

std::optional<Divergence> compare(const RecordedMessage& recorded, const RecordedMessage& computed,
                                  const std::string& figure) {
  Divergence d{
      figure, recorded.conversation, recorded.position, recorded.from, recorded.to, "", "", "", ""};
  const auto& a = recorded.conversation;
  const auto& b = computed.conversation;
  if (a.cycle != b.cycle || a.step != b.step || a.slot != b.slot || a.time != b.time ||
      recorded.position != computed.position || recorded.from != computed.from ||
      recorded.to != computed.to || recorded.type != computed.type) {
    d.type = std::string(
        messages::type_name(messages::decode(recorded.fields, recorded.type, nullptr).value()));
    d.recorded = place_text(recorded) + " at time " + messages::to_string(a.time);
    d.computed = place_text(computed) + " at time " + messages::to_string(b.time);
    return d;
  }
  if (recorded.fields == computed.fields) return std::nullopt;
  const auto r = messages::decode(recorded.fields, recorded.type, nullptr);
  const auto c = messages::decode(computed.fields, computed.type, nullptr);
  d.type = std::string(messages::type_name(r.value()));
  const auto rf = messages::field_texts(r.value()), cf = messages::field_texts(c.value());
  for (std::size_t i = 0; i < rf.size(); ++i) {
    if (rf[i].second == cf[i].second) continue;
    d.field = rf[i].first;
    d.recorded = rf[i].second;
    d.computed = cf[i].second;
    return d;
  }
  // Equal texts, different bits (e.g. -0 and 0): the whole message.
  d.field = "(bits)";
  messages::append_json(r.value(), d.recorded);
  messages::append_json(c.value(), d.computed);
  return d;
}

std::string describe(const Divergence& d) {
  std::string out =
      (d.figure.empty() ? std::string() : "figure " + d.figure + ", ") + "cycle " +
      std::to_string(d.conversation.cycle) + " (time " + messages::to_string(d.conversation.time) +
      "), step " + std::string(actors::step_name(d.conversation.step)) + ", slot " +
      std::to_string(d.conversation.slot) + ", position " + std::to_string(d.position) + ": " +
      messages::actor_name(d.from) + " -> " + messages::actor_name(d.to) + " " + d.type;
  if (!d.field.empty()) out += ": field " + d.field;
  return out + ": recorded " + d.recorded + ", computed " + d.computed;
}

ReplayResult replay(ScoreNetworks& networks, const std::vector<ActorScripts>& scripts,
                    SimulationOptions options) {
  ReplayResult result;
  std::vector<std::unique_ptr<StandIn>> stand_ins;
  for (std::size_t f = 0; f < networks.figures.size(); ++f) {
    FigureNetwork& net = *networks.figures[f];
    for (ActorId id : net.actor_ids()) {
      if (id == messages::kMonitor) continue;
      stand_ins.push_back(std::make_unique<StandIn>(net.router(), id, scripts.at(f).of(id),
                                                    net.name(), result.divergence));
      StandIn* s = stand_ins.back().get();
      net.replace_actor(id, [s] { s->run(); });
    }
  }
  options.threads = 1;
  result.run = run_networks(networks, options);
  return result;
}

std::optional<Divergence> replay_actor(ScoreNetworks& networks, std::size_t figure, ActorId id,
                                       const ActorScripts& script) {
  FigureNetwork& net = *networks.figures.at(figure);
  actors::Router router(messages::kActorCount, /*record=*/false, /*concurrent=*/false);
  ActorGate gate(router, id, script.of(id), net.name());
  router.set_gate(&gate);
  gate.feed();
  try {
    net.run_alone(id, router);
  } catch (const Diverged& d) {
    return d.divergence;
  }
  if (!gate.done()) {
    const RecordedMessage m = script.of(id).back().message();
    return Divergence{net.name(), m.conversation,  m.position,          m.from, m.to, "",
                      "",         "more messages", "the actor's return"};
  }
  return std::nullopt;
}

}  // namespace labansim::network
