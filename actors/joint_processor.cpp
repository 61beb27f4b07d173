#include "actors/joint_processor.hpp"

#include "support/overloaded.hpp"

#include <algorithm>

#include "actors/contact_achievement.hpp"
#include "actors/message_body_port.hpp"

namespace labansim::actors {

// Boost 1.74's rational compared with a plain int recurses forever under C++20's rewritten
// comparison operators: always compare with a Rational.
const messages::Rational kZero(0);

namespace {

// §5.2.1: "a direction instruction is generated" for a contact: it only carries the contact
// block (the movement of the virtual contact point is the contact step).
class GeneratedContactState final : public ExecutionState {
 public:
  explicit GeneratedContactState(body::JointName fixed_end) : fixed_end_(fixed_end) {}
  body::JointName fixed_end() const override { return fixed_end_; }
  body::JointName augmented_scope_joint() const override { return fixed_end_; }
  int local_order() const override { return 7; }
  void step(const messages::Rational&, const messages::Rational&, BodyPort&,
            std::vector<messages::InstructionEvent>&) override {}

 private:
  body::JointName fixed_end_;
};

std::string describe_active(const messages::Instruction* i, const messages::Rational& d) {
  return i != nullptr ? messages::summary(*i)
                      : "direction " + messages::to_string(d) + " (generated for a contact)";
}

}  // namespace

messages::ActivePair JointProcessor::pair_of(const Active& a) const {
  return {a.id,
          joint_,
          a.state->fixed_end(),
          a.state->augmented_scope_joint(),
          static_cast<std::uint8_t>(a.state->local_order()),
          a.instruction != nullptr ? std::string(messages::kind_name(*a.instruction))
                                   : std::string("direction"),
          a.query_cross,
          a.query_joint};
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
  time_ = b.time;
  begun_ = true;
  if (b.elapsed > kZero) {
    counters_.advance(b.elapsed);
    for (Active& a : active_) a.remaining -= b.elapsed;
  }
  for (const Active& a : active_) {
    if (a.remaining <= kZero && a.instruction != nullptr) {
      report.events.push_back({messages::InstructionEvent::Kind::finished,
                               a.id,
                               joint_,
                               messages::summary(*a.instruction),
                               "",
                               {},
                               0});
    }
  }
  std::erase_if(active_, [](const Active& a) { return a.remaining <= kZero; });
  // §5.2.3: a block modifies its instruction until the instruction's end or `until`.
  std::erase_if(contacts_, [&](const Attached& c) {
    const bool alive = std::any_of(active_.begin(), active_.end(),
                                   [&](const Active& a) { return a.id == c.pair; });
    const auto end = c.block.until.value_or(c.block.at);
    return !alive || b.time >= end;
  });
  // §4.1: fetch and interpret at delay zero: the processor's own stream, then the substreams
  // dispatched to it (each opened exactly at its start time).
  fetch(counters_, false, port, report);
  for (Dispatched& d : dispatched_) {
    if (!d.opened) {
      if (d.start > b.time) continue;
      d.opened = true;
    } else if (b.elapsed > kZero && !d.counters->dormant()) {
      d.counters->advance(b.elapsed);
    }
    fetch(*d.counters, true, port, report);
  }
  // A dispatched substream whose counters are dormant and whose instruction has finished is
  // done with: dropped, so that neither memory nor the cycle's work grows with the score.
  std::erase_if(dispatched_, [&](const Dispatched& d) {
    return d.opened && d.counters->dormant() &&
           std::none_of(active_.begin(), active_.end(),
                        [&](const Active& a) { return a.instruction == d.instruction; });
  });
  for (Active& a : active_) {
    if (!a.state) continue;
    // What the next step asks first, for the monitor to answer with the Execute.
    const body::Reference* cross = a.state->step_query(a.query_joint);
    if (cross == nullptr) {
      a.query_source = nullptr;
      a.query_cross.reset();
    } else if (cross != a.query_source) {
      a.query_source = cross;
      a.query_cross = std::make_shared<const body::Reference>(*cross);
    }
    report.active.push_back(pair_of(a));
  }
  // The next time this processor needs the monitor: a counter's delay, an instruction's end or
  // the start of a dispatched substream.
  report.shortest_delay = counters_.shortest_delay();
  for (const Dispatched& d : dispatched_) {
    const auto delay = d.opened ? d.counters->shortest_delay()
                                : std::optional<messages::Rational>(d.start - b.time);
    if (delay && (!report.shortest_delay || *delay < *report.shortest_delay))
      report.shortest_delay = delay;
  }
  for (const Active& a : active_) {
    if (!report.shortest_delay || a.remaining < *report.shortest_delay)
      report.shortest_delay = a.remaining;
  }
  report.dormant = dormant();
  return report;
}

void JointProcessor::fetch(ProgramCounters& counters, bool dispatched, BodyPort& port,
                           messages::CycleReport& report) {
  for (const messages::Instruction* i : counters.fetch()) {
    Active a{next_id_++, i, messages::duration_of(*i), engine_->interpret(*i, joint_, port)};
    report.events.push_back({messages::InstructionEvent::Kind::started,
                             a.id,
                             joint_,
                             messages::summary(*i),
                             dispatched ? "dispatched by the progression processor" : "",
                             {},
                             0});
    if (a.remaining <= kZero) continue;  // a zero-duration instruction: interpreted, nothing to run
    active_.push_back(std::move(a));
  }
}

bool JointProcessor::dormant() const {
  if (!counters_.dormant() || !active_.empty()) return false;
  return std::all_of(dispatched_.begin(), dispatched_.end(),
                     [](const Dispatched& d) { return d.opened && d.counters->dormant(); });
}

messages::DispatchAck JointProcessor::accept(const messages::Dispatch& d) {
  // §4.1 `stream = sequence (substream, concurrency)`: the instruction is a substream of one.
  Dispatched in{d.start, std::make_unique<messages::Stream>(), nullptr, false, nullptr};
  in.stream->elements.push_back(messages::Substream{{d.instruction}});
  in.instruction = &std::get<messages::Substream>(in.stream->elements.back()).instructions.back();
  in.counters = std::make_unique<ProgramCounters>(*in.stream);
  dispatched_.push_back(std::move(in));
  // Arrived after this cycle's fetch at its start: it starts at the next cycle.
  return messages::DispatchAck{!begun_ || d.start > time_};
}

messages::ExecuteDone JointProcessor::execute(const messages::Execute& e, BodyPort& port) {
  messages::ExecuteDone done;
  // §4.3: pairs of one priority run in the processor's default order (the monitor sends them
  // sorted by it).
  for (std::uint32_t id : e.ids) {
    auto it =
        std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.id == id; });
    if (it == active_.end() || !it->state) continue;
    // The monitor's answer to the first pair's first query, if its step does begin with it.
    const bool answered = e.answer && id == e.ids.front() && it->query_source != nullptr;
    if (answered) port.expect(it->query_source, it->query_joint, &*e.answer);
    // §5.2.2 "the contact will modify the normal path of the joint": last cycle's contact
    // displacement is taken back before the instruction moves along its path again.
    for (Attached& c : contacts_) {
      if (c.pair != id || c.generated || !(time_ < c.block.at) || glm::length(c.applied) == 0.0)
        continue;
      StepReport undo;
      const body::Vec3 p = contact_point(port, c.block.contact);
      move_contact_point(port, joint_, contact_chain(port.rooting(), *it->state, joint_),
                         c.block.contact, p - c.applied, undo);
      c.applied = body::Vec3(0.0);
    }
    std::vector<messages::InstructionEvent> events;
    it->state->step(e.interval, it->remaining, port, events);
    if (answered) port.expect(nullptr, joint_, nullptr);
    for (auto& ev : events) {
      ev.id = id;
      ev.processor = joint_;
      if (ev.instruction.empty()) ev.instruction = describe_active(it->instruction, it->remaining);
      done.events.push_back(std::move(ev));
    }
    // §5.2.2: "The joint is moved according to the direction destination ...; then the
    // following additional steps are performed".
    run_contacts(*it, e.interval, false, port, done);
  }
  return done;
}

