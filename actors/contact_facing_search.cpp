#include "actors/contact_facing_search.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::actors {

using body::JointName;
using body::Mat3;
using body::SegmentName;
using body::Vec3;

namespace {

// Our weight of the motion against the angle left (radians per radian): among turns that
// leave the same angle the smaller one is taken (nothing in the paper; docs/contacts.md).
constexpr double kMotionWeight = 1e-3;
constexpr double kTolerance = 1e-9;

// The facing chain as the port shows it now, every frame asked once (each query is a message).
struct Chain {
  struct Link {
    JointName joint, from;
    SegmentName segment;
    Vec3 along;  // room, from `from` to `joint`
    Mat3 frame;
    double lo = 0, hi = 0;  // the admissible range of its twist (room angle)
  };
  std::vector<Link> links;
  body::Segment area;  // a copy: the port's answers may not outlive further queries
  Mat3 area_frame{1.0};
  Mat3 area_reference{1.0};  // the area segment's reference frame, when not a link
  int reference_link = -1;   // the link that is the area's reference, if one is
  Vec3 local{0.0};           // the area direction in the area segment's cross
  Vec3 goal{0.0};
};

// The hand's (the area segment's) direction in its reference cross, from the search's two
// parameters: the azimuth phi about the stop function's rest and the swing as a fraction of
// the limit toward it (a hinge: its flexion only).
std::optional<Vec3> direction_of(const body::StopFunction& s, double phi, double f) {
  switch (s.kind) {
    case body::StopKind::rigid:
      return s.rest;
    case body::StopKind::hinge: {
      const double a = f * s.flexion_max;
      return std::cos(a) * s.rest + std::sin(a) * s.flexion_toward;
    }
    case body::StopKind::free:
    case body::StopKind::ball: {
      const Vec3 toward = std::cos(phi) * s.x + std::sin(phi) * s.y;
      const double a = f * s.limit_toward(toward);
      const Vec3 v = std::cos(a) * s.rest + std::sin(a) * toward;
      if (!s(v, kTolerance)) return std::nullopt;
      return v;
    }
  }
  return std::nullopt;
}

struct Trial {
  double cost = std::numeric_limits<double>::infinity();
  double left = 0;
  Mat3 frame{1.0};
};

// The angle left and the cost of the chain's twists `delta` and the area's direction (phi, f),
// the area's twist about its own axis the best its limits admit.
Trial evaluate(const Chain& c, const std::vector<double>& delta, double phi, double f) {
  Trial t;
  Mat3 r(1.0);
  Mat3 reference = c.area_reference;
  double motion = 0;
  for (std::size_t i = 0; i < c.links.size(); ++i) {
    const Vec3 axis = glm::normalize(r * c.links[i].along);
    r = body::rotation_about(axis, delta[i]) * r;
    motion += std::abs(delta[i]);
    if (static_cast<int>(i) == c.reference_link) reference = r * c.links[i].frame;
  }
  const body::Segment& seg = c.area;
  const auto v = direction_of(seg.stop, phi, f);
  if (!v) return t;
  // The area's twist tau in closed form: area(tau) = A Rz(tau) local, A the untwisted frame.
  const Mat3 a = reference * body::minimal_rotation(seg.twist_reference, *v, seg.twist_base[1]) *
                 seg.twist_base;
  const Vec3 h = glm::transpose(a) * c.goal;
  const Vec3& d = c.local;
  const double p = h.x * d.x + h.y * d.y, q = h.y * d.x - h.x * d.y;
  double tau = std::atan2(q, p);
  if (seg.stop.kind != body::StopKind::free &&
      (tau > seg.twist.positive_limit || tau < seg.twist.negative_limit)) {
    const double lo = seg.twist.negative_limit, hi = seg.twist.positive_limit;
    tau = p * std::cos(lo) + q * std::sin(lo) > p * std::cos(hi) + q * std::sin(hi) ? lo : hi;
  }
  t.frame = body::frame_from_twisted(seg, reference, *v, body::twisted_base(seg, tau));
  t.left = body::angle_between(t.frame * d, c.goal);
  const Mat3 turn = t.frame * glm::transpose(r * c.area_frame);
  const double trace = turn[0][0] + turn[1][1] + turn[2][2];
  motion += std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
  t.cost = t.left + kMotionWeight * motion;
  return t;
}

// The twist register of `link`'s segment turned by `delta` about its own axis (its reference
// not turned).
double twist_after(BodyPort& port, const Chain::Link& link, const Mat3& reference, double delta) {
  const body::Segment& seg = port.segment(link.segment);
  const Mat3 f = body::rotation_about(glm::normalize(link.along), delta) * link.frame;
  return body::twist_from_base(seg.twist_base, glm::transpose(reference) * f, seg.twist_reference);
}

// The facing chain from `twist_from` down to `area_segment`, every frame asked of the port
// once (each query is a message): the links are the segments from twist_from down to the area
// segment's proximal joint whose twist leaves that joint in place. nullopt when the segment
// has no reference to turn in, the area direction is nil, or twist_from is not toward the root
// from the segment.
std::optional<Chain> facing_chain(BodyPort& port, SegmentName area_segment, const Vec3& area_local,
                                  JointName twist_from, const Vec3& goal) {
  Chain c;
  c.area = port.segment(area_segment);
  const body::Segment& seg = c.area;
  if (seg.reference == SegmentName::room || glm::length(area_local) < 1e-12) return std::nullopt;
  c.local = glm::normalize(area_local);
  c.goal = glm::normalize(goal);
  c.area_frame = port.cross(area_segment);
  c.area_reference = port.cross(seg.reference);
  // The links: the segments from twist_from down to the area segment's proximal joint.
  const body::Rooting& rooting = port.rooting();
  std::vector<JointName> path{seg.proximal};
  while (path.back() != twist_from) {
    const auto p = rooting.parent(path.back());
    if (!p) return std::nullopt;
    path.push_back(*p);
  }
  std::reverse(path.begin(), path.end());
  const Vec3 pivot = port.position(seg.proximal);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto s = rooting.proximal_segment(path[i]);
    if (!s) return std::nullopt;
    Chain::Link l{path[i], path[i - 1], *s, port.position(path[i]) - port.position(path[i - 1]),
                  port.cross(*s)};
    if (glm::length(l.along) < 1e-9) continue;
    // Only twists that leave the area segment's proximal joint where it is (a forearm's
    // pronation, an upper arm's twist with the arm straight): the facing turns the segment, the
    // contact's MOVEs place the joint (our choice; docs/contacts.md).
    const Vec3 to_pivot = pivot - port.position(path[i - 1]);
    const Vec3 u = glm::normalize(l.along);
    if (glm::length(to_pivot - glm::dot(to_pivot, u) * u) > 1e-5) continue;
    const body::Segment ls = port.segment(*s);
    const Mat3 reference = c.links.empty() || c.links.back().segment != ls.reference
                               ? port.cross(ls.reference)
                               : c.links.back().frame;
    if (ls.stop.kind == body::StopKind::free) {
      l.lo = -body::kPi, l.hi = body::kPi;
    } else {
      // The twist register moves by +-delta: its sense from a small trial turn.
      const double now = twist_after(port, l, reference, 0.0);
      const double sense = twist_after(port, l, reference, 1e-4) > now ? 1.0 : -1.0;
      const double a = (ls.twist.negative_limit - now) * sense;
      const double b = (ls.twist.positive_limit - now) * sense;
      l.lo = std::min(std::min(a, b), 0.0), l.hi = std::max(std::max(a, b), 0.0);
    }
    if (ls.name == seg.reference) c.reference_link = static_cast<int>(c.links.size());
    c.links.push_back(l);
  }
  return c;
}

