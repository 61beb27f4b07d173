#pragma once
// What MOVE's in-place two-segment path (two_segment.cpp) decides once per moved joint instead
// of on every MOVE: whether the linkage qualifies under the current rooting, references and
// forbidden directions, and the constants of its limit checks. The paper is silent (it is an
// implementation cache; docs/body.md, "MOVE"). The data base clears it when the rooting or a
// forbidden direction changes; segments do not change after the data base is built.
#include <array>
#include <cstdint>
#include <limits>

#include "body/geometry.hpp"
#include "body/skeleton.hpp"

namespace labansim::body {

struct TwoSegmentPlan {
  enum class State : std::uint8_t { unknown, unusable, usable };
  State state = State::unknown;
  /// The linkage fixed end -> middle joint -> moved joint and its two segments.
  JointName fixed = JointName::center_hip;
  JointName mid = JointName::center_hip;
  SegmentName s1 = SegmentName::room;
  SegmentName s2 = SegmentName::room;
  /// The segments' lengths l1, l2, their reciprocals, l1^2 - l2^2 and 1 / (2 l1) (law of
  /// cosines).
  double l1 = 0, l2 = 0, inv_l2 = 0, l1l1_less_l2l2 = 0, inv_2l1 = 0;
  /// s2's stop function is a hinge: its axis (reference cross), the transposed cross
  /// (axis, Z x axis, Z) that hinge frames are built from, and the cosine of the largest
  /// flexion less the tolerance.
  bool hinge = false;
  Vec3 hinge_axis{1, 0, 0};
  Mat3 hinge_cross_t{1.0};
  double hinge_cos_limit = -1;
  /// s1's stop function is a ball: per quadrant of (X, Y) signs (index: [x < 0] + 2 [y < 0])
  /// a cosine of the swing from rest above which the direction is admissible for certain
  /// (inside the smaller of the quadrant's two limits, with a guard); +inf: always ask the
  /// stop function.
  bool ball = false;
  std::array<double, 4> ball_accept{};
  /// The segments beyond the moved joint (moving rigidly with s2), in preorder, and their
  /// distal joints (whose locations become invalid).
  std::size_t beyond_count = 0;
  std::array<SegmentName, kBodySegmentCount> beyond{};
  std::array<JointName, kBodySegmentCount> beyond_joints{};
  /// When there are at most kCachedBeyond of them, their frames in s2's cross. The relations
  /// hold while s2's frame and theirs are the ones the fast path wrote last (`written`, s2's
  /// first), so that those frames are remade from a fixed relation instead of turned again
  /// (no drift to correct). More segments are turned by the rigid motion each time.
  static constexpr std::size_t kCachedBeyond = 4;
  bool relations_known = false;
  std::array<Mat3, kCachedBeyond> relation{};
  std::array<Mat3, kCachedBeyond + 1> written{};
  /// The last twist seen for s1 and s2 and their twist bases turned by it (frame_for's last
  /// factor), so that an unchanged twist needs no cos/sin.
  std::array<double, 2> twisted_tau{std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::quiet_NaN()};
  std::array<Mat3, 2> twisted{Mat3(1.0), Mat3(1.0)};
};

}  // namespace labansim::body
