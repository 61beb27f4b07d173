// §3.3 MOVE of one segment in place (docs/body.md, "MOVE"; docs/performance.md): the general
// path (linkage.cpp) points the segment at the target by building a candidate pose of every
// segment, checking it and committing it. This computes the same frames with the same
// operations (so the same bits), checks the same relations, stop functions, twist limits and
// forbidden directions, and writes only the moved segments' frames and the locations of the
// moved joints. When the candidate is not admissible it changes nothing and the general path
// runs (its descent). What depends only on the rooting is decided once per moved joint
// (OneSegmentPlan, one_segment_plan.hpp).
#include <cmath>

#include "body/candidate.hpp"

namespace labansim::body::detail {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
constexpr double kTolerance = 1e-9;       // BodyDataBase::check's
constexpr double kReachTolerance = 1e-6;  // linkage.cpp's

// chain_candidate (linkage_candidate.cpp) for one segment moves the subtree of `joint` as one
// group; Candidate::changed then finds the relations between a moved segment and an unmoved one.
bool decide(const BodyDataBase& db, JointName joint, OneSegmentPlan& p) {
  const Rooting& r = db.rooting();
  const auto parent = r.parent(joint);
  if (!parent) return false;
  p.fixed = *parent;
  p.segment = *r.proximal_segment(joint);
  p.forward = r.forward(p.segment);
  const Segment& g = db.segment(p.segment);
  p.reference_moves =
      g.reference != SegmentName::whole_body && r.in_subtree(r.distal_of(g.reference), joint);
  p.slot.fill(-1);
  p.slot[at(p.segment)] = 0;
  const auto subtree = r.subtree(joint);  // preorder: joint first, parents before children
  for (std::size_t i = 1; i < subtree.size(); ++i) {
    const JointName j = subtree[i];
    const SegmentName s = *r.proximal_segment(j);
    const std::size_t k = p.beyond_count++;
    p.beyond_joints[k] = j;
    p.beyond[k] = s;
    p.beyond_forward[k] = r.forward(s);
    const JointName up = *r.parent(j);
    std::uint8_t parent_slot = 0;
    for (std::size_t m = 0; m < k; ++m) {
      if (p.beyond_joints[m] == up) parent_slot = static_cast<std::uint8_t>(m + 1);
    }
    if (up != joint && parent_slot == 0) return false;  // not a subtree (cannot happen)
    p.beyond_parent[k] = parent_slot;
    p.slot[at(s)] = static_cast<std::int8_t>(k + 1);
  }
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName ref = db.segment(segment_at(i)).reference;
    const bool moved = p.slot[static_cast<std::size_t>(i)] >= 0;
    const bool ref_moved = ref != SegmentName::whole_body && p.slot[at(ref)] >= 0;
    if (moved != ref_moved) p.changed[p.changed_count++] = segment_at(i);
  }
  return true;
}

OneSegmentPlan* plan_for(BodyDataBase& db, JointName joint) {
  if (index(joint) >= kBodyJointCount) return nullptr;  // center_of_gravity
  OneSegmentPlan& p = db.one_segment_plan(joint);
  if (p.state == OneSegmentPlan::State::unknown) {
    p = OneSegmentPlan{};
    p.state =
        decide(db, joint, p) ? OneSegmentPlan::State::usable : OneSegmentPlan::State::unusable;
  }
  return p.state == OneSegmentPlan::State::usable ? &p : nullptr;
}

}  // namespace