// The search's point: the links' twists, then the area's azimuth phi and swing fraction f.
using Point = std::vector<double>;

// The area's present direction in the search's parameters (phi, f): the turn that does
// nothing.
std::pair<double, double> present_direction(const Chain& c) {
  const Mat3 rel = glm::transpose(c.area_reference) * c.area_frame;
  const body::StopFunction& stop = c.area.stop;
  const Vec3 v = rel[2];
  const double px = glm::dot(v, stop.x), py = glm::dot(v, stop.y);
  const double phi_now = std::atan2(py, px);
  const double swing = std::atan2(std::sqrt(px * px + py * py), glm::dot(v, stop.rest));
  double f_now = 0;
  if (stop.kind == body::StopKind::hinge) {
    f_now = stop.flexion_max > 0 ? swing / stop.flexion_max : 0.0;
  } else {
    const double limit = stop.limit_toward(std::cos(phi_now) * stop.x + std::sin(phi_now) * stop.y);
    f_now = limit > 0 ? swing / limit : 0.0;
  }
  return {phi_now, std::clamp(f_now, 0.0, 1.0)};
}

// The grid: each twist at 9 points of its range and 0; the direction at 36 azimuths and 6
// swings (the rest once). Improves `best` (at `best_x`) where a grid point costs less.
void grid_search(const Chain& c, Trial& best, Point& best_x) {
  const std::size_t n = c.links.size();
  std::vector<std::vector<double>> values(n);
  for (std::size_t i = 0; i < n; ++i) {
    values[i].push_back(0.0);
    for (int k = 0; k <= 8; ++k)
      values[i].push_back(c.links[i].lo + (c.links[i].hi - c.links[i].lo) * k / 8.0);
  }
  std::vector<std::size_t> idx(n, 0);
  std::vector<double> delta(n, 0.0);
  for (bool more = true; more;) {
    for (std::size_t i = 0; i < n; ++i) delta[i] = values[i][idx[i]];
    for (int a = 0; a < 36; ++a) {
      for (int s = 0; s <= 6; ++s) {
        if (s == 0 && a > 0) continue;
        const double phi = 2 * body::kPi * a / 36.0, f = s / 6.0;
        const Trial t = evaluate(c, delta, phi, f);
        if (t.cost < best.cost) {
          best = t;
          std::copy(delta.begin(), delta.end(), best_x.begin());
          best_x[n] = phi, best_x[n + 1] = f;
        }
      }
    }
    more = false;
    for (std::size_t i = 0; i < n && !more; ++i) {
      if (++idx[i] < values[i].size()) {
        more = true;
      } else {
        idx[i] = 0;
      }
    }
  }
}

