// §3.3 MOVE, the common two-segment case in place (docs/body.md, "MOVE"; docs/performance.md):
// both segments in their anatomical direction, the first one's reference not moving, nothing
// else hanging from the middle joint, no forbidden direction beyond the fixed end, the target
// within reach, and the swivel nearest the current middle joint admissible. It computes what
// the general path (linkage.cpp, chain_candidate in linkage_candidate.cpp) computes for that
// swivel, without building a candidate pose; when any condition fails the general path runs. What
// depends only on the rooting, the segments and the forbidden directions is decided once per moved
// joint (TwoSegmentPlan, two_segment_plan.hpp).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "body/candidate.hpp"

namespace labansim::body::detail {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
constexpr double kTolerance = 1e-9;
// How far inside a ball limit (in cosine) a direction must be to be admitted without the stop
// function: far above the rounding of a unit vector, so that both always agree.
constexpr double kCosineGuard = 1e-12;

bool qualifies(const BodyDataBase& db, JointName joint, TwoSegmentPlan& p) {
  const Rooting& r = db.rooting();
  const auto mid = r.parent(joint);
  if (!mid) return false;
  const auto fixed = r.parent(*mid);
  if (!fixed || r.distal_segments(*mid).size() != 1) return false;
  const SegmentName s1 = *r.proximal_segment(*mid), s2 = *r.proximal_segment(joint);
  if (!r.forward(s1) || !r.forward(s2)) return false;
  const Segment& g1 = db.segment(s1);
  const Segment& g2 = db.segment(s2);
  if (g2.reference != s1 || g1.stop.kind == StopKind::rigid) return false;
  if (g1.reference != SegmentName::whole_body && r.in_subtree(r.distal_of(g1.reference), *mid)) {
    return false;
  }
  for (JointName j : r.subtree(*mid)) {
    if (db.has_forbidden(j)) return false;
  }
  for (int i = 0; i < kBodySegmentCount; ++i) {  // no other relation to s1 or s2 may change
    const Segment& x = db.segment(segment_at(i));
    if ((x.reference == s1 && x.name != s2) ||
        (x.reference == s2 && !r.in_subtree(r.distal_of(x.name), joint))) {
      return false;
    }
  }
  p.fixed = *fixed;
  p.mid = *mid;
  p.s1 = s1;
  p.s2 = s2;
  p.l1 = g1.distance;
  p.l2 = g2.distance;
  if (p.l1 <= 0 || p.l2 <= 0) return false;
  p.inv_l2 = 1 / p.l2;
  p.l1l1_less_l2l2 = p.l1 * p.l1 - p.l2 * p.l2;
  p.inv_2l1 = 1 / (2 * p.l1);
  for (JointName j : r.subtree(joint)) {
    if (j == joint) continue;
    p.beyond_joints[p.beyond_count] = j;
    p.beyond[p.beyond_count++] = *r.proximal_segment(j);
  }
  p.hinge = g2.stop.kind == StopKind::hinge;
  if (p.hinge) {
    // What hinge_frame (linkage_candidate.cpp) builds its frames from.
    const Vec3 e3(0, 0, 1), e1 = g2.stop.hinge_axis(), e2 = glm::cross(e3, e1);
    p.hinge_axis = e1;
    p.hinge_cross_t = glm::transpose(Mat3(e1, e2, e3));
    p.hinge_cos_limit = std::cos(g2.stop.flexion_max) - kTolerance;
  }
  p.ball = g1.stop.kind == StopKind::ball;
  if (p.ball) {
    // The elliptical limit between two axis limits is at least the smaller of them.
    const StopFunction& st = g1.stop;
    for (int q = 0; q < 4; ++q) {
      const double lx = (q & 1) ? st.minus_x : st.plus_x;
      const double ly = (q & 2) ? st.minus_y : st.plus_y;
      const double lim = std::min(lx, ly) + kTolerance;
      p.ball_accept[static_cast<std::size_t>(q)] =
          lx <= 0 || ly <= 0 ? HUGE_VAL : std::cos(std::min(lim, kPi)) + kCosineGuard;
    }
  }
  return true;
}

TwoSegmentPlan* plan_for(BodyDataBase& db, JointName joint) {
  if (index(joint) >= kBodyJointCount) return nullptr;  // center_of_gravity
  TwoSegmentPlan& p = db.two_segment_plan(joint);
  if (p.state == TwoSegmentPlan::State::unknown) {
    p = TwoSegmentPlan{};  // BodyDataBase::forget_plans only marks it unknown
    p.state =
        qualifies(db, joint, p) ? TwoSegmentPlan::State::usable : TwoSegmentPlan::State::unusable;
  }
  return p.state == TwoSegmentPlan::State::usable ? &p : nullptr;
}

bool same_bits(const Mat3& a, const Mat3& b) {
  std::uint64_t differ = 0;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      differ |= std::bit_cast<std::uint64_t>(a[c][r]) ^ std::bit_cast<std::uint64_t>(b[c][r]);
    }
  }
  return differ == 0;
}

