#pragma once
// What MOVE's in-place one-segment path (one_segment.cpp) decides once per moved joint under a
// rooting instead of on every MOVE: the segment, the segments beyond it that move rigidly with
// it, and which relations the move changes. The paper is silent (an implementation cache;
// docs/body.md, "MOVE"). The data base clears it when the rooting changes; segments and their
// references do not change after the data base is built. Forbidden directions are not part of
// it (they change several times per cycle): the MOVE looks at them each time.
#include <array>
#include <cstdint>

#include "body/skeleton.hpp"

namespace labansim::body {

struct OneSegmentPlan {
  enum class State : std::uint8_t { unknown, unusable, usable };
  State state = State::unknown;
  /// The moved joint's parent (the only fixed end of a one-segment MOVE) and the segment
  /// between them; `forward`: traversed from its anatomical proximal end.
  JointName fixed = JointName::center_hip;
  SegmentName segment = SegmentName::room;
  bool forward = true;
  /// The segment's reference lies beyond the moved joint (a segment reversed by rerooting):
  /// then the general path swings the segment's frame minimally instead of remaking it from
  /// the reference.
  bool reference_moves = false;
  /// The other joints of the moved joint's subtree in preorder (slot k + 1; slot 0 is the
  /// moved joint), their proximal segments, the slot of their parent joint and whether their
  /// segment is traversed forward.
  std::uint8_t beyond_count = 0;
  std::array<JointName, kBodySegmentCount> beyond_joints{};
  std::array<SegmentName, kBodySegmentCount> beyond{};
  std::array<std::uint8_t, kBodySegmentCount> beyond_parent{};
  std::array<bool, kBodySegmentCount> beyond_forward{};
  /// Per segment: its slot among the moved ones (0: `segment`, k + 1: beyond[k]) or -1.
  std::array<std::int8_t, kBodySegmentCount> slot{};
  /// The segments whose relation to their reference the move changes (one moved and the other
  /// not), in index order, as Candidate::changed finds them.
  std::uint8_t changed_count = 0;
  std::array<SegmentName, kBodySegmentCount> changed{};
};

}  // namespace labansim::body
