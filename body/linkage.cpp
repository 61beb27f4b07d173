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
using detail::make_chain;
constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }

// Up to three segments, held in place (no allocation: MOVE runs many times per cycle).
template <typename T, std::size_t N>
using Inline = boost::container::static_vector<T, N>;
using Points = Inline<Vec3, 4>;  // chain joint positions, fixed end first

int chain_index(const Chain& ch, SegmentName s) {
  for (std::size_t i = 0; i < ch.segs.size(); ++i) {
    if (ch.segs[i] == s) return static_cast<int>(i);
  }
  return -1;
}

// The frame of hinge reference `s` with anatomical Z `zs` so that its hinge axis is
// perpendicular to both zs and the hinged segment's Z `zh`.
Mat3 hinge_frame(const Mat3& old, const Vec3& zs, const Vec3& zh, const StopFunction& stop) {
  const Vec3 a_local = stop.hinge_axis();
  Vec3 n = glm::cross(zs, zh);
  if (glm::length(n) < 1e-9) {
    n = old * a_local;  // straight: keep the current plane
    n -= glm::dot(n, zs) * zs;
    if (glm::length(n) < 1e-9) n = any_perpendicular(zs);
  }
  n = glm::normalize(n);
  const Vec3 e3(0, 0, 1), e1 = a_local, e2 = glm::cross(e3, e1);
  const Vec3 f3 = zs, f1 = n, f2 = glm::cross(f3, f1);
  return Mat3(f1, f2, f3) * glm::transpose(Mat3(e1, e2, e3));
}

// Twists to give chain segments whose spin is free (instead of keeping their current twist).
using TwistChoice = std::array<std::optional<double>, 3>;

// A candidate in which the chain joints take positions p (p[0] is the fixed end).
Candidate chain_candidate(const BodyDataBase& db, const Chain& ch, const Points& p,
                          const TwistChoice& twists = {}) {
  const Rooting& r = db.rooting();
  const std::size_t k = ch.segs.size();
  Candidate c(db);
  std::array<Vec3, 3> z{};
  std::array<Mat3, 3> fresh{};
  std::array<bool, 3> done{};
  for (std::size_t i = 0; i < k; ++i) {
    z[i] = glm::normalize(p[i + 1] - p[i]) * (r.forward(ch.segs[i]) ? 1.0 : -1.0);
  }
  auto moves = [&](SegmentName s) {
    return s != SegmentName::whole_body && r.in_subtree(r.distal_of(s), ch.joints[1]);
  };
  for (std::size_t pass = 0; pass < k; ++pass) {
    for (std::size_t i = 0; i < k; ++i) {
      if (done[i]) continue;
      const SegmentName s = ch.segs[i];
      const Segment& seg = db.segment(s);
      const Mat3& old = db.pose().frames[at(s)];
      // A hinge between this segment and another chain segment fixes this one's spin, unless
      // the hinge is straight (then the plane is free and the twist is kept).
      int hinge_child = -1;
      for (std::size_t h = 0; h < k; ++h) {
        if (db.segment(ch.segs[h]).reference == s &&
            db.segment(ch.segs[h]).stop.kind == StopKind::hinge &&
            glm::length(glm::cross(z[i], z[h])) > 1e-7) {
          hinge_child = static_cast<int>(h);
        }
      }
      const int ref = chain_index(ch, seg.reference);
      const double tau = twists[i].value_or(seg.twist.current);
      if (hinge_child >= 0) {
        fresh[i] = hinge_frame(old, z[i], z[static_cast<std::size_t>(hinge_child)],
                               db.segment(ch.segs[static_cast<std::size_t>(hinge_child)]).stop);
      } else if (ref >= 0) {
        if (!done[static_cast<std::size_t>(ref)]) continue;
        const Mat3& rf = fresh[static_cast<std::size_t>(ref)];
        fresh[i] = db.frame_for(s, rf, glm::transpose(rf) * z[i], tau);
      } else if (!moves(seg.reference)) {
        const Mat3 rf = seg.reference == SegmentName::whole_body
                            ? db.stance()
                            : db.pose().frames[at(seg.reference)];
        fresh[i] = db.frame_for(s, rf, glm::transpose(rf) * z[i], tau);
      } else {
        fresh[i] = minimal_rotation(old[2], z[i], old[0]) * old;
      }
      done[i] = true;
    }
  }
  // Every other segment beyond the fixed end moves rigidly with the nearest chain segment
  // toward the root.
  for (JointName j : r.subtree(ch.joints[1])) {
    const SegmentName s = *r.proximal_segment(j);
    const int own = chain_index(ch, s);
    if (own >= 0) {
      c.pose.frames[at(s)] = orthonormalized(fresh[static_cast<std::size_t>(own)]);
      c.group[at(s)] = static_cast<std::uint8_t>(own + 1);
      continue;
    }
    int m = -1;
    for (auto a = r.parent(j); a && m < 0; a = r.parent(*a)) {
      for (std::size_t i = 1; i < ch.joints.size(); ++i) {
        if (ch.joints[i] == *a) m = static_cast<int>(i) - 1;
      }
    }
    const auto mi = static_cast<std::size_t>(m);
    const Mat3 q = fresh[mi] * glm::transpose(db.pose().frames[at(ch.segs[mi])]);
    c.pose.frames[at(s)] = orthonormalized(q * c.pose.frames[at(s)]);
    c.group[at(s)] = static_cast<std::uint8_t>(m + 1);
  }
  return c;
}

