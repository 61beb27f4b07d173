#pragma once
// The plain data the exporters write: what the simulator hands over after (or during) a run.
// Frames (every figure's messages::PoseRecord at one output time), report events (§2.3: "a
// textual report of the model's position, contacts, and collisions") and the message record of
// the routing point. docs/outputs.md says how each is written.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "body/collision.hpp"
#include "body/geometry.hpp"
#include "body/skeleton.hpp"
#include "messages/pose_record.hpp"
#include "messages/rational.hpp"

namespace labansim::exporters {

/// One output frame: every figure's step-6 record at one output time, in score order. A view:
/// the records stay where the simulation keeps them and must outlive the frame.
struct Frame {
  /// Simulation time in time units, exact (§2.3).
  messages::Rational time{0};
  /// The same time in seconds (time units times the score's seconds per unit).
  double seconds = 0;
  struct Figure {
    /// The figure's name in the score (unique within the score).
    std::string_view name;
    const messages::PoseRecord* pose = nullptr;
  };
  /// Every figure of the score, in score order.
  std::vector<Figure> figures;
};

/// One output frame of figures named `names` whose records of one time are `poses` (score
/// order, at least one); seconds from `seconds_per_unit`. The frame points into both.
Frame frame_of(std::span<const std::string> names,
               std::span<const messages::PoseRecord* const> poses,
               const messages::Rational& seconds_per_unit);

/// The frames of a run: `figures` is a range of every figure's results in score order, each
/// with its `name` and its step-6 records `poses` (the same number of records in every figure,
/// at the same times). The frames point into `figures`.
template <typename Figures>
std::vector<Frame> frames_of(const Figures& figures, const messages::Rational& seconds_per_unit) {
  std::vector<Frame> out;
  if (std::empty(figures)) return out;
  const std::size_t count = std::begin(figures)->poses.size();
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    Frame f;
    f.time = std::begin(figures)->poses[k].time;
    f.seconds = messages::to_double(f.time * seconds_per_unit);
    for (const auto& fig : figures) f.figures.push_back({fig.name, &fig.poses[k]});
    out.push_back(std::move(f));
  }
  return out;
}

// --- Report events -------------------------------------------------------------------------

/// A processor fetched and began an instruction (§4.1: delay zero).
struct InstructionStarted {
  /// The processor: a joint name, or "progression".
  std::string processor;
  /// The instruction as the score's canonical printer writes it.
  std::string instruction;
  /// Where it came from, "file:line:column" (may be empty).
  std::string source;
  /// Its duration in time units.
  messages::Rational duration{0};
};

/// A processor's instruction reached its end (completed or not).
struct InstructionFinished {
  std::string processor;
  std::string instruction;
  std::string source;
  /// False when a limit or collision stopped it short (the limit appears as its own event).
  bool completed = true;
};

/// Why an instruction was stopped: body::LimitKind, plus a collision.
enum class LimitReason : std::uint8_t { stop, twist, forbidden, reach, collision };

/// An instruction (or a primitive the monitor applied for it) met a limit (§3.3).
struct LimitEvent {
  std::string processor;
  std::string instruction;
  /// The joint the limit is at.
  body::JointName joint = body::JointName::center_hip;
  /// The segment whose stop function or twist limit was met (room when none).
  body::SegmentName segment = body::SegmentName::room;
  LimitReason reason = LimitReason::stop;
  /// What was not done (metres, radians or fraction, as body::PrimitiveResult::residual).
  double residual = 0;
};

/// Two non-adjacent segments overlap (body::find_collisions).
struct CollisionEvent {
  body::Collision collision;
};

/// A contact made or broken (§6, issue #5).
struct ContactEvent {
  /// The figure's contact point (joint or feature name).
  std::string point;
  /// What it touches: "floor", or another point "figure:feature".
  std::string with;
  bool made = true;
  /// §5.2 the monitor's judgement ("made", "failed", "maintained", "broken", "released"; empty:
  /// the plain touches/leaves line), with the distance between the two points in metres.
  std::string status;
  double distance = 0;
  /// "facing short" (§5.2.1): the angle (radians) the facing left between the contact
  /// directions, and the limit that stopped it (nullopt: none was reported).
  double angle = 0;
  std::optional<body::LimitHit> limit;
};

/// Anything else the simulator wants in the report, one line of text.
struct NoteEvent {
  std::string text;
};

/// One entry of the report, at an exact simulation time, for one figure.
struct ReportEvent {
  messages::Rational time{0};
  /// The figure concerned (empty: the score as a whole).
  std::string figure;
  std::variant<InstructionStarted, InstructionFinished, LimitEvent, CollisionEvent, ContactEvent,
               NoteEvent>
      what;
};

/// The event's kind as the report and docs/outputs.md name it ("started", "finished", "limit",
/// "collision", "contact", "note").
std::string_view kind_name(const ReportEvent& e);
/// body::LimitKind as a LimitReason.
LimitReason reason_of(body::LimitKind k);
std::string_view name(LimitReason r);
/// A LimitEvent for a limit met by a primitive.
LimitEvent limit_event_of(const body::LimitHit& hit, std::string processor, std::string instruction,
                          double residual);

// --- Message record ------------------------------------------------------------------------

/// An actor: its network (the figure's name; empty for what all figures share, e.g. the clock)
/// and its name within it ("monitor", a joint name, "progression").
struct ActorId {
  std::string network;
  std::string actor;
  bool operator==(const ActorId&) const = default;
};

/// The two moments of a message that the routing point records.
enum class MessagePhase : std::uint8_t {
  sent,     // the routing point accepted it from the sender
  handled,  // the receiver took it from its mailbox (the routing point's receipt)
};

/// One entry of the routing point's record, in the order recorded.
struct MessageRecord {
  /// Position in the record, strictly increasing from 0 (the routing point's counter).
  std::uint64_t sequence = 0;
  MessagePhase phase = MessagePhase::sent;
  /// The message: the sequence of its `sent` entry (equal to `sequence` for a send). A
  /// `handled` entry names the send it completes; the trace draws an arrow between them.
  std::uint64_t message = 0;
  /// Simulation time of the cycle, exact, and the cycle's number.
  messages::Rational time{0};
  std::uint64_t cycle = 0;
  ActorId sender;
  ActorId receiver;
  /// The message struct's name ("Query", "Move", ...).
  std::string type;
  /// The message as JSON text (an object); written as is when it parses, else as a string.
  std::string payload;
  /// A `handled` entry: the receiver's logical order, the rank of this receipt among all the
  /// messages the receiver took from its mailbox (from 1). 0 for a send.
  std::uint64_t receipt_order = 0;
};

}  // namespace labansim::exporters
