#include "progression/progression_processor.hpp"

#include <algorithm>
#include <iterator>

#include "actors/message_body_port.hpp"
#include "progression/plan_queries.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);
// §3.2 the directions a held foot joint may not move in.
const std::vector<Vec3> kHeld = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};

JointName agent_joint(const messages::Agent& a) {
  const auto* j = std::get_if<JointName>(&a);
  return j ? *j : JointName::center_of_gravity;
}

}  // namespace

ProgressionProcessor::ProgressionProcessor(const messages::ProgressionStream& stream,
                                           ProgressionOptions options)
    : context_(stream, options) {
  // Each instruction's counters are made when it opens (begin_cycle) and dropped when they
  // are dormant; its action is read in place (the stream outlives the processor).
  std::vector<Rational> starts;
  for (const auto& pi : context_.stream.instructions) starts.push_back(pi.start);
  opening_ = DueCursor(starts);
  // §6.1 a generated contact is issued at the start of the last support sign that begins
  // before it (plan_queries.hpp).
  std::vector<Rational> issues;
  for (const auto& c : context_.plan.contacts) issues.push_back(issue_time(context_.plan, c.at));
  issuing_ = DueCursor(std::move(issues));
  // The times the processor needs a cycle boundary at: an instruction's start or end, a
  // generated contact, the end of a swing, the phases of a position shape (§6.1); the
  // counters' delays come on top.
  std::vector<Rational> times = std::move(starts);
  for (const auto& sg : context_.plan.signs) times.push_back(sg.end);
  for (const auto& [i, t] : context_.whole_body) times.push_back(t + messages::duration_of(*i));
  for (const auto& pv : context_.pivots) times.push_back(pv.start + pv.sign->duration);
  for (const auto& h : context_.hip_twists)
    times.push_back(h.start + messages::duration_of(*h.sign));
  for (const auto& c : context_.plan.contacts) times.push_back(c.at);
  for (const auto& sw : context_.plan.swings) times.push_back(sw.swing_end);
  positions_.times(times);
  boundaries_ = TimeSet(std::move(times));
}

std::vector<messages::GeneratedContact> ProgressionProcessor::due_contacts(const Rational& t) {
  // §6.1 "generates contact instructions for the monitor in advance": each at the start of
  // the last support sign that begins before it (so §2.4's two contacts for the right foot go
  // out at time 0, with the first instruction).
  std::vector<messages::GeneratedContact> out;
  for (const std::size_t i : issuing_.take(t)) out.push_back(context_.plan.contacts[i]);
  return out;
}

messages::CycleReport ProgressionProcessor::begin_cycle(const messages::BeginCycle& b) {
  messages::CycleReport report;
  context_.now = b.time;
  // §6: "each substream of a concurrency has an associated program counter with the same
  // semantics as that of a joint processor": the counters open at their instruction's start
  // (not advanced in that cycle), the live ones advance; a dormant counter stays dormant.
  const std::vector<std::size_t> opened = opening_.take(b.time);
  std::vector<std::size_t> live;
  live.reserve(live_.size() + opened.size());
  for (const std::size_t i : live_) {
    if (b.elapsed > kZero) counters_.at(i).advance(b.elapsed);
  }
  std::merge(live_.begin(), live_.end(), opened.begin(), opened.end(), std::back_inserter(live));
  live_.clear();
  for (const std::size_t i : opened) counters_.emplace(i, context_.stream.instructions[i].action);
  for (const std::size_t i : live) {
    auto& c = counters_.at(i);
    const JointName agent = agent_joint(context_.stream.instructions[i].agent);
    for (const messages::Instruction* in : c.fetch()) {
      report.events.push_back({messages::InstructionEvent::Kind::started,
                               next_id_++,
                               agent,
                               messages::summary(*in),
                               "",
                               {},
                               0});
    }
    if (!c.dormant())
      live_.push_back(i);
    else
      counters_.erase(i);
  }
  // The next time the processor needs a cycle boundary (the constructor's times), and the
  // counters' delays.
  if (const auto next = boundaries_.after(b.time)) report.shortest_delay = *next - b.time;
  for (const std::size_t i : live_) {
    const auto d = counters_.at(i).shortest_delay();
    if (d && (!report.shortest_delay || *d < *report.shortest_delay)) report.shortest_delay = d;
  }
  report.dormant = dormant();
  return report;
}

bool ProgressionProcessor::dormant() const { return opening_.done() && live_.empty(); }

