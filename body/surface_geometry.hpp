#pragma once
// Geometry of a segment's surface (§3.1 spheres) and of §2.2.1 surface points, on body data
// alone: what the joint processors and the monitor's contact processing both compute, so that
// both see the same points (docs/contacts.md, docs/execution.md "Surface points"). Every
// function is pure; positions and crosses come from the caller (a data base, a port, or the
// pose of another figure).
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "body/geometry.hpp"
#include "body/segment.hpp"

namespace labansim::body {

/// The closest point of a surface to a point, and the outward normal there.
struct SurfaceHit {
  Vec3 point{0.0};
  Vec3 normal{0, 0, 1};
  /// The radius of the (joined) sphere the point lies on: its centre is point - radius normal.
  double radius = 0;
};

/// §5.2 a sliding body place: the point of a segment's surface nearest `p`, and the outward
/// normal there (room). The surface is that of its §3.1 spheres (centres in the segment's
/// cross `cross` with origin `origin`) joined in their order: between two consecutive spheres
/// every sphere whose centre and radius are interpolated linearly (our choice: the body's
/// spheres are beads along a segment, a forearm's 9 cm apart with 3 cm radii; docs/contacts.md).
/// Outside the surface this is its nearest point; `p` inside, the point over the sphere it
/// lies deepest in. nullopt with no sphere, or `p` at that sphere's centre.
std::optional<SurfaceHit> closest_point_on_spheres(const std::vector<Sphere>& spheres,
                                                   const Vec3& origin, const Mat3& cross,
                                                   const Vec3& p);

/// Rounds of nearest points between a sliding active body place and its object.
inline constexpr int kSlideRounds = 8;

/// The points between two consecutive spheres at which slide_on_spheres samples the joined
/// surface for the part of it nearest the other place (and each sphere itself).
inline constexpr int kSlideSamples = 8;

/// §5.2 a sliding *active* body place after the contact time (docs/contacts.md, "Sliding
/// active places"): from the sign's point `start`, alternately the other place's point nearest
/// the body point (`other`) and the segment's surface point nearest that, until the body point
/// moves less than 1e-9 m or kSlideRounds rounds. Those rounds find a local pair: the joined
/// surface is also sampled (each sphere, and kSlideSamples - 1 spheres between consecutive
/// ones), and when a sample lies nearer the other place (deeper in it) by more than 0.01 mm
/// the rounds start again from it; the nearer (deeper) of the two ends is the point. The
/// delegate and the monitor run the same rounds, so they see the same point.
Vec3 slide_on_spheres(const std::vector<Sphere>& spheres, const Vec3& origin, const Mat3& cross,
                      const Vec3& start, const std::function<Vec3(const Vec3&)>& other);

/// The point (room) of `sphere` (its centre in the cross `cross` with origin `origin`) nearest
/// `toward`: the centre pushed out by the radius toward it (the centre itself when it is there).
Vec3 sphere_point_toward(const Sphere& sphere, const Vec3& origin, const Mat3& cross,
                         const Vec3& toward);

/// A §2.2.1 surface made concrete: "a point along that body part as a fraction of the total
/// distance from the proximal joint to the distal joint" and "a direction to proceed from the
/// bone to the skin ... as a fraction of full rotation from a zero position".
struct SurfacePoint {
  /// The point on the bone (the straight line of the containing segment), room coordinates.
  Vec3 point{0.0};
  /// The unit direction from bone to skin, room coordinates.
  Vec3 normal{1, 0, 0};
  /// The segment containing the point (the one along the body path at that arc length).
  SegmentName segment = SegmentName::room;
  /// Distance of `point` from the segment's anatomical proximal joint.
  double along = 0;
};

/// Where §2.2.1's "fraction of the total distance" falls on a body path of segments with the
/// lengths `lengths` (path order, at least one): the segment `k` (0-based: from the path's
/// joint k to joint k + 1) holding arc length `fraction` x the sum of the lengths, and the
/// fraction `t` of that segment's length (in [0, 1]; 0 for a segment of length 0) where it
/// lies. Arc lengths beyond the sum fall on the last segment.
struct PlaceAlong {
  std::size_t k = 0;
  double t = 0;
};
PlaceAlong place_along(std::span<const double> lengths, double fraction);

/// §2.2.1's direction from bone to skin, our choices (docs/execution.md "Surface points"): the
/// zero direction is the containing segment's conventional front (`forward`, its §3.1 local
/// direction, in its cross `cross`) made perpendicular to the unit body-part `axis` (any
/// perpendicular when it is along it); the direction is that turned about `axis` by `turn` x
/// 2 pi, clockwise for the right side (`right`) so that a quarter turn is medial on both sides.
Vec3 surface_normal(const Vec3& axis, const Mat3& cross, const Vec3& forward, double turn,
                    bool right);

}  // namespace labansim::body
