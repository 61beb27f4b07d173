#pragma once
// The messages of the processor network (§2.1, §2.3): every exchange between a joint
// processor and the monitor is one of these, routed through one recording point
// (actors/router.hpp). Plain data; the body data base itself is only pointed to (a snapshot).
#include <boost/container/small_vector.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "body/geometry.hpp"
#include "body/limit_hit.hpp"
#include "body/primitive_result.hpp"
#include "body/reference_types.hpp"
#include "body/skeleton.hpp"
#include "messages/contact_block.hpp"
#include "messages/instructions.hpp"
#include "messages/rational.hpp"
#include "messages/support.hpp"

namespace labansim::body {
class BodyDataBase;
struct Segment;
}  // namespace labansim::body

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
  /// When the pair's next §4.2 step certainly begins by resolving this cross of axes and
  /// asking `query_joint`'s position (a direction sign without bends to make), the monitor
  /// answers that with its Execute (StepAnswer). A copy of the processor's own register,
  /// shared because it does not change after interpretation. nullptr: nothing to answer.
  std::shared_ptr<const body::Reference> query_cross{};
  body::JointName query_joint = body::JointName::center_hip;
  bool operator==(const ActivePair&) const = default;
};

/// A processor's active pairs of one cycle: one in almost every cycle, kept inline (no
/// allocation per processor per cycle; docs/performance.md "Sixth round").
using ActivePairs = boost::container::small_vector<ActivePair, 1>;
/// The pair ids of one priority group (one processor's pairs of one priority): inline for the
/// usual one to three.
using PairIds = boost::container::small_vector<std::uint32_t, 3>;

/// Something that happened to an instruction, for the report.
struct InstructionEvent {
  enum class Kind : std::uint8_t { started, finished, limit, refused } kind = Kind::started;
  std::uint32_t id = 0;
  body::JointName processor = body::JointName::center_hip;
  std::string instruction;  // kind and duration, for the report
  std::string detail;       // the limit or reason
  /// kind == limit: the limit a primitive met (nullopt for an interpretation note), and what it
  /// left undone (metres, radians or fraction, as body::PrimitiveResult::residual).
  std::optional<body::LimitHit> limit;
  double residual = 0;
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
  ActivePairs active;
  std::optional<Rational> shortest_delay;
  bool dormant = false;
  std::vector<InstructionEvent> events;
  bool operator==(const CycleReport&) const = default;
};
/// With an Execute: the answer to the query the first pair's step begins with
/// (ActivePair::query_cross), computed by the monitor when it sends the Execute, which is
/// when it would have answered the query (nothing else changes the body in between). The
/// processor uses it only if its step does begin with that query (docs/architecture.md).
struct StepAnswer {
  bool resolved = false;  // false: the cross of axes is degenerate
  body::Vec3 origin{0.0};
  body::Mat3 axes{1.0};
  body::Vec3 position{0.0};
  body::JointName root = body::JointName::center_hip;  // as in every reply
  bool operator==(const StepAnswer&) const = default;
};
/// Monitor -> processor, §2.3 step 4: execute these pairs now (same priority, one processor).
struct Execute {
  PairIds ids;
  Rational interval{0};
  std::optional<StepAnswer> answer{};
  bool operator==(const Execute&) const = default;
};
/// §5.2.2: what the five achievement steps did to one contact block in one cycle: the block's
/// relationship registers as the delegate left them, and the displacement it applied.
struct ContactProgress {
  std::uint32_t block = 0;
  /// Which virtual contact of the block the delegate moved (1 or 2).
  std::uint8_t place = 1;
  body::Vec3 difference_vector{0.0};
  double current_distance = 0;
  double influence = 0;
  body::Vec3 displacement{0.0};
  /// §5.2.1 the facing, in a cycle where all of it was due (ending at the contact time, in
  /// maintenance, a further turn): the angle (radians) it left between the contact directions,
  /// and the last limit its primitives met (nullopt: none). nullopt when no facing was due.
  std::optional<double> facing_left;
  std::optional<body::LimitHit> facing_limit;
  bool operator==(const ContactProgress&) const = default;
};
/// Processor -> monitor: done, with what happened.
struct ExecuteDone {
  std::vector<InstructionEvent> events;
  /// §5.2.2: the contact blocks this execution modified (their "contacts" registers).
  std::vector<ContactProgress> contacts;
  bool operator==(const ExecuteDone&) const = default;
};

