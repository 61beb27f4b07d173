#include "network/figure_network.hpp"

#include <algorithm>

#include "monitor/progression_hooks.hpp"
#include "monitor/scheduler.hpp"

namespace labansim::network {
namespace {

const messages::Stream& stream_of(const messages::FigureProgram& figure, body::JointName j) {
  static const messages::Stream kEmpty{};
  for (const auto& s : figure.streams) {
    if (s.joint == j) return s.stream;
  }
  return kEmpty;
}

// §5.1 heuristics 1 and 2: the supports of the progression processor's ledger and of the
// score's support contacts, and the passive contact points; the ledger reads the pose.
std::function<monitor::ContactContext(const body::BodyDataBase&)> contact_context(
    const monitor::ContactProcessor* cp, std::shared_ptr<const monitor::SupportLedger> ledger) {
  return [cp, ledger](const body::BodyDataBase& db) {
    monitor::ContactContext c;
    for (const auto& s : cp->supports()) c.supporting_joints.set(body::index(s.joint));
    for (auto j : ledger->supporting_joints(db)) c.supporting_joints.set(body::index(j));
    for (auto j : cp->passive_points()) c.passive_contact_points.set(body::index(j));
    for (auto j : cp->delegated_processors()) c.delegated_processors.set(body::index(j));
    return c;
  };
}

}  // namespace

FigureNetwork::FigureNetwork(const messages::FigureProgram& figure, std::size_t index,
                             body::BodyDataBase body, const NetworkSetup& setup)
    : name_(figure.name),
      standard_(body),
      router_(std::make_unique<actors::Router>(messages::kActorCount, setup.record,
                                               /*concurrent=*/false)),
      ledger_(std::make_shared<monitor::SupportLedger>()) {
  std::vector<body::JointName> joints;
  for (int i = 0; i < body::kBodyJointCount; ++i) {
    const auto j = body::joint_at(i);
    processors_.push_back(
        std::make_unique<actors::JointProcessor>(j, stream_of(figure, j), setup.make_engine()));
    joints.push_back(j);
  }
  progression_ =
      std::make_unique<progression::ProgressionProcessor>(figure.progression, setup.progression);
  // §5.2.1 "the single simulation interval prior to the contact": one frame step (docs).
  contacts_ = std::make_unique<monitor::ContactProcessor>(index, setup.blocks, setup.room,
                                                          setup.frame_step, setup.end);
  monitor::ContactProcessor* cp = contacts_.get();
  monitor::CycleHooks hooks = monitor::progression_hooks(ledger_);
  hooks.contacts = [cp](monitor::Monitor& m, const messages::Rational& time) { cp->step(m, time); };
  monitor_ = std::make_unique<monitor::Monitor>(
      name_, std::move(body), joints, *router_,
      monitor::make_scheduler(setup.policy, contact_context(cp, ledger_)), hooks);
  monitor_->set_contact_processor(cp);
}

std::vector<std::function<void()>> FigureNetwork::actors(monitor::Clock& clock,
                                                         std::uint64_t max_cycles) {
  std::vector<std::function<void()>> group;
  actors::Router* router = router_.get();
  for (messages::ActorId id : actor_ids()) {
    if (id == messages::kMonitor) continue;
    const auto stand_in = std::find_if(replaced_.begin(), replaced_.end(),
                                       [id](const auto& r) { return r.first == id; });
    if (stand_in != replaced_.end()) {
      group.push_back(stand_in->second);
    } else {
      group.push_back([this, id, router] { run_alone(id, *router); });
    }
  }
  group.push_back([this, &clock, max_cycles] { run_ = monitor_->run(clock, max_cycles); });
  return group;
}

void FigureNetwork::run_alone(messages::ActorId id, actors::Router& router) {
  if (id == progression_->id()) return progression_->run(router);
  for (auto& p : processors_) {
    if (p->id() == id) return p->run(router);
  }
}

std::vector<messages::ActorId> FigureNetwork::actor_ids() const {
  std::vector<messages::ActorId> ids;
  for (const auto& p : processors_) ids.push_back(p->id());
  ids.push_back(progression_->id());
  ids.push_back(messages::kMonitor);
  return ids;
}

FigureEvents FigureNetwork::take_events() {
  return {monitor_->take_events(), contacts_->take_records(), monitor_->take_contact_notes(),
          monitor_->take_first_actors()};
}

FigureResult FigureNetwork::take_result() {
  FigureResult r{name_, standard_, {}, {}, {}, {}, 0, {}, {}, run_};
  r.poses = monitor_->take_poses();
  r.events = monitor_->events();
  r.contact_notes = monitor_->contact_notes();
  r.first_actors = monitor_->first_actors();
  r.record = router_->take_record();
  r.messages = router_->message_count();
  r.contacts = contacts_->records();
  return r;
}

}  // namespace labansim::network
