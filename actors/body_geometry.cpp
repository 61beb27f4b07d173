#include "actors/body_geometry.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace labansim::actors {

using body::JointName;
using body::SegmentName;
using body::Vec3;

std::vector<JointName> body_path(const body::Rooting& rooting, JointName from, JointName to) {
  const auto up = rooting.path_to_root(from), down = rooting.path_to_root(to);
  // The nearest common ancestor is the first joint of `up` that is also on `down`.
  std::vector<JointName> path;
  for (JointName j : up) {
    path.push_back(j);
    const auto it = std::find(down.begin(), down.end(), j);
    if (it != down.end()) {
      for (auto back = std::make_reverse_iterator(it); back != down.rend(); ++back)
        path.push_back(*back);
      break;
    }
  }
  return path;
}

SegmentName segment_of(JointName a, JointName b) {
  const auto s = body::segment_between(a, b);
  assert(s && "segment_of: joints are not adjacent");
  return s.value_or(SegmentName::room);
}

double chain_length(BodyPort& port, const std::vector<JointName>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i)
    l += port.segment(segment_of(path[i - 1], path[i])).distance;
  return l;
}

double max_flexion(const body::Segment& segment) {
  const auto& s = segment.stop;
  switch (s.kind) {
    case body::StopKind::free:
      return body::kPi;
    case body::StopKind::rigid:
      return 0;
    case body::StopKind::hinge:
      return s.flexion_max;
    case body::StopKind::ball:
      return std::max({s.plus_x, s.minus_x, s.plus_y, s.minus_y});
  }
  return 0;
}

double min_reach(BodyPort& port, const std::vector<JointName>& path) {
  if (path.size() < 2) return 0;
  double r = port.segment(segment_of(path[0], path[1])).distance;
  for (std::size_t i = 2; i < path.size(); ++i) {
    const auto& s = port.segment(segment_of(path[i - 1], path[i]));
    // Law of cosines: the new segment turns by its flexion maximum away from straight.
    const double b = s.distance, theta = max_flexion(s);
    r = std::sqrt(std::max(0.0, r * r + b * b + 2 * r * b * std::cos(theta)));
  }
  return r;
}

Vec3 segment_axis(BodyPort& port, SegmentName s) { return port.cross(s)[2]; }

SurfacePoint surface_point(BodyPort& port, const messages::Surface& surface) {
  const auto& rooting = port.rooting();
  const auto path = body_path(rooting, surface.body_part.proximal, surface.body_part.distal);
  SurfacePoint out;
  if (path.size() < 2) {
    out.point = port.position(path.front());
    return out;
  }
  std::vector<double> lengths;
  for (std::size_t i = 1; i < path.size(); ++i)
    lengths.push_back(port.segment(segment_of(path[i - 1], path[i])).distance);
  const body::PlaceAlong place =
      body::place_along(lengths, boost::rational_cast<double>(surface.displacement));
  const SegmentName seg = segment_of(path[place.k], path[place.k + 1]);
  const Vec3 a = port.position(path[place.k]), b = port.position(path[place.k + 1]);
  out.point = a + place.t * (b - a);
  out.segment = seg;
  const auto ends = body::anatomical_ends(seg);
  out.along = glm::length(out.point - port.position(ends.proximal));

  Vec3 axis = port.position(path.back()) - port.position(path.front());
  axis = glm::length(axis) > 1e-9 ? glm::normalize(axis) : segment_axis(port, seg);
  const body::Mat3 cross = port.cross(seg);
  const Vec3 forward = port.segment(seg).local_directions.forward;
  const bool right = body::side_of(surface.body_part.proximal) == body::Side::right ||
                     body::side_of(surface.body_part.distal) == body::Side::right;
  const bool left = body::side_of(surface.body_part.proximal) == body::Side::left ||
                    body::side_of(surface.body_part.distal) == body::Side::left;
  out.normal = body::surface_normal(axis, cross, forward,
                                    boost::rational_cast<double>(surface.point), right && !left);
  return out;
}

bool transmits_rotation(JointName j) {
  switch (j) {
    case JointName::left_elbow:
    case JointName::right_elbow:
    case JointName::left_wrist:
    case JointName::right_wrist:
    case JointName::left_knee:
    case JointName::right_knee:
    case JointName::left_ankle:
    case JointName::right_ankle:
      return true;
    default:
      return false;
  }
}

}  // namespace labansim::actors
