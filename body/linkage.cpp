// §3.3 MOVE: one-, two- and three-segment linkages. One and two segments are solved in
// closed form (the two-segment swivel is chosen nearest the current middle joint); three
// segments use the heuristic documented in docs/body.md ("MOVE"), after O'Rourke [17]: keep
// the first segment if the remaining two can reach, otherwise turn it the least that lets
// them; then solve the last two in closed form. When limits forbid every closed-form solution,
// a limit-respecting descent finds the nearest admissible configuration.
#include <algorithm>
#include <cmath>

#include "body/chain.hpp"
#include "body/primitives.hpp"

namespace labansim::body {
namespace {

using detail::Candidate;
using detail::Chain;
using detail::descend;
using detail::kReachTolerance;
using detail::kSearchBudget;
using detail::kSearchBudgetThree;
using detail::make_chain;
using detail::Points;
constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }

Vec3 reach_point(const Vec3& a, const Vec3& target, const Vec3& fallback, double length) {
  const Vec3 d = target - a;
  const double dist = glm::length(d);
  return a + (dist > 1e-12 ? d / dist : glm::normalize(fallback - a)) * length;
}

Points current_positions(const BodyDataBase& db, const Chain& ch) {
  Points p;
  for (JointName j : ch.joints) p.push_back(db.position(j));
  return p;
}

PrimitiveResult translate(BodyDataBase& db, const Vec3& target) {
  const Vec3 d = target - db.center_of_gravity();
  auto make = [&](double t) {
    Candidate c(db);
    c.pose.root_position += d * t;
    return c;
  };
  std::vector<LimitHit> hits;
  const double t = detail::admissible_fraction(db, make, hits);
  detail::commit(db, make(t));
  PrimitiveResult r;
  r.residual = glm::length(d) * (1 - t);
  r.completed = r.residual <= kReachTolerance;
  if (!r.completed) r.limits = hits;
  return r;
}

// The directions to try for a three-segment chain's first segment from the fixed end `a`
// (positions `p`), in order: its current one, then turned toward the target in 2 degree steps
// both ways, then over its admissible region in its reference cross (`own_relation`: a ball
// whose relation is its own; otherwise rings about the current direction).
std::vector<Vec3> first_directions(const Points& p, const Vec3& target, const Segment& first,
                                   bool own_relation, const Mat3& first_ref) {
  const Vec3 a = p[0];
  const Vec3 d0 = glm::normalize(p[1] - a);
  std::vector<Vec3> dirs{d0};
  const Vec3 toward = target - a;
  if (glm::length(toward) > 1e-12) {
    const Vec3 u = glm::normalize(toward);
    Vec3 axis = glm::cross(d0, u);
    axis = glm::length(axis) > 1e-12 ? glm::normalize(axis) : any_perpendicular(d0);
    for (int deg = 2; deg <= 180; deg += 2) {
      dirs.push_back(rotation_about(axis, deg * kDegree) * d0);
      dirs.push_back(rotation_about(axis, -deg * kDegree) * d0);
    }
  }
  // Then directions over the first segment's admissible region, in its reference cross.
  if (own_relation && first.stop.kind == StopKind::ball) {
    const Mat3& ref = first_ref;
    for (double f : {0.25, 0.5, 0.75, 0.95, 0.0}) {
      for (int az = 0; az < 360; az += 15) {
        const double phi = az * kDegree;
        const Vec3 side = std::cos(phi) * first.stop.x + std::sin(phi) * first.stop.y;
        const double limit = std::min(first.stop.limit_toward(side), 170 * kDegree);
        const double a = f * limit;
        dirs.push_back(ref * (std::cos(a) * first.stop.rest + std::sin(a) * side));
        if (f == 0.0) break;
      }
    }
  } else {
    for (int ring = 10; ring <= 90; ring += 10) {
      const Vec3 e1 = any_perpendicular(d0), e2 = glm::cross(d0, e1);
      for (int az = 0; az < 360; az += 30) {
        const Vec3 side = std::cos(az * kDegree) * e1 + std::sin(az * kDegree) * e2;
        dirs.push_back(std::cos(ring * kDegree) * d0 + std::sin(ring * kDegree) * side);
      }
    }
  }
  return dirs;
}

// Three segments: candidates for the first middle joint (first_directions), each solved for
// the last two in closed form.
bool solve_three(const BodyDataBase& db, const Chain& ch, Points p, const Vec3& target,
                 std::vector<LimitHit>& hits, Candidate& solved, int& budget) {
  const double lo = std::abs(ch.len[1] - ch.len[2]), hi = ch.len[1] + ch.len[2];
  const Vec3 a = p[0];
  const Segment& first = db.segment(ch.segs[0]);
  const bool own_relation =
      db.rooting().forward(ch.segs[0]) &&
      (first.reference == SegmentName::whole_body ||
       !db.rooting().in_subtree(db.rooting().distal_of(first.reference), ch.joints[1]));
  const Mat3 first_ref = first.reference == SegmentName::whole_body
                             ? db.stance()
                             : db.pose().frames[at(first.reference)];
  const std::vector<Vec3> dirs = first_directions(p, target, first, own_relation, first_ref);
  // First the first segment's current twist over many directions, then each other twist
  // (it turns the next segment's cone of admissible directions) over the nearest ones.
  bool first_variant = true;
  for (const auto& tau0 : detail::twist_variants(db, ch.segs[0])) {
    int attempts = 0;
    const int cap = first_variant ? 60 : 15;
    for (const Vec3& dir : dirs) {
      if (own_relation && !first.stop(glm::transpose(first_ref) * dir, 1e-9)) continue;
      const Vec3 m1 = a + dir * ch.len[0];
      const double rest = glm::length(target - m1);
      if (rest < lo - 1e-12 || rest > hi + 1e-12) continue;
      p[1] = m1;
      const int step = first_variant ? 5 : 10;
      if (detail::solve_last_two(db, ch, p, target, step, {tau0, std::nullopt, std::nullopt}, hits,
                                 solved, budget))
        return true;
      if (++attempts >= cap || budget <= 0) break;
    }
    first_variant = false;
    if (budget <= 0) break;
  }
  return false;
}

// The closed-form MOVE of one to three segments (positions `p`) to `target`: out of reach, the
// linkage stretched toward it; one segment pointed at it; two by the swivel; three by
// solve_three. True with the admissible solution in `solved`; the limits met go to `hits`.
bool solve_closed_form(const BodyDataBase& db, const Chain& ch, Points p, const Vec3& target,
                       bool out_of_reach, std::vector<LimitHit>& hits, Candidate& solved) {
  const std::size_t k = ch.segs.size();
  int budget = k == 3 ? kSearchBudgetThree : kSearchBudget;
  if (out_of_reach && k > 1) {
    // The linkage stretched toward the target is the nearest point when it is admissible.
    const double target_distance = glm::length(target - p[0]);
    Points q = p;
    const Vec3 u = target_distance > 1e-12 ? (target - p[0]) / target_distance : Vec3(0, 0, 1);
    for (std::size_t i = 1; i <= k; ++i) q[i] = q[i - 1] + u * ch.len[i - 1];
    Candidate c = detail::chain_candidate(db, ch, q);
    hits = detail::violations(db, c);
    if (!hits.empty()) return false;
    solved = std::move(c);
    return true;
  }
  if (k == 1) {
    p[1] = reach_point(p[0], target, p[1], ch.len[0]);
    Candidate c = detail::chain_candidate(db, ch, p);
    hits = detail::violations(db, c);
    if (!hits.empty()) return false;
    solved = std::move(c);
    return true;
  }
  if (k == 2) return detail::solve_last_two(db, ch, p, target, 5, {}, hits, solved, budget);
  return solve_three(db, ch, p, target, hits, solved, budget);
}

// What MOVE reports when it ends `residual` from its target: completed within
// kReachTolerance; otherwise reach when out of reach, then the limits met (each once), and
// reach when no limit is known.
PrimitiveResult result_of(const Chain& ch, JointName joint, double residual, bool out_of_reach,
                          const std::vector<LimitHit>& hits) {
  PrimitiveResult r;
  r.residual = residual;
  r.completed = residual <= kReachTolerance;
  if (r.completed) return r;
  if (out_of_reach) r.limits.push_back({LimitKind::reach, ch.segs.back(), joint});
  for (const LimitHit& h : hits) {
    if (std::find(r.limits.begin(), r.limits.end(), h) == r.limits.end()) r.limits.push_back(h);
  }
  if (r.limits.empty()) r.limits.push_back({LimitKind::reach, ch.segs.back(), joint});
  return r;
}

}  // namespace