/// Monitor -> processor, §5.2.1: set the "contacts" register of the direction instruction
/// `pair` to refer to a contact block (the processor keeps the registers it needs), or, with
/// `pair` 0, generate a direction instruction for it lasting `generated` (§5.2.1 "If there are
/// no such processors"; §5.2.3 the (0, 0, 0) movement that maintains a contact).
struct AttachContact {
  std::uint32_t block = 0;
  /// The contact sign the block came from: blocks of one sign average their displacements.
  std::uint32_t sign = 0;
  /// Which virtual contact of the block the processor is delegate for (1 or 2).
  std::uint8_t place = 1;
  std::uint32_t pair = 0;
  /// The generated instruction's duration and fixed end (pair 0 only).
  Rational generated{0};
  body::JointName fixed_end = body::JointName::center_hip;
  /// The processor's own virtual contact.
  VirtualContact contact;
  /// §5.2 timing: the contact time, the end of maintenance (nil: none) and the duration
  /// interval (contact time minus the start of the direction sign).
  Rational at{0};
  std::optional<Rational> until;
  Rational duration_interval{0};
  double lower_limit = 0;
  double upper_limit = 0;
  /// A relate block (§2.2.4 "addressing"): its relationship holds anywhere within its limits,
  /// so the displacement aims at the nearest distance within them, not at the lower limit.
  bool addressing = false;
  double initial_distance = 0;
  /// Achieved after every figure's step 4 (AchieveContacts): the other contact is on another
  /// figure, or both are moved by this figure (moved at once from the same state, §5.2.2).
  bool other_figure = false;
  /// The other place slides after the contact (the block's `slide`): its point is found on its
  /// segment again each cycle (docs/contacts.md, "Touch and support: the facing and the point
  /// together").
  bool other_slides = false;
  bool operator==(const AttachContact&) const = default;
};
/// Processor -> monitor: reply to AttachContact: the pair modified (for a
/// generated instruction, the new pair, to be scheduled this cycle).
struct ContactAck {
  std::optional<ActivePair> pair;
  bool operator==(const ContactAck&) const = default;
};
/// Processor -> monitor, §5.2.2 step 1: where is the other virtual contact of `block` now, as
/// seen from my point `from` (room)?
struct ContactQuery {
  std::uint32_t block = 0;
  std::uint8_t place = 1;
  body::Vec3 from{0.0};
  bool operator==(const ContactQuery&) const = default;
};
/// Monitor -> processor: the other virtual contact point (room), and whether this processor
/// moves last in the cycle (the partner has moved already or is passive: §5.2.2 "the
/// processor moving last has influence = 1").
struct ContactPoint {
  body::Vec3 point{0.0};
  bool last = true;
  /// §5.2 the other contact's direction (room, unit) when the two are to be aligned (§5.2.1
  /// facing); nullopt: no alignment.
  std::optional<body::Vec3> direction = std::nullopt;
  /// A relate block's addressing (§2.2.4): the asker faces toward the point, each place on its
  /// own (no half-way turn); `direction` is then the unit vector from the point to the asker.
  bool addressing = false;
  bool operator==(const ContactPoint&) const = default;
};
/// Monitor -> processor, after every figure's step 4: achieve the contacts with other
/// figures (docs/contacts.md, "Two figures"); or, with `blocks`, take another turn at those
/// blocks with influence 1 (the contact time or maintenance, when the turns of step 4 left
/// the points apart: "each is given its turn at achieving the relationship", §5.2.1). Reply:
/// ExecuteDone.
struct AchieveContacts {
  Rational interval{0};
  std::vector<std::uint32_t> blocks;
  /// With `blocks`: a further turn (influence 1), or false: the cycle's ordinary steps.
  bool turn = true;
  bool operator==(const AchieveContacts&) const = default;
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
    resolve_with_position,  // `reference` resolved and `joint`'s position: one step's queries
    point,
    snapshot  // a read-only copy of the whole data base (QueryReply::snapshot)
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
  /// A copy of the segment (shared, so that the reply stays small to move).
  std::shared_ptr<const body::Segment> segment;
  /// snapshot: a copy of the data base as it is when the query is answered, which nobody
  /// changes (the processors share the address space: a pointer, as `segment` is). A search
  /// tries primitives on copies of its own and sends what it keeps as one Mutation (sequence).
  std::shared_ptr<const body::BodyDataBase> snapshot;
  /// The current root, in every reply (the processor keeps it while its conversation lasts).
  body::JointName root = body::JointName::center_hip;
  double twist = 0;
};

