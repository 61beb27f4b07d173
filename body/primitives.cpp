#include "body/primitives.hpp"

#include <algorithm>
#include <cmath>

#include "body/candidate.hpp"

namespace labansim::body {
namespace detail {
namespace {
constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
}  // namespace

std::bitset<kBodySegmentCount> Candidate::changed(const BodyDataBase& db) const {
  std::bitset<kBodySegmentCount> out;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName ref = db.segment(segment_at(i)).reference;
    const std::uint8_t gr = ref == SegmentName::whole_body ? 0 : group[at(ref)];
    out[static_cast<std::size_t>(i)] = group[static_cast<std::size_t>(i)] != gr;
  }
  return out;
}

void rotate_beyond(const BodyDataBase& db, Candidate& c, JointName top, const Mat3& q,
                   std::uint8_t group) {
  // Frames are re-orthonormalised as they are made, so that what is checked is exactly what is
  // committed (near the swing singularity even rounding matters).
  for (JointName j : db.rooting().subtree(top)) {
    const SegmentName s = *db.rooting().proximal_segment(j);
    c.pose.frames[at(s)] = orthonormalized(q * c.pose.frames[at(s)]);
    c.group[at(s)] = group;
  }
}

std::vector<LimitHit> violations(const BodyDataBase& db, const Candidate& c) {
  std::vector<LimitHit> hits;
  std::bitset<kBodySegmentCount> moved;
  for (int i = 0; i < kBodySegmentCount; ++i)
    moved[static_cast<std::size_t>(i)] = c.group[static_cast<std::size_t>(i)] != 0;
  db.check(c.pose, c.changed(db), hits, &moved);
  return hits;
}

bool admissible(const BodyDataBase& db, const Candidate& c) {
  // BodyDataBase::check's tests, returning at the first that fails.
  constexpr double kTolerance = 1e-9;
  const auto changed = c.changed(db);
  for (int i = 0; i < kBodySegmentCount; ++i) {
    if (!changed[static_cast<std::size_t>(i)]) continue;
    const SegmentName s = segment_at(i);
    const Segment& seg = db.segment(s);
    const BodyDataBase::Relation r = db.relation_of(c.pose, s);
    if (!seg.stop(r.direction, kTolerance)) return false;
    if (seg.stop.kind != StopKind::free && (r.twist > seg.twist.positive_limit + kTolerance ||
                                            r.twist < seg.twist.negative_limit - kTolerance))
      return false;
  }
  // A joint can have moved only if its proximal segment moved (or the root moved).
  const bool root_moved = c.pose.root_position != db.pose().root_position;
  bool any_forbidden = false;
  for (int i = 0; i < kBodyJointCount && !any_forbidden; ++i) {
    const JointName j = joint_at(i);
    if (!db.has_forbidden(j)) continue;
    const auto s = db.rooting().proximal_segment(j);
    any_forbidden = root_moved || (s && c.group[at(*s)] != 0);
  }
  if (!any_forbidden) return true;
  const auto after = db.positions_of(c.pose);
  for (int i = 0; i < kBodyJointCount; ++i) {
    const JointName j = joint_at(i);
    if (!db.has_forbidden(j)) continue;
    const Vec3 d = after[static_cast<std::size_t>(i)] - db.position(j);
    for (const Vec3& f : db.forbidden(j)) {
      if (glm::dot(d, f) > 1e-9) return false;
    }
  }
  return true;
}

void commit(BodyDataBase& db, const Candidate& c) { db.commit(c.pose, c.changed(db)); }

double admissible_fraction(const BodyDataBase& db, const std::function<Candidate(double)>& make,
                           std::vector<LimitHit>& hits) {
  auto full = violations(db, make(1.0));
  if (full.empty()) return 1.0;
  hits = std::move(full);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = (lo + hi) / 2;
    if (admissible(db, make(mid)))
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

JointPath chain_between(const Rooting& r, JointName fixed_end, JointName joint) {
  JointPath chain;
  for (std::optional<JointName> p = joint; p; p = r.parent(*p)) {
    chain.push_back(*p);
    if (*p == fixed_end) {
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
  }
  return {};
}

}  // namespace detail

namespace {
using detail::Candidate;
constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }

PrimitiveResult refuse(std::string why) {
  PrimitiveResult r;
  r.completed = false;
  r.refused = std::move(why);
  return r;
}

PrimitiveResult finish(double residual, double tolerance, std::vector<LimitHit> hits) {
  PrimitiveResult r;
  r.residual = residual;
  r.completed = residual <= tolerance;
  if (!r.completed) r.limits = std::move(hits);
  return r;
}

}  // namespace

namespace {

// Turns the part beyond `top` about the room `axis` (through top's parent) by up to `angle`,
// in steps of at most 30 degrees so that limits are met on the way rather than jumped over.
// Returns the angle done; appends the limits met.
double turn_beyond(BodyDataBase& db, JointName top, const Vec3& axis, double angle,
                   std::vector<LimitHit>& hits) {
  constexpr double kStep = 30 * kDegree;
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(angle) / kStep)));
  const double each = angle / steps;
  double done = 0;
  for (int i = 0; i < steps; ++i) {
    auto make = [&](double t) {
      Candidate c(db);
      detail::rotate_beyond(db, c, top, rotation_about(axis, each * t), 1);
      return c;
    };
    std::vector<LimitHit> met;
    const double t = detail::admissible_fraction(db, make, met);
    detail::commit(db, make(t));
    done += each * t;
    if (t < 1.0) {
      hits.insert(hits.end(), met.begin(), met.end());
      break;
    }
  }
  return done;
}

}  // namespace