bool move_one_in_place(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end,
                       PrimitiveResult& result) {
  const OneSegmentPlan* const plan = plan_for(db, joint);
  if (!plan || plan->fixed != fixed_end) return false;
  const std::size_t nb = plan->beyond_count;
  const auto& frames = db.pose().frames;
  const Segment& g = db.segment(plan->segment);
  const double length = g.distance;
  // reach_point (linkage.cpp) and chain_candidate (linkage_candidate.cpp), operation for operation.
  const Vec3 a = db.position(fixed_end);
  const Vec3 d = target - a;
  const double dist = glm::length(d);
  const Vec3 end = a + (dist > 1e-12 ? d / dist : glm::normalize(db.position(joint) - a)) * length;
  const Vec3 z = glm::normalize(end - a) * (plan->forward ? 1.0 : -1.0);
  const Mat3& old = frames[at(plan->segment)];
  Mat3 fresh;
  if (!plan->reference_moves) {
    const Mat3 rf = g.reference == SegmentName::whole_body ? db.stance() : frames[at(g.reference)];
    fresh = db.frame_for(plan->segment, rf, glm::transpose(rf) * z, g.twist.current);
  } else {
    fresh = minimal_rotation(old[2], z, old[0]) * old;
  }
  std::array<Mat3, kBodySegmentCount> moved;
  moved[0] = orthonormalized(fresh);
  if (nb > 0) {
    const Mat3 q = fresh * glm::transpose(old);
    for (std::size_t k = 0; k < nb; ++k) {
      moved[k + 1] = orthonormalized(q * frames[at(plan->beyond[k])]);
    }
  }
  auto frame_of = [&](SegmentName s) -> const Mat3& {
    const int k = plan->slot[at(s)];
    return k >= 0 ? moved[static_cast<std::size_t>(k)] : frames[at(s)];
  };
  // BodyDataBase::check: the changed relations against stop functions and twist limits.
  std::array<BodyDataBase::Relation, kBodySegmentCount> relations;
  for (std::size_t c = 0; c < plan->changed_count; ++c) {
    const Segment& seg = db.segment(plan->changed[c]);
    const Mat3 ref =
        seg.reference == SegmentName::whole_body ? db.stance() : frame_of(seg.reference);
    const Mat3 rel = glm::transpose(ref) * frame_of(seg.name);
    const BodyDataBase::Relation r{rel[2],
                                   twist_from_base(seg.twist_base, rel, seg.twist_reference)};
    if (!seg.stop(r.direction, kTolerance)) return false;
    if (seg.stop.kind != StopKind::free && (r.twist > seg.twist.positive_limit + kTolerance ||
                                            r.twist < seg.twist.negative_limit - kTolerance)) {
      return false;
    }
    relations[c] = r;
  }
  // The moved joints' new locations as positions_of computes them (the fixed end's location is
  // what it computes too), and their forbidden directions.
  const Vec3 step = moved[0][2] * length;
  const Vec3 joint_at_end = a + (plan->forward ? step : -step);
  bool forbidden = db.has_forbidden(joint);
  for (std::size_t k = 0; k < nb && !forbidden; ++k) {
    forbidden = db.has_forbidden(plan->beyond_joints[k]);
  }
  if (forbidden) {
    std::array<Vec3, kBodySegmentCount + 1> after;
    after[0] = joint_at_end;
    for (std::size_t k = 0; k < nb; ++k) {
      const Vec3 s = moved[k + 1][2] * db.segment(plan->beyond[k]).distance;
      after[k + 1] = after[plan->beyond_parent[k]] + (plan->beyond_forward[k] ? s : -s);
    }
    for (std::size_t k = 0; k <= nb; ++k) {
      const JointName j = k == 0 ? joint : plan->beyond_joints[k - 1];
      const Vec3 moved_by = after[k] - db.position(j);
      for (const Vec3& f : db.forbidden(j)) {
        if (glm::dot(moved_by, f) > 1e-9) return false;
      }
    }
  }
  db.apply_one_segment(
      *plan, joint, std::span<const Mat3>(moved.data(), nb + 1),
      std::span<const BodyDataBase::Relation>(relations.data(), plan->changed_count), joint_at_end);
  // move_general's result for a committed closed form.
  result = PrimitiveResult{};
  result.residual = glm::length(joint_at_end - target);
  result.completed = result.residual <= kReachTolerance;
  if (!result.completed) result.limits.push_back({LimitKind::reach, plan->segment, joint});
  return true;
}

}  // namespace labansim::body::detail