messages::ProgressReport ProgressionProcessor::progress(const messages::Progress& p,
                                                        actors::BodyPort& port) {
  measure(port);
  messages::ProgressReport report;
  const Rational t = p.time;
  const Rational t1 = p.time + p.interval;
  forget_finished(registers_, t);
  free_feet(port);
  // What begins or ends at t: the shape paths laid, the position shapes read, the turns the
  // feet's processors made kept, the landings, the active support sign.
  paths_.lay(t, port);
  positions_.check(t, report.events);
  pass_on_.adopt_turns(t, port);
  if (steps_.land_due(t, port)) support_.stop_steering();
  jumps_.land_due(t);
  support_.update(t, port);
  // §6: in advance, the swings the active sign implies and the instructions passed on; then
  // the swings that lift now.
  dispatch_.dispatch_due(t, port, report.dispatches, registers_.interpreted);
  pass_on_.due(t1, report.dispatches, registers_.interpreted);
  for (const std::size_t i : dispatch_.begin_due(t)) begin_swing(context_.plan.swings[i], port);
  // The body's orientation and level over the cycle.
  turns_.turn(t, p.interval, port);
  turns_.pivot(t, p.interval, port);
  hip_twists_.twist(t, p.interval, port, report.events);
  paths_.follow(t, t1, port, support_.active());
  levels_.update(t, t1);
  std::vector<messages::GeneratedContact> kneel_contacts;
  move_body(t, t1, port, report.events, kneel_contacts);
  hold_feet(port);
  report.contacts = due_contacts(t);
  const std::vector<messages::GeneratedContact> position = positions_.take_contacts();
  report.contacts.insert(report.contacts.end(), position.begin(), position.end());
  report.contacts.insert(report.contacts.end(), kneel_contacts.begin(), kneel_contacts.end());
  // The events of the report are numbered in the order they were found.
  for (auto& e : report.events) e.id = next_id_++;
  context_.now = t1;
  return report;
}

void ProgressionProcessor::move_body(const Rational& t, const Rational& t1, actors::BodyPort& port,
                                     std::vector<messages::InstructionEvent>& events,
                                     std::vector<messages::GeneratedContact>& kneel_contacts) {
  // One movement governs the cycle, the first of: a kneel, a flight, the active support sign
  // (and the supporting foot's pivot under a shape path), a position shape; else the swings
  // this processor moves are moved with the planted legs.
  if (kneels_.kneel(t, t1, port, kneel_contacts)) return;
  if (jumps_.flying(t)) {
    const Ballistic b = jumps_.ballistic(t1);
    support_.settle(t1, b.centre, JointName::center_hip, b.hip, port);
    jumps_.fly_feet(b.done, port);
    return;
  }
  if (support_.active()) {
    support_.move_along(t1, port);
    turns_.pivot_under_path(t1, port);
    return;
  }
  if (positions_.assume(t, t1, port, events, !jumps_.flight() && !support_.active())) return;
  if (!steps_.swinging().empty()) steps_.place_feet(t1, port);
}

void ProgressionProcessor::free_feet(actors::BodyPort& port) {
  for (const auto& [ankle, f] : stance_.feet()) {
    port.forbid(f.leg.ankle, {});
    port.forbid(f.leg.toe, {});
  }
}

void ProgressionProcessor::hold_feet(actors::BodyPort& port) {
  // §3.2: the forbidden register keeps a supporting joint where it is for the rest of the cycle
  // (§5.1: "a supporting joint ... cannot be moved with respect to the point of support").
  for (const auto& [ankle, f] : stance_.feet()) {
    // A foot that its processor turns this cycle (a dispatched facing or revolution, §6.1) is
    // left free for it.
    if (!f.planted || pass_on_.turns_foot(ankle, context_.now)) continue;
    port.forbid(f.leg.ankle, kHeld);
    port.forbid(f.leg.toe, kHeld);
  }
}

void ProgressionProcessor::begin_swing(const Swing& s, actors::BodyPort& port) {
  stance_.lift(s.joint);
  if (s.kind == Between::jump) {
    jumps_.take_off(s, port);
    return;
  }
  // The swing was planned in advance (swing_dispatch.hpp): dispatched to the leg's processors,
  // whose foot it is until it lands, or moved by this processor (steps.hpp).
  const std::size_t i = static_cast<std::size_t>(&s - context_.plan.swings.data());
  if (const auto sw = dispatch_.take_planned(i)) steps_.begin(s.joint, *sw, port);
}

messages::NetworkMessage ProgressionProcessor::handle(const messages::NetworkMessage& in,
                                                      actors::BodyPort& inner) {
  // The feet's forbidden registers go out only when a primitive needs them or the message is
  // answered, and only where they changed (actors/forbid_buffer.hpp).
  actors::ForbidBuffer port(inner, forbidden_sent_);
  messages::NetworkMessage out = messages::Stop{};
  if (const auto* s = std::get_if<messages::ProgressionStart>(&in)) out = start(*s, port);
  if (const auto* b = std::get_if<messages::BeginCycle>(&in)) out = begin_cycle(*b);
  if (const auto* p = std::get_if<messages::Progress>(&in)) out = progress(*p, port);
  if (const auto* b = std::get_if<messages::Balance>(&in)) out = balance(*b, port);
  port.flush();
  return out;
}

void ProgressionProcessor::run(actors::Router& router) {
  actors::MessageBodyPort port(router, id(), messages::kMonitor);
  for (;;) {
    actors::Letter in = router.take(id(), messages::kMonitor);
    if (std::holds_alternative<messages::Stop>(in->message)) return;
    port.set_context(*in);
    // The reply goes back in the request's own letter, in the same conversation.
    actors::fill(in->message, handle(in->message, port));
    in->to = in->from;
    in->from = id();
    router.send(std::move(in));
  }
}

}  // namespace labansim::progression
