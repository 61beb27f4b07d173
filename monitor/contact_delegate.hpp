#pragma once
// §5.2.1 determining contact scope: the processors' instruction timelines, computed from the
// program at the start of the simulation (exact rational start times per stream), and the
// choice of the delegate joint processor for a virtual contact point.
#include <optional>
#include <vector>

#include "body/skeleton.hpp"
#include "messages/program.hpp"

namespace labansim::monitor {

/// One direction sign of a processor's stream, placed in time.
struct TimedDirection {
  body::JointName processor = body::JointName::center_hip;
  messages::Rational start{0};
  messages::Rational duration{0};
  /// The sign's proximal joint (§4.1.1 fixed end).
  body::JointName fixed_end = body::JointName::center_hip;
  /// §4.1.1 augmented scope joint as interpretation sets it from the sign: the fixed end, or
  /// the included joint nearest the root (inclusions; docs/contacts.md).
  body::JointName augmented_scope_joint = body::JointName::center_hip;
  /// Position in its stream (0, 1, ...): which direction instruction of the processor.
  std::size_t ordinal = 0;
};

/// Every direction sign of a figure's streams, by processor (joint order), then start time:
/// a substream's instructions follow each other, a concurrency's substreams start together.
std::vector<TimedDirection> direction_timeline(const messages::FigureProgram& figure,
                                               const body::Rooting& rooting);

/// §5.2.1: the delegate for a virtual contact on `segment` at time `at`: of each processor's
/// direction signs starting before `at` the latest one, when its duration contains `at` and
/// its augmented scope tree holds the segment; of several such processors the one whose joint
/// lies closest to the segment, then whose augmented scope joint lies furthest from it, then
/// the later start, then joint order (docs/contacts.md). nullopt: none.
std::optional<TimedDirection> choose_delegate(const std::vector<TimedDirection>& timeline,
                                              const body::Rooting& rooting,
                                              body::SegmentName segment,
                                              const messages::Rational& at);

/// §5.2.1 "a direction instruction is generated for the distal joint of the segment": that
/// joint under `rooting`, and its default fixed end (our choice: three segments toward the
/// root, the reach of MOVE, or the root).
body::JointName distal_joint(const body::Rooting& rooting, body::SegmentName segment);
body::JointName default_fixed_end(const body::Rooting& rooting, body::JointName joint);

/// Number of segments between a joint and the nearer end of a segment along the body tree.
int tree_distance(const body::Rooting& rooting, body::JointName joint, body::SegmentName segment);

}  // namespace labansim::monitor