// The circle of middle-joint positions of a two-segment linkage from `a` reaching `target`
// (distance clamped into reach), parameterised by the swivel angle from the current middle
// joint `mid`.
struct SwivelCircle {
  Vec3 centre, e1, e2;
  double radius;
  Vec3 end;
  Vec3 at(double psi) const { return centre + radius * (std::cos(psi) * e1 + std::sin(psi) * e2); }
};

SwivelCircle swivel_circle(const Vec3& a, const Vec3& mid, const Vec3& target, double l1,
                           double l2) {
  const Vec3 d = target - a;
  double dist = glm::length(d);
  const Vec3 u = dist > 1e-12 ? d / dist : glm::normalize(mid - a);
  dist = std::clamp(dist, std::abs(l1 - l2), l1 + l2);
  const double cos_a = std::clamp((l1 * l1 + dist * dist - l2 * l2) / (2 * l1 * dist), -1.0, 1.0);
  const Vec3 w = (mid - a) - glm::dot(mid - a, u) * u;
  const Vec3 e1 = glm::length(w) > 1e-9 ? glm::normalize(w) : any_perpendicular(u);
  return {a + l1 * cos_a * u, e1, glm::cross(u, e1), l1 * std::sqrt(1 - cos_a * cos_a),
          a + u * dist};
}

Vec3 reach_point(const Vec3& a, const Vec3& target, const Vec3& fallback, double length) {
  const Vec3 d = target - a;
  const double dist = glm::length(d);
  return a + (dist > 1e-12 ? d / dist : glm::normalize(fallback - a)) * length;
}

// Closed-form attempt for the last two segments of the chain (positions p[0..k-2] given):
// the swivel nearest the current middle joint first, then every `step` degrees both ways;
// when none is admissible, the most promising local maxima of the limit margin are refined
// (a narrow admissible window between samples). Fills `out` with the first admissible one.
// How many candidate poses a MOVE may build in its closed-form search before it falls back to
// the descent (a bound on the cost of targets that limits make unreachable).
constexpr int kSearchBudget = 3000;        // two segments
constexpr int kSearchBudgetThree = 12000;  // three segments

