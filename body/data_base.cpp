#include "body/data_base.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

#include "body/body_file.hpp"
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

}  // namespace

namespace {
// The cross that counts as untwisted when the segment points along `t`: the rest cross swung
// minimally from rest to t.
Mat3 untwisted_at(const Mat3& rest_relation, const Vec3& t) {
  return minimal_rotation(rest_relation[2], t, rest_relation[1]) * rest_relation;
}
}  // namespace

double twist_of(const Mat3& rest_relation, const Mat3& relation, const Vec3& twist_reference) {
  return twist_from_base(untwisted_at(rest_relation, twist_reference), relation, twist_reference);
}

double twist_from_base(const Mat3& base, const Mat3& relation, const Vec3& twist_reference) {
  return twist_from_base(base, relation[0], relation[2], twist_reference);
}

double twist_from_base(const Mat3& base, const Vec3& relation_x, const Vec3& relation_z,
                       const Vec3& twist_reference) {
  const Mat3 swing = minimal_rotation(twist_reference, relation_z, base[1]);
  // Only the first column of base^T swing^T relation is needed: its angle about Z.
  const Vec3 x = glm::transpose(swing) * relation_x;
  return std::atan2(glm::dot(base[1], x), glm::dot(base[0], x));
}

Mat3 relation_for(const Mat3& rest_relation, const Vec3& v, double tau,
                  const Vec3& twist_reference) {
  const Mat3 base = untwisted_at(rest_relation, twist_reference);
  return minimal_rotation(twist_reference, v, base[1]) * base * rotation_about(Vec3(0, 0, 1), tau);
}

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
  const double H = overrides.height;
  db.height_ = H;
  const Rooting anatomical;
  const auto& table = standard_joint_fractions();

  // Rest joint positions: the table's directions with the (possibly overridden) lengths,
  // walked from center_hip; then the body is set on the floor.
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

  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    const auto e = anatomical_ends(s);
    const SegmentSpec& spec = segment_spec(s);
    const Side side = side_of(e.distal);
    Segment& seg = db.segments_[at(s)];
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

  // Relations and stop functions need every rest frame.
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName s = segment_at(i);
    Segment& seg = db.segments_[at(s)];
    const Mat3 ref0 = seg.reference == SegmentName::whole_body
                          ? Mat3(1.0)
                          : db.segments_[at(seg.reference)].frame;
    seg.rest_relation = glm::transpose(ref0) * seg.frame;
    const SegmentSpec& spec = segment_spec(s);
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
    if (s == SegmentName::left_upper_arm || s == SegmentName::right_upper_arm) {
      // Arm out to the side: the lateral room direction in the reference cross at rest.
      seg.twist_reference = glm::transpose(ref0) * room_vector(RoomDirection::lateral, side);
    }
    seg.twist_base = untwisted_at(seg.rest_relation, seg.twist_reference);
    const auto it = overrides.segments.find(s);
    if (it == overrides.segments.end()) continue;
    const SegmentOverride& o = it->second;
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
  double lowest = 1e300;
  for (SegmentName f : {SegmentName::left_foot, SegmentName::right_foot}) {
    for (std::size_t k = 0; k < db.segment(f).surface.size(); ++k) {
      lowest = std::min(lowest, db.sphere_centre(f, k).z - db.segment(f).surface[k].radius);
    }
    lowest = std::min(lowest, db.position(anatomical_ends(f).distal).z);
    lowest = std::min(lowest, db.position(anatomical_ends(f).proximal).z);
  }
  db.pose_.root_position.z -= lowest;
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

void BodyDataBase::invalidate_all() const {
  for (Joint& j : joints_) j.location.valid = false;
  pose_changed();
}

void BodyDataBase::pose_changed() const {
  joints_[at(JointName::center_of_gravity)].location.valid = false;
  placed_valid_ = 0;
}

void BodyDataBase::reroot(JointName root) {
  const Vec3 p = position(root);
  rooting_ = Rooting(root);
  forget_plans();
  for (OneSegmentPlan& p1 : one_plans_) p1.state = OneSegmentPlan::State::unknown;
  pose_.root_position = p;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    Segment& s = segments_[static_cast<std::size_t>(i)];
    s.proximal = rooting_.proximal_of(s.name);
    s.distal = rooting_.distal_of(s.name);
  }
  for (int i = 0; i < kBodyJointCount; ++i) {
    Joint& j = joints_[static_cast<std::size_t>(i)];
    j.connection.proximal = rooting_.proximal_segment(j.name);
    j.connection.distal = rooting_.distal_segments(j.name);
  }
  // Positions are unchanged; recomputing them from the new root keeps them consistent.
  invalidate_all();
}

