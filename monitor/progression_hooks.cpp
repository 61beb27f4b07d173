#include "monitor/progression_hooks.hpp"

namespace labansim::monitor {
namespace {

using messages::Rational;

void assimilate(Monitor& m, SupportLedger& ledger, const messages::ProgressReport& r,
                const Rational& time) {
  m.note_events(r.events, time);
  ledger.assimilate(r.contacts);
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
        m.converse(messages::kProgression, 0, 0, messages::ProgressionStart{time}));
    assimilate(m, *ledger, r, time);
    update(m, *ledger, time);
  };
  h.begin = [](Monitor& m, const Rational& time, const Rational& elapsed) {
    // §2.3 step 2: the progression processor's slot follows the joint processors'.
    auto r = std::get<messages::CycleReport>(m.converse(
        messages::kProgression, 2, messages::kProgression, messages::BeginCycle{time, elapsed}));
    m.note_events(r.events, time);
    return r.shortest_delay;
  };
  h.contacts = [ledger](Monitor& m, const Rational& time) { update(m, *ledger, time); };
  h.progression = [ledger](Monitor& m, const Rational& time, const Rational& interval) {
    auto r = std::get<messages::ProgressReport>(
        m.converse(messages::kProgression, 3, 0, messages::Progress{time, interval}));
    assimilate(m, *ledger, r, time);
  };
  h.balance = [ledger](Monitor& m, const Rational& time, const Rational& interval) {
    const Rational end = time + interval;
    update(m, *ledger, end);
    messages::Balance b{end, ledger->supports(m.data_base())};
    auto r = std::get<messages::BalanceReport>(m.converse(messages::kProgression, 5, 0, b));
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
