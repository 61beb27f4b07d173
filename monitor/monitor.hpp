#pragma once
// The monitor (§2.1, §2.3, §5): owns the body data base of one figure, runs the six steps of
// every simulation cycle, answers the processors' queries and applies their mutations one at a
// time in its schedule. Steps 1 (contacts), 3 (progression) and 5 (balance) are hooks that the
// contact and progression processing fill (issue #5).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "actors/router.hpp"
#include "body/collision.hpp"
#include "body/data_base.hpp"
#include "messages/pose_record.hpp"
#include "monitor/clock.hpp"

namespace labansim::monitor {

/// §2.3 step 2: the monitor's priority ordering of the cycle's pairs, as groups of pair ids
/// (one processor per group; groups in execution order).
using Scheduler = std::function<std::vector<messages::PairIds>(
    const std::vector<messages::ActivePair>& pairs, const body::BodyDataBase& db)>;

class Monitor;
class ContactProcessor;
/// Steps 1, 3 and 5 of the cycle, and what the progression processor adds around them
/// (monitor/progression_hooks.hpp fills them).
struct CycleHooks {
  /// Before the first frame is recorded.
  std::function<void(Monitor&, const messages::Rational& time)> start;
  /// Step 2, after the joint processors: further processors' shortest delay.
  std::function<std::optional<messages::Rational>(Monitor&, const messages::Rational& time,
                                                  const messages::Rational& elapsed)>
      begin;
  std::function<void(Monitor&, const messages::Rational& time)> contacts;
  std::function<void(Monitor&, const messages::Rational& time, const messages::Rational& interval)>
      progression;
  std::function<void(Monitor&, const messages::Rational& time, const messages::Rational& interval)>
      balance;
  /// The supports to record with a pose (names), then their points.
  std::function<std::vector<std::string>(Monitor&, const messages::Rational& time)> supports;
  std::function<std::vector<messages::SupportPoint>(Monitor&)> support_points;
  /// At the end: tell further processors to stop.
  std::function<void(Monitor&)> stop;
};

/// Step 6: the figure as the data base holds it at `time`, collisions checked.
messages::PoseRecord pose_of(const body::BodyDataBase& db, const messages::Rational& time);

/// Something for the report, with its time.
struct TimedEvent {
  messages::Rational time{0};
  messages::InstructionEvent event;
};

/// §2.3 step 2: the processor the cycle's priority order served first (docs/metrics.md's
/// timeline of who acted first).
struct FirstActor {
  messages::Rational time{0};
  body::JointName processor = body::JointName::center_hip;
};

/// What a monitor's run leaves besides its records: where its clock stopped.
struct MonitorRun {
  /// The time of the last cycle's end (the run's end for this figure).
  messages::Rational end{0};
  /// Cycles run.
  std::uint64_t cycles = 0;
};

class Monitor {
 public:
  Monitor(std::string figure, body::BodyDataBase db, std::vector<body::JointName> processors,
          actors::Router& router, Scheduler scheduler, CycleHooks hooks = {});

  const std::string& figure() const { return figure_; }
  /// The body data base, read-only: only the monitor's own primitives change it (§3.3).
  const body::BodyDataBase& data_base() const { return db_; }

  /// The monitor actor's whole life (its fiber's body): the start and the initial pose, then
  /// cycles (step 2's interrogation, the clock's agreement on the interval, steps 1 and 3-6)
  /// until the clock says the run is over or `max_cycles` (0: no bound) have run; then Stop to
  /// every processor.
  MonitorRun run(Clock& clock, std::uint64_t max_cycles);

  /// Step 2, first half: every live processor fetches and interprets (§4.1) and reports its
  /// active pairs and shortest delay. Returns the shortest delay of the figure (nullopt when
  /// every processor is dormant).
  std::optional<messages::Rational> begin_cycle(const messages::Rational& time,
                                                const messages::Rational& elapsed);
  /// Steps 1 and 3-6 with the interval agreed by the clock (step 1's contacts run before the
  /// pairs are ordered). `frame` asks step 6 to record the pose at time + interval.
  void run_cycle(const messages::Rational& interval, bool frame);
  /// Before the first frame: the hooks' start (the progression processor's stance).
  void start(const messages::Rational& time);
  /// Records the pose now (the initial frame).
  void record_pose(const messages::Rational& time);
  /// Step 6 hands every record to `sink` as it makes it ("final positions for the graphic
  /// processor"); `keep`: it also keeps them (`poses()`). Without a sink it keeps them.
  void set_pose_sink(std::function<void(const messages::PoseRecord&)> sink, bool keep) {
    pose_sink_ = std::move(sink);
    keep_poses_ = keep;
  }
  /// Tells every processor to stop.
  void stop();