std::array<Vec3, kBodyJointCount> BodyDataBase::positions_of(const Pose& p) const {
  std::array<Vec3, kBodyJointCount> out{};
  const auto& order = rooting_.preorder();
  out[at(order[0])] = p.root_position;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const JointName j = order[k];
    const SegmentName s = *rooting_.proximal_segment(j);
    const Vec3 step = p.frames[at(s)][2] * segments_[at(s)].distance;
    const JointName parent = rooting_.proximal_of(s);
    out[at(j)] = out[at(parent)] + (rooting_.forward(s) ? step : -step);
  }
  return out;
}

Vec3 BodyDataBase::locate(JointName j) const {
  Location& loc = joints_[at(j)].location;
  if (loc.valid) return loc.new_;
  if (j == JointName::center_of_gravity) {
    // Kept until the pose changes (pose_changed()): the same segments, the same numbers.
    loc.new_ = weighted_centroids();
    loc.valid = true;
    return loc.new_;
  }
  const auto s = rooting_.proximal_segment(j);
  if (!s) {
    loc.new_ = pose_.root_position;
  } else {
    const Vec3 step = pose_.frames[at(*s)][2] * segments_[at(*s)].distance;
    loc.new_ = position(rooting_.proximal_of(*s)) + (rooting_.forward(*s) ? step : -step);
  }
  loc.valid = true;
  return loc.new_;
}

const Joint& BodyDataBase::joint(JointName j) const {
  position(j);
  return joints_[at(j)];
}

Mat3 BodyDataBase::cross(SegmentName s) const {
  if (s == SegmentName::room) return Mat3(1.0);
  if (s == SegmentName::whole_body) return stance_;
  return pose_.frames[at(s)];
}

Mat3 BodyDataBase::proximal_cross(SegmentName s) const {
  if (index(s) >= kBodySegmentCount) return cross(s);
  return pose_.frames[at(s)] * rotation_about(Vec3(0, 0, 1), -segment(s).twist.current);
}

void BodyDataBase::begin_cycle() {
  for (int i = 0; i < kJointCount; ++i) {
    const Vec3 p = position(joint_at(i));
    joints_[static_cast<std::size_t>(i)].location.previous = p;
  }
}

void BodyDataBase::set_forbidden(JointName j, std::vector<Vec3> directions) {
  joints_[at(j)].location.forbidden = std::move(directions);
  forget_plans();
}

void BodyDataBase::forget_plans() {
  // Marked unknown only: plan_for (two_segment.cpp) starts an unknown plan afresh before it
  // decides it, so this is the same as clearing every plan, without writing them all (the
  // progression processor sets forbidden registers several times per cycle).
  for (TwoSegmentPlan& p : plans_) p.state = TwoSegmentPlan::State::unknown;
}

BodyDataBase::Relation BodyDataBase::relation_of(const Pose& p, SegmentName s) const {
  const Segment& seg = segment(s);
  const Mat3 ref = seg.reference == SegmentName::whole_body ? stance_ : p.frames[at(seg.reference)];
  const Mat3 rel = glm::transpose(ref) * p.frames[at(s)];
  return {rel[2], twist_from_base(seg.twist_base, rel, seg.twist_reference)};
}

Mat3 twisted_base(const Segment& seg, double tau) {
  // base * Rz(tau), column by column: rotating X and Y of the base about its Z.
  const double c = std::cos(tau), sn = std::sin(tau);
  const Mat3& b = seg.twist_base;
  return Mat3(c * b[0] + sn * b[1], -sn * b[0] + c * b[1], b[2]);
}

Mat3 BodyDataBase::frame_for(SegmentName s, const Mat3& reference_frame, const Vec3& v,
                             double tau) const {
  const Segment& seg = segment(s);
  return frame_from_twisted(seg, reference_frame, v, twisted_base(seg, tau));
}

