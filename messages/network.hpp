#pragma once
// The messages of the processor network (§2.1, §2.3): every exchange between a joint
// processor and the monitor is one of these, routed through one recording point
// (actors/router.hpp). Plain data.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "body/primitives.hpp"
#include "body/reference.hpp"
#include "messages/rational.hpp"
#include "messages/support.hpp"

namespace labansim::messages {

/// An actor of the network: index 0 is the monitor, 1 + index(joint) a joint processor, and
/// after the joint processors the progression processor (§6).
using ActorId = std::uint16_t;
inline constexpr ActorId kMonitor = 0;
constexpr ActorId processor_actor(body::JointName j) {
  return static_cast<ActorId>(1 + body::index(j));
}
inline constexpr ActorId kProgression = static_cast<ActorId>(1 + body::kBodyJointCount);
/// Actors of one figure's network: the monitor, the joint processors, the progression processor.
inline constexpr std::size_t kActorCount = 2 + body::kBodyJointCount;

/// §5.1: what the monitor needs of an active (joint processor, instruction) pair.
struct ActivePair {
  std::uint32_t id = 0;
  body::JointName processor = body::JointName::center_hip;
  body::JointName fixed_end = body::JointName::center_hip;
  body::JointName augmented_scope_joint = body::JointName::center_hip;
  /// §4.3 default order within one processor, 1 (shape movement) .. 7 (direction position).
  std::uint8_t local_order = 7;
  /// "direction", "revolution", "facing", "shape" or "null".
  std::string kind;
  bool operator==(const ActivePair&) const = default;
};

/// Something that happened to an instruction, for the report.
struct InstructionEvent {
  enum class Kind : std::uint8_t { started, finished, limit, refused } kind = Kind::started;
  std::uint32_t id = 0;
  body::JointName processor = body::JointName::center_hip;
  std::string instruction;  // kind and duration, for the report
  std::string detail;       // the limit or reason
  bool operator==(const InstructionEvent&) const = default;
};

/// Monitor -> processor, §2.3 step 2 / §4.1: fetch and interpret at delay zero, after the
/// previous cycle's interval `elapsed` has been subtracted from every program counter.
struct BeginCycle {
  Rational time{0};
  Rational elapsed{0};
  bool operator==(const BeginCycle&) const = default;
};
/// Processor -> monitor: the active pairs and the shortest non-zero program-counter delay.
struct CycleReport {
  std::vector<ActivePair> active;
  std::optional<Rational> shortest_delay;
  bool dormant = false;
  std::vector<InstructionEvent> events;
  bool operator==(const CycleReport&) const = default;
};
/// Monitor -> processor, §2.3 step 4: execute these pairs now (same priority, one processor).
struct Execute {
  std::vector<std::uint32_t> ids;
  Rational interval{0};
  bool operator==(const Execute&) const = default;
};
/// Processor -> monitor: done, with what happened.
struct ExecuteDone {
  std::vector<InstructionEvent> events;
  bool operator==(const ExecuteDone&) const = default;
};

/// Processor -> monitor: a question about the body data base.
struct Query {
  enum class Kind : std::uint8_t {
    position,
    cross,
    resolve,
    segment,
    rooting,
    relation,
    point
  } kind = Kind::position;
  body::JointName joint = body::JointName::center_hip;
  body::SegmentName segment = body::SegmentName::room;
  std::optional<body::Reference> reference;
  /// point: a point in the segment's cross of axes (body::BodyDataBase::point_on).
  body::Vec3 local{0.0};
  bool operator==(const Query&) const = default;
};
struct QueryReply {
  body::Vec3 vector{0.0};
  body::Mat3 matrix{1.0};
  std::optional<body::Frame> frame;
  std::optional<body::Segment> segment;
  body::JointName root = body::JointName::center_hip;
  double twist = 0;
};

/// Processor -> monitor: one §3.3 primitive, applied by the monitor in its schedule.
struct Mutation {
  /// forbid: §3.2, sets the joint's forbidden register to `directions` (supports, balance).
  enum class Kind : std::uint8_t { move, rotate, twist, bend, forbid } kind = Kind::move;
  body::JointName joint = body::JointName::center_hip;
  body::JointName other = body::JointName::center_hip;  // fixed end, or BEND's distal joint
  body::Vec3 vector{0.0};                               // MOVE target / ROTATE axis
  double amount = 0;                                    // angle, twist or bend fraction
  std::optional<body::Vec3> toward;                     // BEND direction
  std::vector<body::Vec3> directions;                   // forbid: unit room directions
};
struct MutationReply {
  body::PrimitiveResult result;
};

/// Monitor -> progression processor, before the first frame: take the stance that the first
/// support instructions need (§2.4: "the left heel strike actually occurs at the start of the
/// segment; therefore, the position at this time will appear to be in the midst of the walk").
/// Replied to with a ProgressReport.
struct ProgressionStart {
  Rational time{0};
  bool operator==(const ProgressionStart&) const = default;
};
/// Monitor -> progression processor, §2.3 step 3: "implement any currently active support
/// movements" for the cycle [time, time + interval).
struct Progress {
  Rational time{0};
  Rational interval{0};
  bool operator==(const Progress&) const = default;
};
/// Progression processor -> monitor: what happened, and the contact instructions it issues in
/// advance (§6.1), to be assimilated at their times.
struct ProgressReport {
  std::vector<InstructionEvent> events;
  std::vector<GeneratedContact> contacts;
  bool operator==(const ProgressReport&) const = default;
};
/// Monitor -> progression processor, §2.3 step 5 / §6.2: adjust balance if necessary, at the
/// end of the cycle (`time` is the cycle's end), given the current support points.
struct Balance {
  Rational time{0};
  std::vector<SupportPoint> supports;
  bool operator==(const Balance&) const = default;
};
/// Progression processor -> monitor: whether balance was adjusted, and by how much (the
/// horizontal displacement of the centre of gravity, metres).
struct BalanceReport {
  bool adjusted = false;
  body::Vec3 shift{0.0};
  std::vector<InstructionEvent> events;
  bool operator==(const BalanceReport&) const = default;
};

/// Monitor -> processor: the simulation is over.
struct Stop {
  bool operator==(const Stop&) const = default;
};

using NetworkMessage = std::variant<BeginCycle, CycleReport, Execute, ExecuteDone, Query,
                                    QueryReply, Mutation, MutationReply, Stop, ProgressionStart,
                                    Progress, ProgressReport, Balance, BalanceReport>;

/// The message's type name, for the record ("BeginCycle", ...).
std::string_view type_name(const NetworkMessage& m);
/// A short JSON object describing the payload, for the record and the trace.
std::string payload_json(const NetworkMessage& m);

}  // namespace labansim::messages
