#pragma once
// §5.2.2 contact achievement, what the delegate and the monitor share beyond the five steps:
// the chain that carries a contact displacement (the delegate's augmented scope, as its
// direction sign's MOVE), and a sliding body place's point on its segment's surface (§5.2
// `location = sliding`). docs/contacts.md gives every choice.
#include <functional>
#include <optional>
#include <vector>

#include "actors/engine.hpp"
#include "body/geometry.hpp"
#include "body/segment.hpp"
#include "body/skeleton.hpp"

namespace labansim::actors {

/// §5.2.2 "as if the joint itself were situated at the virtual contact point": the MOVEs that
/// carry a contact displacement. The paper is silent; our choice: first from `near`, the
/// direction instruction's fixed end cut to three segments (`move_fixed_end`, what the
/// contact always used); when the target lies out of that chain's reach, on from
/// `whole`, the delegate's augmented scope joint (its sign's proximal joint, or the included
/// joint nearest the root): the whole chain the sign's MOVE and bends move, any length (the
/// long-chain MOVE of body/). `whole` is `near` when the augmented scope joint does not lie
/// toward the root from the joint under the rooting.
struct ContactChain {
  body::JointName near;
  body::JointName whole;
};
ContactChain contact_chain(const body::Rooting& rooting, body::JointName fixed_end,
                           body::JointName augmented_scope_joint, body::JointName joint);
/// The same for a delegate's pair: its fixed end and augmented scope joint.
ContactChain contact_chain(const body::Rooting& rooting, const ExecutionState& pair,
                           body::JointName joint);

/// The closest point of a surface to a point, and the outward normal there.
struct SurfaceHit {
  body::Vec3 point{0.0};
  body::Vec3 normal{0, 0, 1};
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
std::optional<SurfaceHit> closest_point_on_spheres(const std::vector<body::Sphere>& spheres,
                                                   const body::Vec3& origin,
                                                   const body::Mat3& cross, const body::Vec3& p);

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
body::Vec3 slide_on_spheres(const std::vector<body::Sphere>& spheres, const body::Vec3& origin,
                            const body::Mat3& cross, const body::Vec3& start,
                            const std::function<body::Vec3(const body::Vec3&)>& other);

}  // namespace labansim::actors