// Coordinate descent from `best` (at `best_x`), halving the steps when no step improves.
void coordinate_descent(const Chain& c, Trial& best, Point& best_x) {
  const std::size_t n = c.links.size();
  std::vector<double> step(n + 2);
  for (std::size_t i = 0; i < n; ++i) step[i] = (c.links[i].hi - c.links[i].lo) / 8.0;
  step[n] = 2 * body::kPi / 48.0, step[n + 1] = 0.125;
  for (int sweep = 0; sweep < 400; ++sweep) {
    bool improved = false;
    for (std::size_t k = 0; k < n + 2; ++k) {
      if (step[k] < 1e-7) continue;
      // Both senses tried, the better taken (so that mirror-image chains turn alike).
      Trial step_best = best;
      std::vector<double> step_x;
      for (const double sign : {1.0, -1.0}) {
        std::vector<double> x = best_x;
        x[k] += sign * step[k];
        if (k < n) x[k] = std::clamp(x[k], c.links[k].lo, c.links[k].hi);
        if (k == n + 1) x[k] = std::clamp(x[k], 0.0, 1.0);
        const Trial t = evaluate(c, std::vector<double>(x.begin(), x.begin() + n), x[n], x[n + 1]);
        if (t.cost < step_best.cost - 1e-15) step_best = t, step_x = x;
      }
      if (!step_x.empty()) best = step_best, best_x = step_x, improved = true;
    }
    if (improved) continue;
    bool any = false;
    for (double& s : step) {
      s /= 2;
      any = any || s >= 1e-7;
    }
    if (!any) break;
  }
}

}  // namespace

std::optional<FacingTurn> nearest_admissible_facing(BodyPort& port, SegmentName area_segment,
                                                    const Vec3& area_local, JointName twist_from,
                                                    const Vec3& goal) {
  const std::optional<Chain> chain = facing_chain(port, area_segment, area_local, twist_from, goal);
  if (!chain) return std::nullopt;
  const Chain& c = *chain;
  const auto [phi_now, f_now] = present_direction(c);
  const std::size_t n = c.links.size();
  Point best_x(n + 2, 0.0);
  best_x[n] = phi_now, best_x[n + 1] = f_now;
  Trial best = evaluate(c, std::vector<double>(n, 0.0), phi_now, f_now);
  // The turn that does nothing: the angle as it stands, no motion.
  const double stay = body::angle_between(c.area_frame * c.local, c.goal);
  grid_search(c, best, best_x);
  coordinate_descent(c, best, best_x);
  FacingTurn out;
  if (!(best.left < stay)) {
    out.area_frame = c.area_frame, out.left = stay;
    return out;
  }
  for (std::size_t i = 0; i < n; ++i)
    out.twists.push_back({c.links[i].joint, c.links[i].from, best_x[i]});
  out.area_frame = best.frame;
  out.left = best.left;
  return out;
}

void apply_facing_turn(BodyPort& port, SegmentName area_segment, const FacingTurn& turn,
                       double fraction, StepReport& report) {
  for (const FacingTurn::Twist& t : turn.twists) {
    if (std::abs(t.angle) > 1e-12) report.add(port.twist(t.joint, fraction * t.angle, t.from));
  }
  const body::Segment& seg = port.segment(area_segment);
  const JointName moved = seg.distal, pivot = seg.proximal;
  Vec3 axis;
  const double angle =
      body::axis_angle(turn.area_frame * glm::transpose(port.cross(area_segment)), axis);
  if (angle > 1e-12) report.add(port.rotate(moved, axis, fraction * angle, pivot));
}

}  // namespace labansim::actors
