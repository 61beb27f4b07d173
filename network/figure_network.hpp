#pragma once
// One figure's network of processors (§2.1, Figure 2.8): its routing point, one joint processor
// per body joint with that joint's stream, the progression processor with the progression
// stream (§6), and the monitor that owns the figure's body data base, with its contact
// processing (§5.2) and support ledger (§6.1). Every exchange between them is a message through
// the routing point; the network's fibers all run on one OS thread, so its router needs no lock.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "actors/engine.hpp"
#include "actors/joint_processor.hpp"
#include "actors/router.hpp"
#include "messages/pose_record.hpp"
#include "messages/program.hpp"
#include "monitor/clock.hpp"
#include "monitor/contact_processor.hpp"
#include "monitor/monitor.hpp"
#include "monitor/priority.hpp"
#include "monitor/support_ledger.hpp"
#include "network/frame_assembler.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::network {

/// What every figure's network of a run is built with.
struct NetworkSetup {
  /// §5.1: the priority policy every monitor orders its pairs by.
  std::shared_ptr<const monitor::PriorityPolicy> policy;
  /// Makes each joint processor's engine (it interprets and executes its instructions).
  std::function<std::shared_ptr<actors::InstructionEngine>()> make_engine;
  /// The progression processor's settings (seconds per unit, the score's convention).
  progression::ProgressionOptions progression;
  /// §5.2: every compiled contact block of the score, and the room they share.
  std::vector<monitor::CompiledBlock> blocks;
  std::shared_ptr<monitor::Room> room;
  /// Time units between output frames (the lead of a generated approach, §5.2.1), and the
  /// score's end (messages::score_end).
  messages::Rational frame_step{1, 25};
  messages::Rational end{0};
  /// Keep the routing point's record.
  bool record = true;
};

/// What one figure's network leaves after its run.
struct FigureResult {
  std::string name;
  /// The figure in its standard position (BVH offsets, report).
  body::BodyDataBase standard;
  /// Step 6's records, one per output frame, the first at time 0.
  std::vector<messages::PoseRecord> poses;
  std::vector<monitor::TimedEvent> events;
  /// Contacts made and broken (the support ledger's), with their times.
  std::vector<messages::GeneratedContact> contact_notes;
  /// The routing point's record (formatted by `record.entries()`; empty when it went to a
  /// sink, SimulationOptions::record_sinks).
  actors::Record record;
  std::uint64_t messages = 0;
  /// §5.2: the contacts this figure's monitor judged (made, maintained, broken, failed).
  std::vector<monitor::ContactRecord> contacts;
  /// Each cycle's first processor (after the last frame when the events went to a sink).
  std::vector<monitor::FirstActor> first_actors;
  /// The monitor's run: its last time and its cycles.
  monitor::MonitorRun run;
};

class FigureNetwork {
 public:
  /// The network of figure number `index` of the score, standing as `body`.
  FigureNetwork(const messages::FigureProgram& figure, std::size_t index, body::BodyDataBase body,
                const NetworkSetup& setup);
  FigureNetwork(const FigureNetwork&) = delete;
  FigureNetwork& operator=(const FigureNetwork&) = delete;

  /// The bodies of the network's fibers: every joint processor's loop, the progression
  /// processor's, then the monitor's run under `clock` (at most `max_cycles`, 0: no bound).
  /// They are to run on one OS thread; the network must outlive them.
  std::vector<std::function<void()>> actors(monitor::Clock& clock, std::uint64_t max_cycles);
  /// From now on `actors()` runs `body` instead of actor `id` (a joint processor or the
  /// progression processor): a replay's stand-in (network/replay.hpp).
  void replace_actor(messages::ActorId id, std::function<void()> body) {
    replaced_.emplace_back(id, std::move(body));
  }
  /// Runs actor `id` (a joint processor or the progression processor) on the calling thread,
  /// with `router` as its routing point, until it takes a Stop.
  void run_alone(messages::ActorId id, actors::Router& router);
  /// The actor of each of `actors()`, in the same order.
  std::vector<messages::ActorId> actor_ids() const;
  /// Room for the poses of `frames` output frames.
  void reserve_frames(std::size_t frames) { monitor_->reserve_poses(frames); }
  /// Step 6's records go to `sink` as they are made; `keep`: the result keeps them too.
  /// What the network reported since the last call (or its start), moved out: a run that
  /// takes them at every frame keeps none (take_result then has only what came after the
  /// last frame). Called from the network's own thread (its pose sink).
  FigureEvents take_events();
  void set_pose_sink(std::function<void(const messages::PoseRecord&)> sink, bool keep) {
    monitor_->set_pose_sink(std::move(sink), keep);
  }
  const monitor::Monitor& monitor() const { return *monitor_; }
  /// The figure's name in the score.
  const std::string& name() const { return name_; }
  actors::Router& router() { return *router_; }
  /// The run's results, moved out once every fiber has returned.
  FigureResult take_result();

 private:
  std::string name_;
  body::BodyDataBase standard_;
  std::unique_ptr<actors::Router> router_;
  std::vector<std::unique_ptr<actors::JointProcessor>> processors_;
  std::unique_ptr<progression::ProgressionProcessor> progression_;
  std::shared_ptr<monitor::SupportLedger> ledger_;
  std::unique_ptr<monitor::ContactProcessor> contacts_;
  std::unique_ptr<monitor::Monitor> monitor_;
  monitor::MonitorRun run_;
  std::vector<std::pair<messages::ActorId, std::function<void()>>> replaced_;
};

}  // namespace labansim::network
