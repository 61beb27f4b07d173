#include "actors/joint_processor.hpp"

#include "support/overloaded.hpp"

#include <algorithm>

#include "actors/message_body_port.hpp"

namespace labansim::actors {

// Boost 1.74's rational compared with a plain int recurses forever under C++20's rewritten
// comparison operators: always compare with a Rational.
const messages::Rational kZero(0);

namespace {

std::string rational_text(const messages::Rational& r) {
  return r.denominator() == 1
             ? std::to_string(r.numerator())
             : std::to_string(r.numerator()) + "/" + std::to_string(r.denominator());
}

}  // namespace

std::string kind_of(const messages::Instruction& i) {
  return std::visit(
      Overloaded{[](const messages::DirectionSign&) { return std::string("direction"); },
                 [](const messages::RevolutionSign&) { return std::string("revolution"); },
                 [](const messages::FacingSign&) { return std::string("facing"); },
                 [](const messages::ShapeDescription&) { return std::string("shape"); },
                 [](const messages::NullInstruction&) { return std::string("null"); }},
      i);
}

std::string describe(const messages::Instruction& i) {
  return kind_of(i) + " " + rational_text(messages::duration_of(i));
}

JointProcessor::JointProcessor(body::JointName joint, const messages::Stream& stream,
                               std::shared_ptr<InstructionEngine> engine)
    : joint_(joint),
      counters_(stream),
      engine_(std::move(engine)),
      // Pair ids are unique in the network: the processor's actor id in the top byte.
      next_id_((static_cast<std::uint32_t>(messages::processor_actor(joint)) << 24) + 1) {}

messages::CycleReport JointProcessor::begin_cycle(const messages::BeginCycle& b, BodyPort& port) {
  messages::CycleReport report;
  // The previous interval has passed: counters and active instructions move on; those whose
  // duration is used up are deleted (§4.2 "delete instruction; (it's completed)").
  if (b.elapsed > kZero) {
    counters_.advance(b.elapsed);
    for (Active& a : active_) a.remaining -= b.elapsed;
  }
  for (const Active& a : active_) {
    if (a.remaining <= kZero) {
      report.events.push_back({messages::InstructionEvent::Kind::finished,
                               a.id,
                               joint_,
                               describe(*a.instruction),
                               "",
                               {},
                               0});
    }
  }
  std::erase_if(active_, [](const Active& a) { return a.remaining <= kZero; });
  // §4.1: fetch and interpret at delay zero.
  for (const messages::Instruction* i : counters_.fetch()) {
    Active a{next_id_++, i, messages::duration_of(*i), engine_->interpret(*i, joint_, port)};
    report.events.push_back(
        {messages::InstructionEvent::Kind::started, a.id, joint_, describe(*i), "", {}, 0});
    if (a.remaining <= kZero) continue;  // a zero-duration instruction: interpreted, nothing to run
    active_.push_back(std::move(a));
  }
  for (const Active& a : active_) {
    if (!a.state) continue;
    report.active.push_back({a.id, joint_, a.state->fixed_end(), a.state->augmented_scope_joint(),
                             static_cast<std::uint8_t>(a.state->local_order()),
                             kind_of(*a.instruction)});
  }
  // The next time this processor needs the monitor: a counter's delay or an instruction's end.
  report.shortest_delay = counters_.shortest_delay();
  for (const Active& a : active_) {
    if (!report.shortest_delay || a.remaining < *report.shortest_delay)
      report.shortest_delay = a.remaining;
  }
  report.dormant = dormant();
  return report;
}

messages::ExecuteDone JointProcessor::execute(const messages::Execute& e, BodyPort& port) {
  messages::ExecuteDone done;
  // §4.3: pairs of one priority run in the processor's default order (the monitor sends them
  // sorted by it).
  for (std::uint32_t id : e.ids) {
    auto it =
        std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.id == id; });
    if (it == active_.end() || !it->state) continue;
    std::vector<messages::InstructionEvent> events;
    it->state->step(e.interval, it->remaining, port, events);
    for (auto& ev : events) {
      ev.id = id;
      ev.processor = joint_;
      if (ev.instruction.empty()) ev.instruction = describe(*it->instruction);
      done.events.push_back(std::move(ev));
    }
  }
  return done;
}

messages::NetworkMessage JointProcessor::handle(const messages::NetworkMessage& in,
                                                BodyPort& port) {
  if (const auto* b = std::get_if<messages::BeginCycle>(&in)) return begin_cycle(*b, port);
  if (const auto* e = std::get_if<messages::Execute>(&in)) return execute(*e, port);
  return messages::Stop{};
}

void JointProcessor::run(Router& router) {
  MessageBodyPort port(router, id(), messages::kMonitor);
  Envelope in;
  for (;;) {
    router.receive(id(), in);
    if (std::holds_alternative<messages::Stop>(in.message)) return;
    port.set_context(in);
    router.send(envelope_of(id(), in.from, in.conversation, handle(in.message, port)));
  }
}

}  // namespace labansim::actors
