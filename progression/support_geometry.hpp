#pragma once
// The geometry the progression processor works with, through a BodyPort (it never touches the
// data base): a foot's floor points, placing a leg (§3.3 MOVE of the ankle from the hip, the
// two-segment linkage; ROTATE of the foot about the ankle), and the support polygon of §6.2.
#include <vector>

#include "actors/body_port.hpp"

namespace labansim::progression {

using body::Mat3;
using body::Vec3;

/// A support joint and what hangs below it: an ankle, its foot and toe joint, its leg.
struct Leg {
  body::JointName ankle = body::JointName::left_ankle;
  body::JointName hip = body::JointName::left_hip;
  body::JointName knee = body::JointName::left_knee;
  body::JointName toe = body::JointName::left_end_of_foot;
  body::SegmentName foot = body::SegmentName::left_foot;
  body::SegmentName thigh = body::SegmentName::left_thigh;
  body::SegmentName shank = body::SegmentName::left_shank;
};
/// The leg of an ankle (left_ankle or right_ankle).
Leg leg_of(body::JointName ankle);

/// Chosen: a sphere touches the floor when its lowest point is within 1 mm of z = 0.
inline constexpr double kFloorTolerance = 1e-3;

/// The floor points (z = 0) below the foot's surface spheres that touch the floor.
std::vector<Vec3> floor_points(actors::BodyPort& port, body::SegmentName foot);
/// The floor points below every sphere of the foot, touching or not (its contact area when flat).
std::vector<Vec3> sole_points(actors::BodyPort& port, body::SegmentName foot);
/// The centre of the foot's contact area: the mean of its sole points.
Vec3 contact_centre(actors::BodyPort& port, body::SegmentName foot);
/// The centre of the foot's foremost (toe) sphere, about which a heel lifts.
Vec3 toe_pivot(actors::BodyPort& port, body::SegmentName foot);

/// Places a leg: MOVE its ankle to `ankle` with the hip as fixed end; ROTATE the leg about the
/// line from hip to ankle so that the knee lies in the plane of that line and the foot's
/// forward (the swivel of the two-segment linkage, chosen: the knee points over the toes);
/// then ROTATE the foot about the ankle to the world frame `frame`. Returns what was not done:
/// metres of the MOVE plus radians of the foot's ROTATE (0 when both completed).
/// `swivel_offset` turns the knee that many radians about the line from hip to ankle beyond
/// that (positive: counterclockwise seen from the hip toward the ankle).
double leg_residual(actors::BodyPort& port, const Leg& leg, const Vec3& ankle, const Mat3& frame,
                    double swivel_offset = 0);
/// leg_residual(...) below 1e-6.
bool place_leg(actors::BodyPort& port, const Leg& leg, const Vec3& ankle, const Mat3& frame,
               double swivel_offset = 0);

/// Convex hull of points' horizontal projections, counter-clockwise (z = 0).
std::vector<Vec3> convex_hull(std::vector<Vec3> points);
/// True when horizontal point `p` lies in the hull (a segment or a point when degenerate)
/// within `tolerance` metres.
bool inside(const std::vector<Vec3>& hull, const Vec3& p, double tolerance = 1e-9);
/// The hull's point nearest `p` (horizontal), moved `margin` metres toward its centroid.
Vec3 nearest_inside(const std::vector<Vec3>& hull, const Vec3& p, double margin);

}  // namespace labansim::progression