  bool dormant() const { return live_.empty(); }
  /// One conversation with a processor: sends `m` in (step, slot) and serves its queries and
  /// mutations until its reply arrives, which it returns (the hooks' conversations with the
  /// progression processor, and what they pass on).
  messages::NetworkMessage converse(messages::ActorId to, actors::CycleStep step,
                                    std::uint32_t slot, messages::NetworkMessage m);
  /// One conversation with a joint processor in `step`, in the next slot of the step's
  /// contact conversations (actors::slots).
  messages::NetworkMessage converse(body::JointName processor, actors::CycleStep step,
                                    messages::NetworkMessage m);
  /// Sends Stop to a processor (no reply).
  void converse_stop(messages::ActorId to);
  /// A dormant joint processor given something to do (an instruction dispatched to it, §6) is
  /// live again: it takes part in step 2 from the next cycle on.
  void wake(body::JointName processor);
  /// Notes events for the report at `time`.
  void note_events(const std::vector<messages::InstructionEvent>& events,
                   const messages::Rational& time) {
    note(events, time);
  }
  /// Adds processors' events to the report at the current time.
  void note_events(const std::vector<messages::InstructionEvent>& events) { note(events, time_); }
  /// Notes a support contact made or broken (for the report).
  void note_contact(const messages::GeneratedContact& c) { contact_notes_.push_back(c); }
  const std::vector<messages::GeneratedContact>& contact_notes() const { return contact_notes_; }
  const std::vector<messages::PoseRecord>& poses() const { return poses_; }
  /// The step 6 records, moved out (after the run).
  std::vector<messages::PoseRecord> take_poses() { return std::move(poses_); }
  /// Room for `frames` step 6 records, so that recording them never copies the earlier ones.
  void reserve_poses(std::size_t frames) { poses_.reserve(frames); }
  const std::vector<TimedEvent>& events() const { return events_; }
  /// The events and the contact notes so far, moved out (a sink that writes them as the run
  /// goes takes them at each frame, so that they are not kept).
  std::vector<TimedEvent> take_events() { return std::exchange(events_, {}); }
  std::vector<messages::GeneratedContact> take_contact_notes() {
    return std::exchange(contact_notes_, {});
  }
  /// Each cycle's first processor so far (a cycle with pairs to execute), moved out as the
  /// events are.
  const std::vector<FirstActor>& first_actors() const { return first_actors_; }
  std::vector<FirstActor> take_first_actors() { return std::exchange(first_actors_, {}); }
  std::uint64_t cycles() const { return cycle_; }
  const messages::Rational& time() const { return time_; }

  /// §5.2: the figure's contact processing; its step 1 runs through `hooks.contacts`, its
  /// messages (ContactQuery) are answered here, its contacts with other figures after step 4.
  void set_contact_processor(ContactProcessor* contacts) { contacts_ = contacts; }
  /// The cycle's active pairs (after step 2's interrogation), and one more (a generated one).
  const std::vector<messages::ActivePair>& pairs() const { return pairs_; }
  void add_pair(messages::ActivePair pair) { pairs_.push_back(std::move(pair)); }

 private:
  /// Sends `m` to `to` in this cycle's conversation (step, slot).
  template <typename M>
  void send(messages::ActorId to, actors::CycleStep step, std::uint32_t slot, M&& m) {
    router_.send(messages::kMonitor, to, actors::Conversation{time_, cycle_, step, slot},
                 std::forward<M>(m));
  }
  /// Serves the queries and mutations of `from` until its reply arrives; returns the reply.
  /// Other actors' messages wait in their queues of the mailbox.
  actors::Letter serve_until_reply(messages::ActorId from);
  /// Answers a query or a mutation (`request`) in `reply`'s message.
  void answer(const messages::NetworkMessage& request, actors::Envelope& reply);
  /// The answer to resolve_with_position(cross, joint) now, sent with an Execute: into `a`
  /// (every field set).
  void step_answer(const body::Reference& cross, body::JointName joint, messages::StepAnswer& a);
  /// Step 4: one Execute conversation per priority group, in order.
  void execute(std::vector<messages::PairIds>& order, const messages::Rational& interval);
  void note(const std::vector<messages::InstructionEvent>& events, const messages::Rational& time);

  std::string figure_;
  body::BodyDataBase db_;
  std::vector<body::JointName> live_;
  actors::Router& router_;
  Scheduler scheduler_;
  CycleHooks hooks_;
  ContactProcessor* contacts_ = nullptr;
  std::uint32_t slot_ = 0;  // the next slot of the step's contact conversations
  std::uint64_t cycle_ = 0;
  messages::Rational time_{0};
  std::vector<messages::ActivePair> pairs_;
  std::vector<body::JointName> still_live_;  // step 2's work list, kept for its storage
  std::vector<messages::PoseRecord> poses_;
  std::function<void(const messages::PoseRecord&)> pose_sink_;
  bool keep_poses_ = true;
  std::vector<TimedEvent> events_;
  std::vector<messages::GeneratedContact> contact_notes_;
  std::vector<FirstActor> first_actors_;
};

}  // namespace labansim::monitor
