// §3 the standard position: BodyDataBase::standard, the data base dimensioned from the
// published tables (anthropometry.hpp) for a height and a mass, with a body file's overrides
// (body_file.hpp) applied, standing on the floor (docs/body.md).
#include <algorithm>
#include <cmath>

#include "body/body_file.hpp"
#include "body/data_base.hpp"
#include "body/enclosure.hpp"

namespace labansim::body {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
constexpr std::size_t at(JointName j) { return static_cast<std::size_t>(index(j)); }

// §3.1: X in the vertical plane perpendicular to the room's Y axis, with a positive forward
// component; up when Z points forward (or backward); forward when Z is along Y.
Mat3 standard_cross(const Vec3& z) {
  Vec3 x(z.z, 0.0, -z.x);
  if (glm::length(x) < 1e-12) {
    x = Vec3(1, 0, 0);
  } else {
    x = glm::normalize(x);
    if (x.x < -1e-12 || (std::abs(x.x) <= 1e-12 && x.z < 0)) x = -x;
  }
  return Mat3(x, glm::cross(z, x), z);
}

Vec3 room_vector(RoomDirection d, Side side) {
  switch (d) {
    case RoomDirection::forward:
      return {1, 0, 0};
    case RoomDirection::backward:
      return {-1, 0, 0};
    case RoomDirection::up:
      return {0, 0, 1};
    case RoomDirection::down:
      return {0, 0, -1};
    case RoomDirection::left:
      return {0, 1, 0};
    case RoomDirection::right:
      return {0, -1, 0};
    case RoomDirection::medial:
      return {0, side == Side::right ? 1.0 : -1.0, 0};
    case RoomDirection::lateral:
      return {0, side == Side::right ? -1.0 : 1.0, 0};
  }
  return {};
}

// The table limit toward a room direction (the best-aligned entry), radians.
double limit_along(const RangeOfMotion& r, const Vec3& room_dir, Side side) {
  double best = -2, value = 0;
  for (const auto& [d, deg] : r.limits) {
    const double c = glm::dot(room_vector(d, side), room_dir);
    if (c > best) {
      best = c;
      value = deg * kDegree;
    }
  }
  return best > 0.5 ? value : 0.0;
}

SegmentName reference_of(SegmentName s, const Rooting& anatomical) {
  if (s == SegmentName::left_pelvic_link || s == SegmentName::right_pelvic_link) {
    return SegmentName::pelvis;
  }
  const auto p = anatomical.proximal_segment(anatomical_ends(s).proximal);
  return p ? *p : SegmentName::whole_body;
}

// Rest joint positions: the table's directions with the (possibly overridden) lengths,
// walked from center_hip (the body not yet set on the floor).
std::array<Vec3, kBodyJointCount> rest_positions(const BodyOverrides& overrides,
                                                 const Rooting& anatomical) {
  const double H = overrides.height;
  const auto& table = standard_joint_fractions();
  std::array<Vec3, kBodyJointCount> rest{};
  rest[at(JointName::center_hip)] = table[at(JointName::center_hip)] * H;
  for (JointName j : anatomical.preorder()) {
    for (SegmentName s : anatomical.distal_segments(j)) {
      const auto e = anatomical_ends(s);
      const Vec3 d = table[at(e.distal)] - table[at(e.proximal)];
      double len = glm::length(d) * H;
      const auto it = overrides.segments.find(s);
      if (it != overrides.segments.end() && it->second.distance) len = *it->second.distance;
      rest[at(e.distal)] = rest[at(e.proximal)] + glm::normalize(d) * len;
    }
  }
  return rest;
}

// The fixed data of body segment `s` that its own rest frame gives: ends, length, cross and
// local directions, mass and centroid, twist limits, surface and enclosure, reference.
void dimension(Segment& seg, SegmentName s, const std::array<Vec3, kBodyJointCount>& rest,
               const BodyOverrides& overrides, const Rooting& anatomical) {
  const double H = overrides.height;
  const auto& table = standard_joint_fractions();
  const auto e = anatomical_ends(s);
  const SegmentSpec& spec = segment_spec(s);
  const Side side = side_of(e.distal);
  seg.name = s;
  seg.proximal = e.proximal;
  seg.distal = e.distal;
  const Vec3 table_d = (table[at(e.distal)] - table[at(e.proximal)]) * H;
  seg.distance = glm::length(rest[at(e.distal)] - rest[at(e.proximal)]);
  const Mat3 r0 = standard_cross(glm::normalize(table_d));
  const Mat3 r0t = glm::transpose(r0);
  seg.frame = r0;
  seg.local_directions = {r0t * Vec3(1, 0, 0), r0t * Vec3(0, 1, 0), r0t * Vec3(0, 0, 1)};
  seg.mass = spec.mass_fraction * overrides.mass;
  seg.centroid = Vec3(0, 0, spec.centroid_fraction * seg.distance);
  seg.twist = {spec.range.twist_medial * kDegree, -spec.range.twist_lateral * kDegree, 0};
  // Positive twist turns X toward Y: medial when Y points medially.
  const Vec3 y_room = r0[1];
  if (glm::dot(y_room, room_vector(RoomDirection::medial, side)) < -0.5 ||
      (side == Side::center && y_room.y < -0.5)) {
    seg.twist = {spec.range.twist_lateral * kDegree, -spec.range.twist_medial * kDegree, 0};
  }
  // Surface: table spheres in room fractions -> the segment's cross, stretched with length.
  const double stretch = seg.distance / glm::length(table_d);
  for (const SphereSpec& sp : spec.surface) {
    Sphere sphere;
    Vec3 local = r0t * (sp.centre * H - table[at(e.proximal)] * H);
    local.z *= stretch;
    sphere.origin = local;
    sphere.radius = sp.radius * H;
    for (const FeatureSpec& f : sp.features) {
      sphere.features.push_back({std::string(f.name), glm::normalize(r0t * f.direction)});
    }
    seg.surface.push_back(std::move(sphere));
  }
  seg.enclosure = enclosing_sphere(seg.surface, seg.distance);
  seg.reference = reference_of(s, anatomical);
}

// What needs every rest frame: the segment's rest relation to its reference (whose rest frame
// is `ref0`), its stop function from the table, its twist reference and base.
void relate(Segment& seg, const Mat3& ref0) {
  seg.rest_relation = glm::transpose(ref0) * seg.frame;
  const SegmentSpec& spec = segment_spec(seg.name);
  const Side side = side_of(seg.distal);
  StopFunction& stop = seg.stop;
  stop.kind = spec.range.kind;
  stop.rest = seg.rest_relation[2];
  stop.x = seg.rest_relation[0];
  stop.y = seg.rest_relation[1];
  const Vec3 x_room = seg.frame[0], y_room = seg.frame[1];
  stop.plus_x = limit_along(spec.range, x_room, side);
  stop.minus_x = limit_along(spec.range, -x_room, side);
  stop.plus_y = limit_along(spec.range, y_room, side);
  stop.minus_y = limit_along(spec.range, -y_room, side);
  if (stop.kind == StopKind::hinge) {
    const Vec3 flex_room = room_vector(spec.range.limits.front().first, side);
    stop.flexion_toward = glm::dot(flex_room, x_room) > 0.5    ? stop.x
                          : glm::dot(flex_room, -x_room) > 0.5 ? -stop.x
                          : glm::dot(flex_room, y_room) > 0.5  ? stop.y
                                                               : -stop.y;
    stop.flexion_max = spec.range.limits.front().second * kDegree;
  }
  seg.orientation = stop.rest * seg.distance;
  seg.twist_reference = stop.rest;
  if (seg.name == SegmentName::left_upper_arm || seg.name == SegmentName::right_upper_arm) {
    // Arm out to the side: the lateral room direction in the reference cross at rest.
    seg.twist_reference = glm::transpose(ref0) * room_vector(RoomDirection::lateral, side);
  }
  seg.twist_base = untwisted_at(seg.rest_relation, seg.twist_reference);
}

// A body file's values for one segment, over the table's.
void apply_override(Segment& seg, const SegmentOverride& o) {
  StopFunction& stop = seg.stop;
  if (o.mass) seg.mass = *o.mass;
  if (o.centroid) seg.centroid = Vec3(0, 0, *o.centroid * seg.distance);
  if (o.twist_positive) seg.twist.positive_limit = *o.twist_positive * kDegree;
  if (o.twist_negative) seg.twist.negative_limit = *o.twist_negative * kDegree;
  if (o.stop) {
    stop.kind = o.stop->kind;
    stop.plus_x = o.stop->plus_x * kDegree;
    stop.minus_x = o.stop->minus_x * kDegree;
    stop.plus_y = o.stop->plus_y * kDegree;
    stop.minus_y = o.stop->minus_y * kDegree;
    if (o.stop->kind == StopKind::hinge) stop.flexion_max = o.stop->flexion * kDegree;
  }
}

// The height of the lowest point of the feet (joints and sphere bottoms) in the pose as it is.
double lowest_foot_point(const BodyDataBase& db) {
  double lowest = 1e300;
  for (SegmentName f : {SegmentName::left_foot, SegmentName::right_foot}) {
    for (std::size_t k = 0; k < db.segment(f).surface.size(); ++k) {
      lowest = std::min(lowest, db.sphere_centre(f, k).z - db.segment(f).surface[k].radius);
    }
    lowest = std::min(lowest, db.position(anatomical_ends(f).distal).z);
    lowest = std::min(lowest, db.position(anatomical_ends(f).proximal).z);
  }
  return lowest;
}

}  // namespace