bool solve_swivel(const BodyDataBase& db, const Chain& ch, Points p, const Vec3& target, int step,
                  const TwistChoice& twists, std::vector<LimitHit>& first_hits, Candidate& out,
                  int& budget) {
  const std::size_t k = ch.segs.size();
  const SwivelCircle circle =
      swivel_circle(p[k - 2], db.position(ch.joints[k - 1]), target, ch.len[k - 2], ch.len[k - 1]);
  p[k] = circle.end;
  auto build = [&](double psi) {
    --budget;
    p[k - 1] = circle.at(psi);
    return chain_candidate(db, ch, p, twists);
  };
  std::vector<std::pair<double, double>> samples;  // (psi, margin)
  for (int deg = 0; deg <= 180; deg += step) {
    for (int sign : {1, -1}) {
      if ((deg == 0 || deg == 180) && sign < 0) continue;
      const double psi = sign * deg * kDegree;
      Candidate c = build(psi);
      auto hits = detail::violations(db, c);
      if (hits.empty()) {
        out = std::move(c);
        return true;
      }
      if (first_hits.empty()) first_hits = std::move(hits);
      samples.emplace_back(psi, db.margin(c.pose, c.changed(db)));
    }
  }
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  std::vector<std::size_t> peaks;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = samples[i].second;
    if (m >= samples[(i + n - 1) % n].second && m >= samples[(i + 1) % n].second)
      peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(),
            [&](std::size_t x, std::size_t y) { return samples[x].second > samples[y].second; });
  if (peaks.size() > 4) peaks.resize(4);
  const double h = step * kDegree;
  for (std::size_t i : peaks) {
    if (budget <= 0) return false;
    // Golden-section search for the largest margin within one step either side.
    double lo = samples[i].first - h, hi = samples[i].first + h;
    const double g = (std::sqrt(5.0) - 1) / 2;
    auto margin_at = [&](double psi) {
      Candidate c = build(psi);
      return db.margin(c.pose, c.changed(db));
    };
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = margin_at(x1), f2 = margin_at(x2);
    for (int it = 0; it < 40; ++it) {
      if (f1 < f2) {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = margin_at(x2);
      } else {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = margin_at(x1);
      }
      if (std::max(f1, f2) >= -1e-11) break;
    }
    Candidate c = build(f1 > f2 ? x1 : x2);
    if (detail::admissible(db, c)) {
      out = std::move(c);
      return true;
    }
  }
  return false;
}

// The twists to try for a chain segment whose spin is free: the current one, then its whole
// admissible range.
std::vector<std::optional<double>> twist_variants(const BodyDataBase& db, SegmentName s) {
  std::vector<std::optional<double>> v{std::nullopt};
  const Twist& t = db.segment(s).twist;
  if (t.positive_limit - t.negative_limit < 1e-9) return v;
  for (int j = 0; j <= 6; ++j)
    v.push_back(t.negative_limit + (t.positive_limit - t.negative_limit) * j / 6);
  return v;
}

