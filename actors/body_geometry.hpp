#pragma once
// What the joint processors need to know about the body's shape, asked through the BodyPort:
// paths between joints, chain lengths, the §2.2.1 surface points, and which joints transmit
// rotations (§4.2.1's "universal joint" hinges).
#include <vector>

#include "actors/body_port.hpp"
#include "body/surface_geometry.hpp"
#include "messages/direction_description.hpp"

namespace labansim::actors {

/// The joints from `from` to `to` along the body tree, both included.
std::vector<body::JointName> body_path(const body::Rooting& rooting, body::JointName from,
                                       body::JointName to);

/// The segment joining two adjacent joints of a path (asserted adjacent).
body::SegmentName segment_of(body::JointName a, body::JointName b);

/// The sum of the segment lengths along a path: the reach of the chain held straight.
double chain_length(BodyPort& port, const std::vector<body::JointName>& path);

/// The largest angle (radians) a segment can make with its rest direction in its reference
/// cross: a hinge's flexion maximum, a ball's largest swing, 0 for a rigid link, pi when free.
double max_flexion(const body::Segment& segment);

/// Our model (docs/execution.md): the closest the end of a chain can come to its start, every
/// intermediate joint folded to its largest flexion in one plane, the folds accumulated from
/// the start (exact for two segments: the law of cosines at the middle joint).
double min_reach(BodyPort& port, const std::vector<body::JointName>& path);

/// A §2.2.1 surface made concrete (body/surface_geometry.hpp).
using SurfacePoint = body::SurfacePoint;

/// The §2.2.1 surface `surface` as the port shows the body now: the point at its displacement
/// along the body path from the part's proximal to its distal joint (body::place_along over
/// the path's segment lengths) and the direction from bone to skin at its turn
/// (body::surface_normal; the axis is the part's, from its proximal to its distal joint, or the
/// containing segment's when they coincide), mirrored for a part on the right side only.
SurfacePoint surface_point(BodyPort& port, const messages::Surface& surface);

/// §4.2.1: elbows, wrists, knees and ankles are hinge connections whose "universal joint"
/// property transmits a rotation of the distal segment to the proximal one; the ball joints
/// (hips, shoulders, head) and the spine absorb rotations up to their maxima.
bool transmits_rotation(body::JointName j);

/// The room direction of a segment's cross axis (its Z: from its anatomical proximal joint to
/// its distal one).
body::Vec3 segment_axis(BodyPort& port, body::SegmentName s);

}  // namespace labansim::actors