/// Processor -> monitor: one §3.3 primitive, applied by the monitor in its schedule.
struct Mutation {
  /// forbid: §3.2, sets the joint's forbidden register to `directions` (supports, balance).
  /// sequence: the primitives `steps`, applied in order, each as it would be on its own (every
  /// limit checked), answered by one MutationReply.
  enum class Kind : std::uint8_t { move, rotate, twist, bend, forbid, sequence } kind = Kind::move;
  body::JointName joint = body::JointName::center_hip;
  body::JointName other = body::JointName::center_hip;  // fixed end, or BEND's distal joint
  body::Vec3 vector{0.0};                               // MOVE target / ROTATE axis
  double amount = 0;                                    // angle, twist or bend fraction
  std::optional<body::Vec3> toward;                     // BEND direction
  std::vector<body::Vec3> directions;                   // forbid: unit room directions
  std::vector<Mutation> steps;                          // sequence: the primitives, in order
};
struct MutationReply {
  /// The primitive's result (sequence: the default, all done).
  body::PrimitiveResult result;
  /// sequence: each step's result, in order.
  std::vector<body::PrimitiveResult> results;
  /// The current root, as in QueryReply.
  body::JointName root = body::JointName::center_hip;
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
/// §2.4, §6: an instruction the progression processor hands to a joint processor, "prefixed by
/// two fields: one which designates the joint processor to which the instruction will be
/// dispatched, and one which gives the absolute time at which the instruction is to be
/// executed". It travels progression processor -> monitor (in a ProgressReport) and monitor ->
/// that joint processor (this message), always before `start`; the joint processor keeps it in
/// its input as a substream of its own (§4.1) and replies with a DispatchAck.
struct Dispatch {
  body::JointName processor = body::JointName::center_hip;
  Rational start{0};
  Instruction instruction;
  bool operator==(const Dispatch&) const = default;
};
/// Joint processor -> monitor: the dispatched instruction is in its input; `in_time` is false
/// when `start` had already passed (it then starts at the processor's next cycle).
struct DispatchAck {
  bool in_time = true;
  bool operator==(const DispatchAck&) const = default;
};
/// Progression processor -> monitor: what happened, the contact instructions it issues in
/// advance (§6.1), to be assimilated at their times, and the instructions it dispatches to
/// joint processors (§6), to be passed on at once.
struct ProgressReport {
  std::vector<InstructionEvent> events;
  std::vector<GeneratedContact> contacts;
  std::vector<Dispatch> dispatches;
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

using NetworkMessage =
    std::variant<BeginCycle, CycleReport, Execute, ExecuteDone, Query, QueryReply, Mutation,
                 MutationReply, Stop, AttachContact, ContactAck, ContactQuery, ContactPoint,
                 ContactProgress, AchieveContacts, ProgressionStart, Progress, ProgressReport,
                 Balance, BalanceReport, Dispatch, DispatchAck>;

/// The message's type name, for the record ("BeginCycle", ...).
std::string_view type_name(const NetworkMessage& m);

}  // namespace labansim::messages