void JointProcessor::run_contacts(const Active& a, const messages::Rational& interval,
                                  bool other_figure, BodyPort& port, messages::ExecuteDone& done,
                                  const std::vector<std::uint32_t>* turn, bool further) {
  // §5.2.2: "If a single direction sign has more than one modifying contact block, the
  // movement of the contact point is the vector average of the set of contributing contact
  // displacements": blocks of one contact sign are computed first, then moved once.
  std::vector<Attached*> mine;
  for (Attached& c : contacts_) {
    if (c.pair != a.id) continue;
    if (turn != nullptr ? std::find(turn->begin(), turn->end(), c.block.block) == turn->end()
                        : c.block.other_figure != other_figure)
      continue;
    mine.push_back(&c);
  }
  for (std::size_t i = 0; i < mine.size();) {
    std::size_t j = i + 1;
    while (j < mine.size() && mine[j]->block.sign == mine[i]->block.sign &&
           mine[i]->block.sign != 0)
      ++j;
    StepReport report;
    body::Vec3 sum(0.0);
    for (std::size_t k = i; k < j; ++k) {
      Attached& c = *mine[k];
      ContactCycle cycle{time_ + interval, interval, std::nullopt, turn != nullptr && further};
      if (c.generated) cycle.generated_remaining = a.remaining;
      done.contacts.push_back(contact_step(port, joint_, a.state->fixed_end(),
                                           contact_chain(port.rooting(), *a.state, joint_), c.block,
                                           cycle, report, j - i == 1));
      const body::Vec3 d = done.contacts.back().displacement;
      sum += d;
      if (j - i == 1 && !c.generated && cycle.end < c.block.at) c.applied += d;
    }
    if (j - i > 1) {
      const body::Vec3 average = sum / static_cast<double>(j - i);
      const body::Vec3 p = contact_point(port, mine[i]->block.contact);
      move_contact_point(port, joint_, contact_chain(port.rooting(), *a.state, joint_),
                         mine[i]->block.contact, p + average, report);
      // Taken back before the next step by the first block of the sign alone.
      if (!mine[i]->generated && time_ + interval < mine[i]->block.at) mine[i]->applied += average;
    }
    for (const auto& hit : report.limits) {
      done.events.push_back({messages::InstructionEvent::Kind::limit, a.id, joint_,
                             describe_active(a.instruction, a.remaining),
                             "contact: " + describe(hit), hit, report.residual});
    }
    i = j;
  }
}

