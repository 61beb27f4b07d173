#pragma once
// The monitor (§2.1, §2.3, §5): owns the body data base of one figure, runs the six steps of
// every simulation cycle, answers the processors' queries and applies their mutations one at a
// time in its schedule. Steps 1 (contacts), 3 (progression) and 5 (balance) are hooks that the
// contact and progression processing fill (issue #5).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "actors/router.hpp"
#include "body/collision.hpp"
#include "body/data_base.hpp"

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

/// The figure as step 6 leaves it at an output frame.
struct PoseRecord {
  messages::Rational time{0};
  std::array<body::Vec3, body::kJointCount> joints{};
  std::array<body::Mat3, body::kBodySegmentCount> crosses{};
  std::vector<body::Collision> collisions;
  /// §5.2 the contacts in force ("place - place"), when contact processing runs.
  std::vector<std::string> contacts;
  /// What the figure stands on: the progression processor's supports (monitor/support_ledger.hpp
  /// names), then the score's support contacts; and the ledger's support points.
  std::vector<std::string> supports;
  std::vector<messages::SupportPoint> support_points;
  /// §5.2 the weight (newtons) each support contact in force bears ("place - place").
  std::vector<std::pair<std::string, double>> weights;
};

/// Step 6: the figure as the data base holds it at `time`, collisions checked.
PoseRecord pose_of(const body::BodyDataBase& db, const messages::Rational& time);

/// Something for the report, with its time.
struct TimedEvent {
  messages::Rational time{0};
  messages::InstructionEvent event;
};

class Monitor {
 public:
  Monitor(std::string figure, body::BodyDataBase db, std::vector<body::JointName> processors,
          actors::Router& router, Scheduler scheduler, CycleHooks hooks = {});

  const std::string& figure() const { return figure_; }
  body::BodyDataBase& data_base() { return db_; }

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
  /// Tells every processor to stop.
  void stop();

  bool dormant() const { return live_.empty(); }
  /// One conversation with a processor: sends `m` and serves its queries and mutations until
  /// its reply arrives (for the hooks' conversations with the progression processor).
  messages::NetworkMessage converse(messages::ActorId to, std::uint8_t phase, std::uint32_t slot,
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
  /// Notes a support contact made or broken (for the report).
  void note_contact(const messages::GeneratedContact& c) { contact_notes_.push_back(c); }
  const std::vector<messages::GeneratedContact>& contact_notes() const { return contact_notes_; }
  const std::vector<PoseRecord>& poses() const { return poses_; }
  /// The step 6 records, moved out (after the run).
  std::vector<PoseRecord> take_poses() { return std::move(poses_); }
  /// Room for `frames` step 6 records, so that recording them never copies the earlier ones.
  void reserve_poses(std::size_t frames) { poses_.reserve(frames); }
  const std::vector<TimedEvent>& events() const { return events_; }
  std::uint64_t cycles() const { return cycle_; }
  const messages::Rational& time() const { return time_; }

  /// §5.2: the figure's contact processing; its step 1 runs through `hooks.contacts`, its
  /// messages (ContactQuery) are answered here, its contacts with other figures after step 4.
  void set_contact_processor(ContactProcessor* contacts) { contacts_ = contacts; }
  /// The cycle's active pairs (after step 2's interrogation), and one more (a generated one).
  const std::vector<messages::ActivePair>& pairs() const { return pairs_; }
  void add_pair(messages::ActivePair pair) { pairs_.push_back(std::move(pair)); }
  /// One conversation with a processor in `phase`: sends `m`, serves its requests, returns its
  /// reply.
  messages::NetworkMessage converse(body::JointName processor, std::uint8_t phase,
                                    messages::NetworkMessage m);
  /// Adds processors' events to the report at the current time.
  void note_events(const std::vector<messages::InstructionEvent>& events) { note(events, time_); }

 private:
  /// Sends `m` to `to` in this cycle's conversation (phase, slot).
  template <typename M>
  void send(messages::ActorId to, std::uint8_t phase, std::uint32_t slot, M&& m) {
    router_.send(messages::kMonitor, to, actors::Conversation{time_, cycle_, phase, slot},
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
  void note(const std::vector<messages::InstructionEvent>& events, const messages::Rational& time);

  std::string figure_;
  body::BodyDataBase db_;
  std::vector<body::JointName> live_;
  actors::Router& router_;
  Scheduler scheduler_;
  CycleHooks hooks_;
  ContactProcessor* contacts_ = nullptr;
  std::uint32_t slot_ = 0;
  std::uint64_t cycle_ = 0;
  messages::Rational time_{0};
  std::vector<messages::ActivePair> pairs_;
  std::vector<body::JointName> still_live_;  // step 2's work list, kept for its storage
  std::vector<PoseRecord> poses_;
  std::vector<TimedEvent> events_;
  std::vector<messages::GeneratedContact> contact_notes_;
};

}  // namespace labansim::monitor
