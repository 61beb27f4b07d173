#include "monitor/monitor.hpp"

#include <algorithm>

#include "actors/body_port.hpp"
#include "monitor/contact_processor.hpp"

#include "actors/log.hpp"

namespace labansim::monitor {

using messages::NetworkMessage;
using messages::Rational;

namespace {

// a < b, exactly; delays of one cycle mostly share a denominator (boost::rational's operator<
// runs a continued-fraction comparison every time).
bool earlier(const Rational& a, const Rational& b) {
  if (a.denominator() == b.denominator()) return a.numerator() < b.numerator();
  return a < b;
}

}  // namespace

Monitor::Monitor(std::string figure, body::BodyDataBase db, std::vector<body::JointName> processors,
                 actors::Router& router, Scheduler scheduler, CycleHooks hooks)
    : figure_(std::move(figure)),
      db_(std::move(db)),
      live_(std::move(processors)),
      router_(router),
      scheduler_(std::move(scheduler)),
      hooks_(std::move(hooks)) {
  std::sort(live_.begin(), live_.end());
}

void Monitor::answer(const NetworkMessage& request, actors::Envelope& reply) {
  using Q = messages::Query::Kind;
  if (const auto* q = std::get_if<messages::Query>(&request)) {
    // The reply is built in the letter that carries it (a fresh QueryReply each time).
    messages::QueryReply& r = reply.message.emplace<messages::QueryReply>();
    switch (q->kind) {
      case Q::position:
        r.vector = db_.position(q->joint);
        break;
      case Q::cross:
        r.matrix = db_.cross(q->segment);
        break;
      case Q::resolve:
        r.frame = body::resolve(*q->reference, db_);
        break;
      case Q::segment:
        r.segment = std::make_shared<const body::Segment>(db_.segment(q->segment));
        break;
      case Q::rooting:  // the root goes with every reply
        break;
      case Q::relation: {
        const auto rel = db_.relation_of(db_.pose(), q->segment);
        r.vector = rel.direction;
        r.twist = rel.twist;
        break;
      }
      case Q::resolve_with_position:
        r.frame = body::resolve(*q->reference, db_);
        r.vector = db_.position(q->joint);
        break;
      case Q::point:
        r.vector = db_.point_on(q->segment, q->local);
        break;
      case Q::snapshot:
        r.snapshot = std::make_shared<const body::BodyDataBase>(db_);
        break;
    }
    r.root = db_.rooting().root();
    return;
  }
  const auto& m = std::get<messages::Mutation>(request);
  messages::MutationReply& r = reply.message.emplace<messages::MutationReply>();
  // §3.3: the monitor applies the primitives, one at a time, in its schedule (a sequence's
  // in its order).
  actors::apply_mutation(db_, m, r);
  r.root = db_.rooting().root();
}

void Monitor::step_answer(const body::Reference& cross, body::JointName joint,
                          messages::StepAnswer& a) {
  // What answer() gives a resolve_with_position query, computed in the same order.
  const auto frame = body::resolve(cross, db_);
  a.resolved = frame.has_value();
  if (frame) {
    a.origin = frame->origin;
    a.axes = frame->axes;
  } else {
    a.origin = body::Vec3(0.0);
    a.axes = body::Mat3(1.0);
  }
  a.position = db_.position(joint);
  a.root = db_.rooting().root();
}

actors::Letter Monitor::serve_until_reply(messages::ActorId from) {
  for (;;) {
    actors::Letter in = router_.take(messages::kMonitor, from);
    const NetworkMessage& m = in->message;
    const bool request = std::holds_alternative<messages::Query>(m) ||
                         std::holds_alternative<messages::Mutation>(m) ||
                         std::holds_alternative<messages::ContactQuery>(m);
    if (!request) return in;
    actors::Letter reply = router_.letter();
    reply->from = messages::kMonitor;
    reply->to = in->from;
    reply->conversation = in->conversation;
    if (const auto* cq = std::get_if<messages::ContactQuery>(&m)) {
      actors::fill(reply->message, contacts_ != nullptr
                                       ? contacts_->answer(*this, *cq)
                                       : NetworkMessage(messages::ContactPoint{cq->from, true}));
    } else {
      answer(m, *reply);
    }
    in.reset();  // the request's envelope back to the pool
    router_.send(std::move(reply));
  }
}

messages::NetworkMessage Monitor::converse(body::JointName processor, actors::CycleStep step,
                                           messages::NetworkMessage m) {
  const auto id = messages::processor_actor(processor);
  // A dormant processor given an instruction (a generated one, §5.2.1) is live again.
  const auto at = std::lower_bound(live_.begin(), live_.end(), processor);
  if (at == live_.end() || *at != processor) live_.insert(at, processor);
  send(id, step, slot_++, std::move(m));
  return std::move(serve_until_reply(id)->message);
}

NetworkMessage Monitor::converse(messages::ActorId to, actors::CycleStep step, std::uint32_t slot,
                                 NetworkMessage m) {
  send(to, step, slot, std::move(m));
  return std::move(serve_until_reply(to)->message);
}

void Monitor::wake(body::JointName processor) {
  const auto at = std::lower_bound(live_.begin(), live_.end(), processor);
  if (at == live_.end() || *at != processor) live_.insert(at, processor);
}

void Monitor::converse_stop(messages::ActorId to) {
  send(to, actors::CycleStep::stop, actors::slots::kFirst, messages::Stop{});
}

void Monitor::note(const std::vector<messages::InstructionEvent>& events, const Rational& time) {
  for (const auto& e : events) {
    events_.push_back({time, e});
    if (e.kind == messages::InstructionEvent::Kind::limit &&
        actors::log::enabled(actors::log::Level::debug))
      actors::log::write(actors::log::Level::debug,
                         figure_ + ": " + messages::to_string(time) + ": limit of " +
                             std::string(body::name(e.processor)) + " " + e.instruction + ": " +
                             e.detail + " (left " + std::to_string(e.residual) + ")");
  }
}

std::optional<Rational> Monitor::begin_cycle(const Rational& time, const Rational& elapsed) {
  ++cycle_;
  time_ = time;
  db_.begin_cycle();
  pairs_.clear();
  std::optional<Rational> shortest;
  still_live_.clear();
  // §2.3 step 2: one conversation per processor (slot = actor id), all opened at once so that
  // the processors fetch and interpret side by side, then served one at a time in joint
  // order: what each is told is what the sequential order would tell it, whatever the threads.
  for (body::JointName j : live_) {
    const auto id = messages::processor_actor(j);
    send(id, actors::CycleStep::interrogate, id, messages::BeginCycle{time, elapsed});
  }
  for (body::JointName j : live_) {
    const actors::Letter reply = serve_until_reply(messages::processor_actor(j));
    auto& report = std::get<messages::CycleReport>(reply->message);
    note(report.events, time);
    for (auto& p : report.active) pairs_.push_back(std::move(p));
    if (report.shortest_delay && (!shortest || earlier(*report.shortest_delay, *shortest))) {
      shortest = report.shortest_delay;
    }
    if (!report.dormant) still_live_.push_back(j);
  }
  live_.swap(still_live_);
  if (hooks_.begin) {
    const auto d = hooks_.begin(*this, time, elapsed);
    if (d && (!shortest || earlier(*d, *shortest))) shortest = d;
  }
  return shortest;
}

void Monitor::run_cycle(const Rational& interval, bool frame) {
  slot_ = actors::slots::kFirstContact;
  if (hooks_.contacts) hooks_.contacts(*this, time_);  // step 1
  auto order = scheduler_(pairs_, db_);                // step 2, second half
  if (!order.empty() && !order.front().empty()) {
    const std::uint32_t first = order.front().front();
    for (const auto& p : pairs_) {
      if (p.id != first) continue;
      first_actors_.push_back({time_, p.processor});
      break;
    }
  }
  // MOVE's plans live for one step (body/data_base.hpp begin_step).
  db_.begin_step();
  if (hooks_.progression) hooks_.progression(*this, time_, interval);  // step 3
  db_.begin_step();
  execute(order, interval);  // step 4
  slot_ = actors::slots::kFirstAfterExecute;
  if (contacts_ != nullptr) contacts_->after_execute(*this, time_, interval);
  if (hooks_.balance) hooks_.balance(*this, time_, interval);  // step 5
  // Step 6: final positions for the graphic processor.
  if (frame) record_pose(time_ + interval);
}

void Monitor::execute(std::vector<messages::PairIds>& order, const Rational& interval) {
  // One conversation (slot) per group, in priority order.
  std::uint32_t slot = 0;
  std::size_t next = 0;  // where the previous group's pair was, plus one: the search starts there
  for (auto& group : order) {
    if (group.empty()) continue;
    const auto is_first = [&](const messages::ActivePair& p) { return p.id == group.front(); };
    // Pair ids are unique: searching from `next` round to it finds the one find_if finds.
    auto pair =
        std::find_if(pairs_.begin() + static_cast<std::ptrdiff_t>(next), pairs_.end(), is_first);
    if (pair == pairs_.end()) {
      pair = std::find_if(pairs_.begin(), pairs_.begin() + static_cast<std::ptrdiff_t>(next),
                          is_first);
      if (pair == pairs_.begin() + static_cast<std::ptrdiff_t>(next)) continue;
    }
    next = static_cast<std::size_t>(pair - pairs_.begin()) + 1;
    const auto id = messages::processor_actor(pair->processor);
    // The Execute is built in its letter (the answer, some 150 bytes, not copied); the group is
    // not needed after this: its ids go with the Execute.
    actors::Letter out = router_.letter();
    out->from = messages::kMonitor;
    out->to = id;
    out->conversation = actors::Conversation{time_, cycle_, actors::CycleStep::execute, slot++};
    messages::Execute* ex = std::get_if<messages::Execute>(&out->message);
    if (ex == nullptr) ex = &out->message.emplace<messages::Execute>();
    ex->ids = std::move(group);
    ex->interval = interval;
    if (pair->query_cross) {
      if (!ex->answer) ex->answer.emplace();
      step_answer(*pair->query_cross, pair->query_joint, *ex->answer);
    } else {
      ex->answer.reset();
    }
    router_.send(std::move(out));
    const actors::Letter reply = serve_until_reply(id);
    auto& done = std::get<messages::ExecuteDone>(reply->message);
    note(done.events, time_);
    if (contacts_ != nullptr) contacts_->progress(done.contacts);
  }
}

MonitorRun Monitor::run(Clock& clock, std::uint64_t max_cycles) {
  MonitorRun out;
  Rational time(0), elapsed(0);
  start(time);
  record_pose(time);
  for (std::uint64_t c = 0; max_cycles == 0 || c < max_cycles; ++c) {
    auto proposal = begin_cycle(time, elapsed);
    // §5.2: contact times, the starts of generated approaches and `until`s begin cycles.
    if (contacts_ != nullptr) {
      if (const auto t = contacts_->next_time(time)) {
        if (!proposal || *t - time < *proposal) proposal = *t - time;
      }
    }
    const auto a = clock.agree(proposal);
    if (a.over) break;
    run_cycle(a.interval, a.frame);
    time += a.interval;
    elapsed = a.interval;
    out.cycles = c + 1;
  }
  out.end = time;
  stop();
  return out;
}

void Monitor::start(const Rational& time) {
  time_ = time;
  if (hooks_.start) hooks_.start(*this, time);
}

messages::PoseRecord pose_of(const body::BodyDataBase& db, const Rational& time) {
  messages::PoseRecord p = messages::pose_of(db, time);
  p.collisions = body::find_collisions(db);
  return p;
}

void Monitor::record_pose(const Rational& time) {
  messages::PoseRecord p = pose_of(db_, time);
  // The supports the progression processor generated (its support ledger), then those of the
  // score's own support contact signs (§5.2 contact blocks).
  if (hooks_.supports) p.supports = hooks_.supports(*this, time);
  if (hooks_.support_points) p.support_points = hooks_.support_points(*this);
  if (contacts_ != nullptr) {
    p.contacts = contacts_->active_contacts();
    contacts_->weigh(*this, p.support_points);  // §5.2 the weight register, with the ledger's
    p.weights = contacts_->weights();
    for (const auto& sp : contacts_->supports()) p.supports.emplace_back(body::name(sp.joint));
  }
  if (pose_sink_) pose_sink_(p);
  if (keep_poses_) poses_.push_back(std::move(p));
}

void Monitor::stop() {
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    send(messages::processor_actor(body::joint_at(i)), actors::CycleStep::stop,
         actors::slots::kFirst, messages::Stop{});
  }
  if (hooks_.stop) hooks_.stop(*this);
}

}  // namespace labansim::monitor