// twisted_base(g, tau), recomputed only when tau differs from the last one seen.
const Mat3& twisted(TwoSegmentPlan& p, std::size_t k, const Segment& g, double tau) {
  if (std::bit_cast<std::uint64_t>(p.twisted_tau[k]) != std::bit_cast<std::uint64_t>(tau)) {
    p.twisted_tau[k] = tau;
    p.twisted[k] = twisted_base(g, tau);
  }
  return p.twisted[k];
}

// twist_from_base (data_base.cpp) for the segment's relation with X and Z columns x, z: the
// swing's transpose applied to x by Rodrigues' formula instead of as a matrix.
double twist_of(const Segment& g, const Vec3& x, const Vec3& z) {
  const Vec3& t = g.twist_reference;
  const double dz = glm::dot(t, z);
  if (!(dz > -0.9)) return twist_from_base(g.twist_base, x, z, t);  // near the opposite of t
  // The minimal rotation from t to z is I + [c] + [c]^2 / (1 + d), c = t x z; its transpose
  // I - [c] + [c]^2 / (1 + d).
  const Vec3 c = glm::cross(t, z);
  const Vec3 cx = glm::cross(c, x);
  const Vec3 r = x - cx + glm::cross(c, cx) * (1 / (1 + dz));
  return std::atan2(glm::dot(g.twist_base[1], r), glm::dot(g.twist_base[0], r));
}

// The ball stop function of s1, admitting without trigonometry what lies well inside the
// smaller limit of its quadrant.
bool ball_admits(const TwoSegmentPlan& p, const StopFunction& st, const Vec3& v) {
  const double px = glm::dot(v, st.x), py = glm::dot(v, st.y);
  const std::size_t q = (px < 0 ? 1u : 0u) + (py < 0 ? 2u : 0u);
  if (glm::dot(v, st.rest) >= p.ball_accept[q]) return true;
  return st(v, kTolerance);
}

}  // namespace