BodyDataBase BodyDataBase::standard(double height, double mass) {
  BodyOverrides o;
  o.height = height;
  o.mass = mass;
  return standard(o);
}

BodyDataBase BodyDataBase::standard(const BodyOverrides& overrides) {
  // The default figure (no body file, height or mass) is built once per process and copied
  // after: building runs the enclosures' Badoiu-Clarkson iterations for 23 segments, a few
  // million instructions, every simulation (docs/performance.md "Sixth round"). A copy of the
  // data base is the data base (simulations copy it already).
  if (overrides == BodyOverrides{}) {
    static const BodyDataBase kDefault = built(overrides);
    return kDefault;
  }
  return built(overrides);
}

BodyDataBase BodyDataBase::built(const BodyOverrides& overrides) {
  BodyDataBase db;
  db.height_ = overrides.height;
  const Rooting anatomical;
  const std::array<Vec3, kBodyJointCount> rest = rest_positions(overrides, anatomical);
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    dimension(db.segments_[at(s)], s, rest, overrides, anatomical);
  }
  // Relations and stop functions need every rest frame.
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    Segment& seg = db.segments_[at(s)];
    const Mat3 ref0 = seg.reference == SegmentName::whole_body
                          ? Mat3(1.0)
                          : db.segments_[at(seg.reference)].frame;
    relate(seg, ref0);
    const auto it = overrides.segments.find(s);
    if (it != overrides.segments.end()) apply_override(seg, it->second);
  }

  // What is kept per segment for the pose (twisted_points(), placed_points()): the segments'
  // points are final now.
  for (std::size_t i = 0; i < static_cast<std::size_t>(kBodySegmentCount); ++i) {
    db.points_at_[i + 1] =
        db.points_at_[i] + static_cast<std::uint32_t>(db.segments_[i].surface.size() + 2);
  }
  db.twisted_.resize(db.points_at_.back());
  db.placed_.resize(db.points_at_.back());

  // Feet flat on the floor: the lowest point of the feet (joints and sphere bottoms) at z = 0.
  for (int i = 0; i < kBodySegmentCount; ++i)
    db.pose_.frames[static_cast<std::size_t>(i)] = db.segments_[static_cast<std::size_t>(i)].frame;
  db.pose_.root_position = rest[at(JointName::center_hip)];
  db.invalidate_all();
  db.pose_.root_position.z -= lowest_foot_point(db);
  db.invalidate_all();

  db.total_mass_ = 0;
  for (const Segment& s : db.segments_) db.total_mass_ += s.mass;
  for (int i = 0; i < kJointCount; ++i) {
    Joint& j = db.joints_[static_cast<std::size_t>(i)];
    j.name = joint_at(i);
  }
  for (JointName j : {JointName::left_ankle, JointName::right_ankle, JointName::left_end_of_foot,
                      JointName::right_end_of_foot}) {
    db.joints_[at(j)].location.forbidden = {Vec3(0, 0, -1)};  // §3.2: cannot move downward
  }
  for (const auto& [j, o] : overrides.joints) {
    if (o.forbidden) db.joints_[at(j)].location.forbidden = *o.forbidden;
  }
  db.reroot(JointName::center_hip);
  db.begin_cycle();
  return db;
}

}  // namespace labansim::body
