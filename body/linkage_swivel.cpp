// §3.3 MOVE: the closed-form search of the last two segments of a linkage, the middle joint on
// its circle of swivel positions (chain.hpp, solve_last_two; docs/body.md "MOVE").
#include <algorithm>
#include <cmath>

#include "body/chain.hpp"

namespace labansim::body::detail {
namespace {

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

// Closed-form attempt for the last two segments of the chain (positions p[0..k-2] given):
// the swivel nearest the current middle joint first, then every `step` degrees both ways;
// when none is admissible, the most promising local maxima of the limit margin are refined
// (a narrow admissible window between samples). Fills `out` with the first admissible one.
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

}  // namespace

std::vector<std::optional<double>> twist_variants(const BodyDataBase& db, SegmentName s) {
  std::vector<std::optional<double>> v{std::nullopt};
  const Twist& t = db.segment(s).twist;
  if (t.positive_limit - t.negative_limit < 1e-9) return v;
  for (int j = 0; j <= 6; ++j)
    v.push_back(t.negative_limit + (t.positive_limit - t.negative_limit) * j / 6);
  return v;
}

// The other twists of the segment before the last turn the last segment's cone of admissible
// directions.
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

}  // namespace labansim::body::detail
