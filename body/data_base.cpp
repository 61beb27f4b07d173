#include "body/data_base.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

namespace labansim::body {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
constexpr std::size_t at(JointName j) { return static_cast<std::size_t>(index(j)); }

}  // namespace

Mat3 untwisted_at(const Mat3& rest_relation, const Vec3& t) {
  return minimal_rotation(rest_relation[2], t, rest_relation[1]) * rest_relation;
}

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
