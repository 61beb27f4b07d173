// §3.3 MOVE over more than three segments (docs/body.md, "Long chains"). The paper's MOVE
// takes one to three segments; §4.1.1 leaves the joints between the fixed end and those three
// to the bend registers, nil meaning "whatever bending is necessary". Our choice (the paper is
// silent on how): the three-segment MOVE from the joint three segments up first (the
// intermediate joints unaltered when it reaches, §4.1.1 "omitted joints are assumed to be
// unaltered"); otherwise a distributed cyclic coordinate descent of the intermediate joints
// (each turns by its share of what is left, outward from the fixed end, every turn limited to
// what its stop function and twist limits admit), then the three segments again from there;
// the descent of the whole chain when that still falls short.
#include <algorithm>
#include <bitset>
#include <cmath>

#include "body/chain.hpp"

namespace labansim::body::detail {
namespace {

// Rounds of the distributed descent (each round turns every intermediate joint once).
constexpr int kShareRounds = 48;
// Times the intermediate joints and the three segments take turns.
constexpr int kAttempts = 8;

// Turns the part beyond chain joint i about it by `q`, as far as is admissible; true when it
// turned.
bool turn_admissibly(BodyDataBase& db, const Chain& ch, std::size_t i, const Mat3& q) {
  Vec3 axis(0.0);
  const double angle = axis_angle(q, axis);
  if (angle == 0.0) return false;
  auto make = [&](double t) {
    Candidate c(db);
    rotate_beyond(db, c, ch.joints[i + 1], rotation_about(axis, angle * t), 1);
    return c;
  };
  std::vector<LimitHit> ignored;
  const double t = admissible_fraction(db, make, ignored);
  if (t <= 0) return false;
  commit(db, make(t));
  return true;
}

// §4.1.1 nil bends of the intermediate joints (chain joints 0 .. base - 1): each round turns
// the part beyond each of them that can turn (not rigid) about it, outward from the fixed end,
// by 1 / (such joints left) of the turn that would point the base at `aim` from there, so that
// the turn is shared by all of them rather than taken by the first (our choice, docs/body.md).
// The three segments beyond the base are held as they are.
void share_among_intermediate(BodyDataBase& db, const Chain& ch, std::size_t base,
                              const Vec3& aim) {
  boost::container::static_vector<std::size_t, kJointCount> turning;
  for (std::size_t i = 0; i < base; ++i)
    if (db.segment(ch.segs[i]).stop.kind != StopKind::rigid) turning.push_back(i);
  const JointName moved = ch.joints[base];
  double best = glm::length(db.position(moved) - aim);
  for (int round = 0; round < kShareRounds && best > kReachTolerance / 4; ++round) {
    for (std::size_t n = 0; n < turning.size(); ++n) {
      const std::size_t i = turning[n];
      const Vec3 pivot = db.position(ch.joints[i]);
      const Vec3 a = db.position(moved) - pivot, b = aim - pivot;
      if (glm::length(a) < 1e-9 || glm::length(b) < 1e-9) continue;
      const Vec3 ua = glm::normalize(a), ub = glm::normalize(b);
      const double angle = angle_between(ua, ub);
      if (angle < 1e-12) continue;
      const Vec3 c = glm::cross(ua, ub);
      const Vec3 axis = glm::length(c) > 1e-12 ? glm::normalize(c) : any_perpendicular(ua);
      const double share = 1.0 / static_cast<double>(turning.size() - n);
      turn_admissibly(db, ch, i, rotation_about(axis, share * angle));
    }
    const double now = glm::length(db.position(moved) - aim);
    if (now > best - 1e-9) break;  // nothing gained: every later round would gain less
    best = now;
  }
}

PrimitiveResult measured(const BodyDataBase& db, const Chain& ch, const Vec3& target,
                         std::vector<LimitHit> hits) {
  PrimitiveResult r;
  r.residual = glm::length(db.position(ch.joints.back()) - target);
  r.completed = r.residual <= kReachTolerance;
  if (r.completed) return r;
  double total = 0;
  for (double l : ch.len) total += l;
  if (glm::length(target - db.position(ch.joints.front())) > total + kReachTolerance)
    r.limits.push_back({LimitKind::reach, ch.segs.back(), ch.joints.back()});
  for (const LimitHit& h : hits)
    if (std::find(r.limits.begin(), r.limits.end(), h) == r.limits.end()) r.limits.push_back(h);
  if (r.limits.empty()) r.limits.push_back({LimitKind::reach, ch.segs.back(), ch.joints.back()});
  return r;
}

}  // namespace

PrimitiveResult move_long(BodyDataBase& db, JointName joint, const Vec3& target,
                          const JointPath& joints) {
  const Chain ch = make_chain(db, joints);
  const std::size_t base = ch.segs.size() - 3;
  const JointName base_joint = ch.joints[base];
  // §3.3: the three-segment linkage alone; what it reaches is the result (§4.1.1: "omitted
  // joints are assumed to be unaltered").
  PrimitiveResult three = move(db, joint, target, base_joint);
  if (three.completed || three.refused) return three;
  // §4.1.1: "whatever bending is necessary" of the intermediate joints: they carry the base
  // by what the three segments fell short (so that the three, as they are, would reach), then
  // the three segments again from there; while that gains.
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const double before = three.residual;
    share_among_intermediate(db, ch, base, db.position(base_joint) + (target - db.position(joint)));
    three = move(db, joint, target, base_joint);
    if (three.completed) return three;
    if (three.residual > before - kReachTolerance) break;
  }
  // Still short (limits): the whole chain's limit-respecting descent, then the closed form of
  // the three segments from where it ended when that is near.
  descend(db, ch, target);
  const double short_by = glm::length(db.position(joint) - target);
  if (short_by < 0.05) {
    const Pose descended = db.pose();
    const PrimitiveResult polish = move(db, joint, target, base_joint);
    if (polish.completed) return polish;
    // Kept only when nearer (every relation register measured again from the restored pose).
    if (polish.residual > short_by) db.commit(descended, std::bitset<kBodySegmentCount>().set());
  }
  return measured(db, ch, target, std::move(three.limits));
}

}  // namespace labansim::body::detail