PrimitiveResult move(BodyDataBase& db, JointName joint, const Vec3& target, JointName fixed_end) {
  if (detail::move_two_in_place(db, joint, target, fixed_end)) return PrimitiveResult{};
  if (PrimitiveResult r; detail::move_one_in_place(db, joint, target, fixed_end, r)) return r;
  return detail::move_general(db, joint, target, fixed_end);
}

PrimitiveResult detail::move_general(BodyDataBase& db, JointName joint, const Vec3& target,
                                     JointName fixed_end) {
  if (joint == JointName::center_of_gravity) return translate(db, target);
  const auto joints = detail::chain_between(db.rooting(), fixed_end, joint);
  if (joints.size() < 2) {
    PrimitiveResult r;
    r.completed = false;
    r.refused =
        std::string(name(fixed_end)) + " is not toward the root from " + std::string(name(joint));
    return r;
  }
  // More than §3.3's three segments: the intermediate joints share the rest (chain.hpp).
  if (joints.size() > 4) return detail::move_long(db, joint, target, joints);
  const Chain ch = make_chain(db, joints);
  const std::size_t k = ch.segs.size();
  std::vector<LimitHit> hits;
  Candidate solved(db);
  const Points p = current_positions(db, ch);
  double total_length = 0;
  for (double l : ch.len) total_length += l;
  const double target_distance = glm::length(target - p[0]);
  // Out of reach: no closed form can get there; the descent finds the nearest admissible.
  const bool out_of_reach = target_distance > total_length + kReachTolerance;
  const bool found = solve_closed_form(db, ch, p, target, out_of_reach, hits, solved);
  if (found) detail::commit(db, solved);
  // A closed-form solution is the nearest point when the target is off the linkage's reach
  // (one segment, or stretched); only a failed search needs the descent.
  if (!found && glm::length(db.position(joint) - target) > kReachTolerance) {
    descend(db, ch, target);
    // Near the target the descent has found good twists: the closed form finishes from there.
    if (!out_of_reach && k > 1 && glm::length(db.position(joint) - target) < 0.05) {
      int polish = kSearchBudget / 3;
      std::vector<LimitHit> ignored;
      if (solve_last_two(db, ch, current_positions(db, ch), target, 5, {}, ignored, solved,
                         polish)) {
        detail::commit(db, solved);
      }
    }
  }
  return result_of(ch, joint, glm::length(db.position(joint) - target), out_of_reach, hits);
}

}  // namespace labansim::body