namespace {

// ROTATE of center_of_gravity: the whole body (and its stance, the whole_body segment of
// Figure 3.3) turns rigidly about the room axis through the centre of gravity (§6.1: "a facing
// sign for the whole body causes a whole body rotation"). Every relation stays as it was.
// The body tree turned rigidly by the fraction t of `angle` about the room axis `u` through
// `centre`: every segment's frame and the root's position (what revolve and revolve_tree try).
Candidate turned_rigidly(const BodyDataBase& db, const Vec3& u, double angle, const Vec3& centre,
                         double t) {
  Candidate c(db);
  const Mat3 q = rotation_about(u, angle * t);
  for (int i = 0; i < kBodySegmentCount; ++i) {
    auto& f = c.pose.frames[static_cast<std::size_t>(i)];
    f = orthonormalized(q * f);
    c.group[static_cast<std::size_t>(i)] = 1;
  }
  c.pose.root_position = centre + q * (c.pose.root_position - centre);
  return c;
}

PrimitiveResult revolve(BodyDataBase& db, const Vec3& axis, double angle) {
  const Vec3 centre = db.center_of_gravity();
  const Vec3 u = glm::normalize(axis);
  auto make = [&](double t) { return turned_rigidly(db, u, angle, centre, t); };
  std::vector<LimitHit> hits;
  const double t = detail::admissible_fraction(db, make, hits);
  const Candidate done = make(t);
  db.set_stance(orthonormalized(rotation_about(u, angle * t) * db.stance()));
  std::bitset<kBodySegmentCount> pelvis;
  pelvis[at(SegmentName::pelvis)] = true;
  db.commit(done.pose, pelvis);
  return finish(std::abs(angle) * (1 - t), 1e-9, std::move(hits));
}

// ROTATE of the root from center_of_gravity: the body tree turns rigidly about the room axis
// through the root, the stance (the whole_body segment) kept: only the root segments' relation
// to the stance changes (§4.2.1 the twist of the center hip; progression/hip_twist.cpp).
PrimitiveResult revolve_tree(BodyDataBase& db, const Vec3& axis, double angle) {
  const Vec3 centre = db.position(db.rooting().root());
  const Vec3 u = glm::normalize(axis);
  auto make = [&](double t) { return turned_rigidly(db, u, angle, centre, t); };
  std::vector<LimitHit> hits;
  const double t = detail::admissible_fraction(db, make, hits);
  detail::commit(db, make(t));
  return finish(std::abs(angle) * (1 - t), 1e-9, std::move(hits));
}

}  // namespace

PrimitiveResult rotate(BodyDataBase& db, JointName joint, const Vec3& axis, double angle,
                       JointName fixed_end) {
  if (joint == JointName::center_of_gravity) {
    if (glm::length(axis) < 1e-12) return refuse("rotation axis is the zero vector");
    return revolve(db, axis, angle);
  }
  if (fixed_end == JointName::center_of_gravity && joint == db.rooting().root()) {
    if (glm::length(axis) < 1e-12) return refuse("rotation axis is the zero vector");
    return revolve_tree(db, axis, angle);
  }
  const auto chain = detail::chain_between(db.rooting(), fixed_end, joint);
  if (chain.size() < 2) {
    return refuse(std::string(name(fixed_end)) + " is not proximal to " + std::string(name(joint)));
  }
  if (glm::length(axis) < 1e-12) return refuse("rotation axis is the zero vector");
  std::vector<LimitHit> hits;
  const double done = turn_beyond(db, chain[1], glm::normalize(axis), angle, hits);
  return finish(std::abs(angle - done), 1e-9, std::move(hits));
}

