#pragma once
// §6.1 "When the shape description is a movement, it defines the (approximate) path of the
// center of gravity": a whole-body shape description of the progression stream laid on the
// floor, and the steps that follow it by the midpoint rule of Figure 6.1 ("require the midpoint
// of the path of the center of gravity during a step to lie on the global shape path").
// Plain data and free functions; the processor's side is PathFollowing (path_following.hpp).
#include <optional>
#include <vector>

#include "body/geometry.hpp"
#include "messages/instructions.hpp"

namespace labansim::progression {

using body::Mat3;
using body::Vec3;
using messages::Rational;

/// A shape path laid in the room: the curve through the shape's points (a Catmull-Rom spline,
/// chosen: it passes through every point and turns smoothly), sampled densely, on the floor.
struct LaidPath {
  Rational start{0}, end{0};  ///< the shape description's interval
  std::vector<Vec3> samples;  ///< points of the curve in the room, z = 0
  std::vector<double> arc;    ///< arc length at each sample (metres), on the floor
  /// The path's z at each sample, from its first point's (metres): §6.1 "the path is defined in
  /// three dimensions"; the centre of gravity's rise along the path (PathFollowing).
  std::vector<double> heights;

  double length() const { return arc.empty() ? 0.0 : arc.back(); }
  /// The point at arc length `s`; beyond the ends the path goes on along its end tangents
  /// (chosen: steps that outlast the path keep its last direction).
  Vec3 point(double s) const;
  /// The unit tangent at arc length `s`.
  Vec3 tangent(double s) const;
  /// The path's z at arc length `s` from its first point's; beyond the ends the end's.
  double height(double s) const;
};

/// Samples per segment of the spline between two of the shape's points (fewer when the shape
/// has so many points that the path would hold more than kMaxSamples).
inline constexpr std::size_t kSamplesPerSegment = 64;
inline constexpr std::size_t kMaxSamples = 1 << 16;
/// A path whose points reach farther than this from its first point (metres) is not laid.
inline constexpr double kMaxPathReach = 1e4;

/// Lays `shape` (vectors in the whole body's cross of axes, X forward, Y left, Z up: the samples
/// are its projection onto the floor, `heights` its z) so that its first point is `origin`,
/// with the stance `stance`. A path of fewer than two distinct points has no samples.
LaidPath lay_path(const messages::ShapeDescription& shape, const Rational& start,
                  const Vec3& origin, const Mat3& stance);

/// §6.1 midpoint rule: the arc length of the first point m of the path past `after` at which
/// the distance from `c0` rises through `half` (half the step length): the step from c0 to
/// 2m − c0 then has its midpoint on the path. None when the path is empty.
std::optional<double> midpoint_arc(const LaidPath& path, const Vec3& c0, double half, double after);

/// One support sign under a shape path: the centre of gravity goes from c0 to c1 (straight,
/// its midpoint `mid` on the path); `yaw` is the stance's facing at the midpoint (the step's
/// direction, read in the stance, along the chord).
struct PathStep {
  std::size_t path = 0;  ///< index of the LaidPath
  Vec3 c0{0.0}, mid{0.0}, c1{0.0};
  double mid_arc = 0;
  double yaw = 0;        ///< radians about +Z, room frame
  double yaw_begin = 0;  ///< the facing when the sign begins
  double yaw_end = 0;    ///< the facing when it ends
};

/// The angle about +Z of a horizontal vector.
double yaw_of(const Vec3& v);

}  // namespace labansim::progression