bool move_two_in_place(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end) {
  TwoSegmentPlan* const found = plan_for(db, joint);
  if (!found || found->fixed != fixed_end) return false;
  TwoSegmentPlan& plan = *found;
  const Segment& g1 = db.segment(plan.s1);
  const Segment& g2 = db.segment(plan.s2);
  const Vec3 a = db.position(fixed_end), m = db.position(plan.mid);
  const double l1 = plan.l1, l2 = plan.l2;
  const Vec3 d = target - a;
  const double dist = std::sqrt(glm::dot(d, d));
  if (dist < 1e-9 || dist > l1 + l2 || dist < std::abs(l1 - l2)) return false;
  // The law of cosines: the middle joint on the circle about the line to the target, nearest
  // its current position (swivel 0); reciprocals instead of divisions.
  const double inv_dist = 1 / dist;
  const Vec3 u = d * inv_dist;
  const double cos_a = (plan.l1l1_less_l2l2 + dist * dist) * plan.inv_2l1 * inv_dist;
  const Vec3 w = (m - a) - glm::dot(m - a, u) * u;
  const double wl = std::sqrt(glm::dot(w, w));
  if (wl < 1e-9) return false;
  const Vec3 e1 = w * (1 / wl);
  const double sin_a = std::sqrt(std::max(0.0, 1 - cos_a * cos_a));
  const Vec3 z1 = cos_a * u + sin_a * e1;
  const Vec3 z2 = (d - l1 * z1) * plan.inv_l2;
  const Mat3& ref =
      g1.reference == SegmentName::whole_body ? db.stance() : db.pose().frames[at(g1.reference)];
  const Mat3 ref_t = glm::transpose(ref);
  const Vec3 v1 = ref_t * z1;
  // The first segment's direction by its stop function.
  if (plan.ball ? !ball_admits(plan, g1.stop, v1) : !g1.stop(v1, kTolerance)) return false;
  // z1 x z2 = -(sin_a dist / l2) u x e1: the hinge axis without a square root.
  const bool hinged = plan.hinge && sin_a * dist * plan.inv_l2 > 1e-7;
  BodyDataBase::Relation r1{v1, g1.twist.current};
  Mat3 f1;
  if (hinged) {
    // The hinge sets the first segment's spin (hinge_frame in linkage_candidate.cpp): its axis is
    // perpendicular to both segments. Then its twist must be within limits.
    const Vec3 axis = glm::cross(e1, u);
    f1 = Mat3(axis, glm::cross(z1, axis), z1) * plan.hinge_cross_t;
    r1.twist = twist_of(g1, ref_t * f1[0], ref_t * f1[2]);
    if (g1.stop.kind != StopKind::free && (r1.twist > g1.twist.positive_limit + kTolerance ||
                                           r1.twist < g1.twist.negative_limit - kTolerance)) {
      return false;
    }
  } else {
    f1 = frame_from_twisted(g1, ref, v1, twisted(plan, 0, g1, g1.twist.current));
  }
  // The second keeps its twist; a hinge holds it in its plane by construction, so only the
  // flexion range is left to check (by cosines).
  const BodyDataBase::Relation r2{glm::transpose(f1) * z2, g2.twist.current};
  if (hinged) {
    if (glm::dot(z1, z2) < plan.hinge_cos_limit) return false;
  } else if (!g2.stop(r2.direction, kTolerance)) {
    return false;
  }
  // Both frames are products of rotations built from unit vectors (orthonormal to rounding),
  // made afresh from the reference each time: no drift to correct.
  const Mat3 f2 = frame_from_twisted(g2, f1, r2.direction, twisted(plan, 1, g2, r2.twist));
  // The segments beyond move rigidly with the second.
  const auto& frames = db.pose().frames;
  const Mat3& old2 = frames[at(plan.s2)];
  const std::size_t nb = plan.beyond_count;
  std::array<Mat3, kBodySegmentCount> moved;
  if (nb > TwoSegmentPlan::kCachedBeyond) {
    const Mat3 q = f2 * glm::transpose(old2);
    for (std::size_t i = 0; i < nb; ++i) {
      moved[i] = orthonormalized_near(q * frames[at(plan.beyond[i])]);
    }
  } else if (nb > 0) {
    bool known = plan.relations_known && same_bits(old2, plan.written[0]);
    for (std::size_t i = 0; i < nb && known; ++i) {
      known = same_bits(frames[at(plan.beyond[i])], plan.written[i + 1]);
    }
    for (std::size_t i = 0; i < nb; ++i) {
      if (known) {
        moved[i] = f2 * plan.relation[i];
      } else {
        // Someone else moved them: their relation anew, the frame re-orthonormalised once.
        plan.relation[i] = glm::transpose(old2) * frames[at(plan.beyond[i])];
        moved[i] = orthonormalized_near(f2 * plan.relation[i]);
      }
    }
    plan.relations_known = true;
    plan.written[0] = f2;
    for (std::size_t i = 0; i < nb; ++i) plan.written[i + 1] = moved[i];
  }
  db.apply_linkage(plan, joint, f1, r1, f2, r2, std::span<const Mat3>(moved.data(), nb));
  return true;
}

}  // namespace labansim::body::detail
