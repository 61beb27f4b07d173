#include "monitor/progression_hooks.hpp"

namespace labansim::monitor {
namespace {

using messages::Rational;
using Step = actors::CycleStep;
using actors::slots::kFirst;

// §6: "the progression processor may dispatch any of these instructions to another joint
// processor": the monitor passes each on at once, in the same step (slots after the
// progression processor's own conversation).
void pass_on(Monitor& m, const std::vector<messages::Dispatch>& dispatches, actors::CycleStep step,
             const Rational& time) {
  std::uint32_t slot = actors::slots::kFirstDispatch;
  for (const auto& d : dispatches) {
    m.wake(d.processor);
    const auto ack = std::get<messages::DispatchAck>(
        m.converse(messages::processor_actor(d.processor), step, slot++, d));
    if (!ack.in_time) {
      m.note_events({{messages::InstructionEvent::Kind::limit,
                      0,
                      d.processor,
                      "dispatched",
                      "dispatched after its start time: it starts late",
                      {},
                      0}},
                    time);
    }
  }
}

void assimilate(Monitor& m, SupportLedger& ledger, const messages::ProgressReport& r,
                actors::CycleStep step, const Rational& time) {
  m.note_events(r.events, time);
  ledger.assimilate(r.contacts);
  pass_on(m, r.dispatches, step, time);
}

// Contacts made or broken by `time` go into the report.
void update(Monitor& m, SupportLedger& ledger, const Rational& time) {
  for (const auto& c : ledger.update(time)) m.note_contact(c);
}

}  // namespace

CycleHooks progression_hooks(std::shared_ptr<SupportLedger> ledger) {
  CycleHooks h;
  h.start = [ledger](Monitor& m, const Rational& time) {
    auto r = std::get<messages::ProgressReport>(
        m.converse(messages::kProgression, Step::start, kFirst, messages::ProgressionStart{time}));
    assimilate(m, *ledger, r, Step::start, time);
    update(m, *ledger, time);
  };
  h.begin = [](Monitor& m, const Rational& time, const Rational& elapsed) {
    // §2.3 step 2: the progression processor's slot follows the joint processors'.
    auto r = std::get<messages::CycleReport>(m.converse(messages::kProgression, Step::interrogate,
                                                        messages::kProgression,
                                                        messages::BeginCycle{time, elapsed}));
    m.note_events(r.events, time);
    return r.shortest_delay;
  };
  h.contacts = [ledger](Monitor& m, const Rational& time) { update(m, *ledger, time); };
  h.progression = [ledger](Monitor& m, const Rational& time, const Rational& interval) {
    auto r = std::get<messages::ProgressReport>(m.converse(
        messages::kProgression, Step::progression, kFirst, messages::Progress{time, interval}));
    assimilate(m, *ledger, r, Step::progression, time);
  };
  h.balance = [ledger](Monitor& m, const Rational& time, const Rational& interval) {
    const Rational end = time + interval;
    update(m, *ledger, end);
    messages::Balance b{end, ledger->supports(m.data_base())};
    auto r = std::get<messages::BalanceReport>(
        m.converse(messages::kProgression, Step::balance, kFirst, b));
    m.note_events(r.events, time);
  };
  h.supports = [ledger](Monitor& m, const Rational& time) {
    update(m, *ledger, time);
    return ledger->names(m.data_base());
  };
  h.support_points = [ledger](Monitor& m) { return ledger->supports(m.data_base()); };
  h.stop = [](Monitor& m) { m.converse_stop(messages::kProgression); };
  return h;
}

}  // namespace labansim::monitor