messages::ContactAck JointProcessor::attach(const messages::AttachContact& in) {
  messages::ContactAck ack;
  std::erase_if(contacts_, [&](const Attached& c) {
    return c.block.block == in.block && c.block.place == in.place;
  });
  Attached c{in, in.pair, in.pair == 0};
  if (c.generated) {
    Active a{next_id_++, nullptr, in.generated,
             std::make_unique<GeneratedContactState>(in.fixed_end)};
    c.pair = a.id;
    ack.pair = pair_of(a);
    active_.push_back(std::move(a));
  } else {
    const auto it = std::find_if(active_.begin(), active_.end(),
                                 [&](const Active& a) { return a.id == in.pair && a.state; });
    if (it == active_.end()) return ack;
    ack.pair = pair_of(*it);
  }
  contacts_.push_back(std::move(c));
  return ack;
}

messages::ExecuteDone JointProcessor::achieve_other_figures(const messages::AchieveContacts& e,
                                                            BodyPort& port) {
  messages::ExecuteDone done;
  for (const Active& a : active_) {
    if (a.state)
      run_contacts(a, e.interval, true, port, done, e.blocks.empty() ? nullptr : &e.blocks, e.turn);
  }
  return done;
}

messages::NetworkMessage JointProcessor::handle(const messages::NetworkMessage& in,
                                                BodyPort& port) {
  if (const auto* b = std::get_if<messages::BeginCycle>(&in)) return begin_cycle(*b, port);
  if (const auto* e = std::get_if<messages::Execute>(&in)) return execute(*e, port);
  if (const auto* a = std::get_if<messages::AttachContact>(&in)) return attach(*a);
  if (const auto* a = std::get_if<messages::AchieveContacts>(&in))
    return achieve_other_figures(*a, port);
  if (const auto* d = std::get_if<messages::Dispatch>(&in)) return accept(*d);
  return messages::Stop{};
}

void JointProcessor::run(Router& router) {
  MessageBodyPort port(router, id(), messages::kMonitor);
  for (;;) {
    Letter in = router.take(id(), messages::kMonitor);
    if (std::holds_alternative<messages::Stop>(in->message)) return;
    port.set_context(*in);
    // The reply goes back in the request's own letter, in the same conversation; the two
    // messages of every cycle straight into it, the rest through handle.
    if (const auto* b = std::get_if<messages::BeginCycle>(&in->message)) {
      fill(in->message, begin_cycle(*b, port));
    } else if (const auto* e = std::get_if<messages::Execute>(&in->message)) {
      fill(in->message, execute(*e, port));
    } else {
      fill(in->message, handle(in->message, port));
    }
    in->to = in->from;
    in->from = id();
    router.send(std::move(in));
  }
}

}  // namespace labansim::actors