PrimitiveResult twist(BodyDataBase& db, JointName joint, double amount, JointName fixed_end) {
  const auto chain = detail::chain_between(db.rooting(), fixed_end, joint);
  if (chain.size() < 2) {
    return refuse(std::string(name(fixed_end)) + " is not proximal to " + std::string(name(joint)));
  }
  double remaining = amount;
  std::vector<LimitHit> all_hits;
  // §3.3: twist the segment at the joint; overflow past its limit twists proximal segments.
  for (std::size_t i = chain.size() - 1; i >= 1 && std::abs(remaining) > 1e-12; --i) {
    const Vec3 axis = glm::normalize(db.position(chain[i]) - db.position(chain[i - 1]));
    remaining -= turn_beyond(db, chain[i], axis, remaining, all_hits);
  }
  return finish(std::abs(remaining), 1e-9, std::move(all_hits));
}

PrimitiveResult bend(BodyDataBase& db, JointName joint, JointName distal_joint, double fraction,
                     std::optional<Vec3> toward) {
  const Rooting& r = db.rooting();
  const auto d = segment_between(joint, distal_joint);
  if (!d || r.parent(distal_joint) != joint) {
    return refuse(std::string(name(distal_joint)) + " is not a distal neighbour of " +
                  std::string(name(joint)));
  }
  const auto p = r.proximal_segment(joint);
  // The relation that BEND sets: the segment whose reference is the other one.
  SegmentName x = *d;
  bool moving_is_x = true;
  if (db.segment(*d).reference == (p ? *p : SegmentName::whole_body)) {
    x = *d;
  } else if (p && db.segment(*p).reference == *d) {
    x = *p;
    moving_is_x = false;
  } else {
    return refuse("no articulation between the segments at " + std::string(name(joint)));
  }
  const Segment& seg = db.segment(x);
  if (seg.stop.kind == StopKind::free || seg.stop.kind == StopKind::rigid) {
    return refuse(std::string(name(joint)) + " has no bend toward " +
                  std::string(name(distal_joint)));
  }
  fraction = std::clamp(fraction, 0.0, 1.0);
  const auto now = db.relation_of(db.pose(), x);
  Vec3 dir;
  if (toward) {
    dir = *toward - glm::dot(*toward, seg.stop.rest) * seg.stop.rest;
  } else if (seg.stop.kind == StopKind::hinge) {
    dir = seg.stop.flexion_toward;
  } else {
    dir = now.direction - glm::dot(now.direction, seg.stop.rest) * seg.stop.rest;
    if (glm::length(dir) < 1e-9) dir = seg.stop.x;
  }
  if (glm::length(dir) < 1e-12) return refuse("bend direction is along the segment");
  dir = glm::normalize(dir);
  const double angle = fraction * seg.stop.limit_toward(dir);
  const Vec3 v = std::cos(angle) * seg.stop.rest + std::sin(angle) * dir;
  const Mat3 old_rel = glm::transpose(seg.reference == SegmentName::whole_body
                                          ? db.stance()
                                          : db.pose().frames[at(seg.reference)]) *
                       db.pose().frames[at(x)];
  const Mat3 new_rel = db.frame_for(x, Mat3(1.0), v, now.twist);
  // The part beyond the joint turns by q(t), a fraction t of the way to the new relation.
  const Mat3 full = moving_is_x
                        ? db.pose().frames[at(seg.reference)] * new_rel * glm::transpose(old_rel) *
                              glm::transpose(db.pose().frames[at(seg.reference)])
                        : db.pose().frames[at(x)] * glm::transpose(new_rel) * old_rel *
                              glm::transpose(db.pose().frames[at(x)]);
  auto make = [&](double t) {
    Candidate c(db);
    detail::rotate_beyond(db, c, distal_joint, partial_rotation(full, t), 1);
    return c;
  };
  std::vector<LimitHit> hits;
  const double t = detail::admissible_fraction(db, make, hits);
  detail::commit(db, make(t));
  return finish(1 - t, 1e-9, std::move(hits));
}

}  // namespace labansim::body