void BodyDataBase::check(const Pose& candidate, const std::bitset<kBodySegmentCount>& changed,
                         std::vector<LimitHit>& hits,
                         const std::bitset<kBodySegmentCount>* moved) const {
  constexpr double kTolerance = 1e-9;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    if (!changed[static_cast<std::size_t>(i)]) continue;
    const SegmentName s = segment_at(i);
    const Segment& seg = segment(s);
    const Relation r = relation_of(candidate, s);
    if (!seg.stop(r.direction, kTolerance)) {
      hits.push_back({LimitKind::stop, s, anatomical_ends(s).distal});
    }
    if (seg.stop.kind != StopKind::free && (r.twist > seg.twist.positive_limit + kTolerance ||
                                            r.twist < seg.twist.negative_limit - kTolerance)) {
      hits.push_back({LimitKind::twist, s, anatomical_ends(s).distal});
    }
  }
  // A joint can have moved only if its proximal segment moved (or the root moved).
  const bool root_moved = candidate.root_position != pose_.root_position;
  auto may_have_moved = [&](int i) {
    if (!moved || root_moved) return true;
    const auto s = rooting_.proximal_segment(joint_at(i));
    return s && (*moved)[static_cast<std::size_t>(index(*s))];
  };
  bool any_forbidden = false;
  for (int i = 0; i < kBodyJointCount; ++i) {
    any_forbidden |=
        !joints_[static_cast<std::size_t>(i)].location.forbidden.empty() && may_have_moved(i);
  }
  if (!any_forbidden) return;
  const auto after = positions_of(candidate);
  for (int i = 0; i < kBodyJointCount; ++i) {
    const Location& loc = joints_[static_cast<std::size_t>(i)].location;
    if (loc.forbidden.empty()) continue;
    const Vec3 d = after[static_cast<std::size_t>(i)] - position(joint_at(i));
    for (const Vec3& f : loc.forbidden) {
      if (glm::dot(d, f) > 1e-9) {
        hits.push_back({LimitKind::forbidden, SegmentName::room, joint_at(i)});
        break;
      }
    }
  }
}

double BodyDataBase::margin(const Pose& candidate,
                            const std::bitset<kBodySegmentCount>& changed) const {
  double m = kPi;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    if (!changed[static_cast<std::size_t>(i)]) continue;
    const Segment& seg = segment(segment_at(i));
    if (seg.stop.kind == StopKind::free) continue;
    const Relation r = relation_of(candidate, seg.name);
    m = std::min({m, seg.stop.margin(r.direction), seg.twist.positive_limit - r.twist,
                  r.twist - seg.twist.negative_limit});
  }
  return m;
}

void BodyDataBase::refresh_relation(SegmentName s) {
  Segment& seg = segments_[at(s)];
  const Relation r = relation_of(pose_, s);
  seg.orientation = r.direction * seg.distance;
  seg.twist.current = r.twist;
}

void BodyDataBase::apply_linkage(const TwoSegmentPlan& plan, JointName end, const Mat3& f1,
                                 const Relation& r1, const Mat3& f2, const Relation& r2,
                                 std::span<const Mat3> beyond) {
  pose_.frames[at(plan.s1)] = f1;
  pose_.frames[at(plan.s2)] = f2;
  for (std::size_t k = 0; k < plan.beyond_count; ++k) {
    pose_.frames[at(plan.beyond[k])] = beyond[k];
    joints_[at(plan.beyond_joints[k])].location.valid = false;
  }
  for (auto [s, r] : {std::pair{plan.s1, r1}, std::pair{plan.s2, r2}}) {
    Segment& seg = segments_[at(s)];
    seg.orientation = r.direction * seg.distance;
    seg.twist.current = r.twist;
  }
  pose_changed();
  // What position() would compute (both segments are traversed forward): the fixed end has
  // not moved.
  Location& m = joints_[at(plan.mid)].location;
  m.new_ = position(plan.fixed) + f1[2] * plan.l1;
  m.valid = true;
  Location& e = joints_[at(end)].location;
  e.new_ = m.new_ + f2[2] * plan.l2;
  e.valid = true;
}

void BodyDataBase::apply_one_segment(const OneSegmentPlan& plan, JointName end,
                                     std::span<const Mat3> frames,
                                     std::span<const Relation> changed, const Vec3& end_position) {
  pose_.frames[at(plan.segment)] = frames[0];
  for (std::size_t k = 0; k < plan.beyond_count; ++k) {
    pose_.frames[at(plan.beyond[k])] = frames[k + 1];
    joints_[at(plan.beyond_joints[k])].location.valid = false;
  }
  for (std::size_t c = 0; c < changed.size(); ++c) {
    Segment& seg = segments_[at(plan.changed[c])];
    seg.orientation = changed[c].direction * seg.distance;
    seg.twist.current = changed[c].twist;
  }
  pose_changed();
  Location& e = joints_[at(end)].location;
  e.new_ = end_position;
  e.valid = true;
}

void BodyDataBase::commit(const Pose& p, const std::bitset<kBodySegmentCount>& changed) {
  pose_ = p;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    if (changed[static_cast<std::size_t>(i)]) refresh_relation(segment_at(i));
  }
  invalidate_all();
}

}  // namespace labansim::body