// The last two segments: the swivel for the current twists first, then for other twists of
// the segment before the last (its spin turns the last segment's cone of admissible directions).
bool solve_last_two(const BodyDataBase& db, const Chain& ch, const Points& p, const Vec3& target,
                    int step, TwistChoice twists, std::vector<LimitHit>& first_hits, Candidate& out,
                    int& budget) {
  const std::size_t k = ch.segs.size();
  // A hinge at the last joint fixes the spin of the segment before it: nothing to vary.
  const Segment& last = db.segment(ch.segs[k - 1]);
  const bool spin_fixed = last.reference == ch.segs[k - 2] && last.stop.kind == StopKind::hinge;
  const auto variants = spin_fixed ? std::vector<std::optional<double>>{std::nullopt}
                                   : twist_variants(db, ch.segs[k - 2]);
  for (const auto& tau : variants) {
    if (budget <= 0) return false;
    twists[k - 2] = tau;
    if (solve_swivel(db, ch, p, target, step, twists, first_hits, out, budget)) return true;
  }
  return false;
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
  bool found = false;
  int budget = k == 3 ? kSearchBudgetThree : kSearchBudget;
  Points p = current_positions(db, ch);
  double total_length = 0;
  for (double l : ch.len) total_length += l;
  const double target_distance = glm::length(target - p[0]);
  // Out of reach: no closed form can get there; the descent finds the nearest admissible.
  const bool out_of_reach = target_distance > total_length + kReachTolerance;
  if (out_of_reach && k > 1) {
    // The linkage stretched toward the target is the nearest point when it is admissible.
    Points q = p;
    const Vec3 u = target_distance > 1e-12 ? (target - p[0]) / target_distance : Vec3(0, 0, 1);
    for (std::size_t i = 1; i <= k; ++i) q[i] = q[i - 1] + u * ch.len[i - 1];
    Candidate c = chain_candidate(db, ch, q);
    hits = detail::violations(db, c);
    if (hits.empty()) {
      solved = std::move(c);
      found = true;
    }
  } else if (k == 1) {
    p[1] = reach_point(p[0], target, p[1], ch.len[0]);
    Candidate c = chain_candidate(db, ch, p);
    hits = detail::violations(db, c);
    if (hits.empty()) {
      solved = std::move(c);
      found = true;
    }
  } else if (k == 2) {
    found = solve_last_two(db, ch, p, target, 5, {}, hits, solved, budget);
  } else {
    // Three segments: candidates for the first middle joint, nearest the current one first.
    const double lo = std::abs(ch.len[1] - ch.len[2]), hi = ch.len[1] + ch.len[2];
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
    const Segment& first = db.segment(ch.segs[0]);
    const bool own_relation =
        db.rooting().forward(ch.segs[0]) &&
        (first.reference == SegmentName::whole_body ||
         !db.rooting().in_subtree(db.rooting().distal_of(first.reference), joints[1]));
    const Mat3 first_ref = first.reference == SegmentName::whole_body
                               ? db.stance()
                               : db.pose().frames[at(first.reference)];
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
    // First the first segment's current twist over many directions, then each other twist
    // (it turns the next segment's cone of admissible directions) over the nearest ones.
    int total = 0;
    bool first_variant = true;
    for (const auto& tau0 : twist_variants(db, ch.segs[0])) {
      int attempts = 0;
      const int cap = first_variant ? 60 : 15;
      for (const Vec3& dir : dirs) {
        if (own_relation && !first.stop(glm::transpose(first_ref) * dir, 1e-9)) continue;
        const Vec3 m1 = a + dir * ch.len[0];
        const double rest = glm::length(target - m1);
        if (rest < lo - 1e-12 || rest > hi + 1e-12) continue;
        p[1] = m1;
        const int step = first_variant ? 5 : 10;
        if (solve_last_two(db, ch, p, target, step, {tau0, std::nullopt, std::nullopt}, hits,
                           solved, budget)) {
          found = true;
          break;
        }
        ++total;
        if (++attempts >= cap || budget <= 0) break;
      }
      first_variant = false;
      if (found || budget <= 0) break;
    }
  }
  if (found) detail::commit(db, solved);
  double residual = glm::length(db.position(joint) - target);
  // A closed-form solution is the nearest point when the target is off the linkage's reach
  // (one segment, or stretched); only a failed search needs the descent.
  if (!found && residual > kReachTolerance) {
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
  residual = glm::length(db.position(joint) - target);
  PrimitiveResult r;
  r.residual = residual;
  r.completed = residual <= kReachTolerance;
  if (!r.completed) {
    if (out_of_reach) {
      r.limits.push_back({LimitKind::reach, ch.segs.back(), joint});
    }
    for (const LimitHit& h : hits) {
      if (std::find(r.limits.begin(), r.limits.end(), h) == r.limits.end()) r.limits.push_back(h);
    }
    if (r.limits.empty()) r.limits.push_back({LimitKind::reach, ch.segs.back(), joint});
  }
  return r;
}

}  // namespace labansim::body
