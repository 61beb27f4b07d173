// §6.1 shape descriptions as paths of the centre of gravity: laying the path on the floor, the
// midpoint rule of Figure 6.1 for each step under it, and the facing that follows the path
// (docs/progression.md, "Shape paths").
#include "progression/shape_paths.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

namespace {


// Uniform Catmull-Rom between p1 and p2 at u in [0, 1].
Vec3 catmull_rom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return 0.5 * (2.0 * p1 + (p2 - p0) * u + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2 +
                (3.0 * p1 - p0 - 3.0 * p2 + p3) * u3);
}

// The sample segment that holds arc length s (clamped to the path).
std::size_t segment_at(const LaidPath& p, double s) {
  const auto it = std::upper_bound(p.arc.begin(), p.arc.end(), s);
  const std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - p.arc.begin()));
  return std::min(i, p.arc.size() - 1) - 1;
}

}  // namespace

double yaw_of(const Vec3& v) { return std::atan2(v.y, v.x); }

Vec3 LaidPath::tangent(double s) const {
  if (samples.size() < 2) return {1, 0, 0};
  const std::size_t i = segment_at(*this, s);
  return glm::normalize(samples[i + 1] - samples[i]);
}

double LaidPath::height(double s) const {
  if (heights.size() != samples.size() || heights.empty()) return 0.0;
  if (samples.size() < 2 || s <= 0) return heights.front();
  if (s >= length()) return heights.back();
  const std::size_t i = segment_at(*this, s);
  const double span = arc[i + 1] - arc[i];
  const double u = span > 0 ? (s - arc[i]) / span : 0.0;
  return heights[i] + u * (heights[i + 1] - heights[i]);
}

Vec3 LaidPath::point(double s) const {
  if (samples.empty()) return Vec3(0.0);
  if (samples.size() < 2) return samples.front();
  if (s <= 0) return samples.front() + s * tangent(0);
  if (s >= length()) return samples.back() + (s - length()) * tangent(length());
  const std::size_t i = segment_at(*this, s);
  const double span = arc[i + 1] - arc[i];
  const double u = span > 0 ? (s - arc[i]) / span : 0.0;
  return samples[i] + u * (samples[i + 1] - samples[i]);
}

LaidPath lay_path(const messages::ShapeDescription& shape, const Rational& start,
                  const Vec3& origin, const Mat3& stance) {
  LaidPath out;
  out.start = start;
  out.end = start + shape.duration;
  const Vec3 f = flat(stance[0]);
  if (shape.path.empty() || glm::length(f) < 1e-12) return out;
  const Vec3 forward = glm::normalize(f);
  const Vec3 left = glm::cross(Vec3(0, 0, 1), forward);
  // The first point at the origin; the points keep their z from the first one's (a path with
  // every z equal is on the floor, §6.1), laid along with the floor projection.
  std::vector<Vec3> pts;
  const auto& v0 = shape.path.front();
  for (const auto& v : shape.path) {
    // Chosen: a path reaching beyond kMaxPathReach metres from its start is not laid (nothing a
    // figure could walk, and it keeps the arithmetic finite).
    if (!(std::abs(v.x - v0.x) <= kMaxPathReach && std::abs(v.y - v0.y) <= kMaxPathReach &&
          std::abs(v.z - v0.z) <= kMaxPathReach))
      return out;
    const Vec3 p =
        flat(origin) + (v.x - v0.x) * forward + (v.y - v0.y) * left + Vec3(0, 0, v.z - v0.z);
    if (pts.empty() || glm::length(flat(p - pts.back())) > 1e-9) pts.push_back(p);
  }
  if (pts.size() < 2) return out;
  const std::size_t n = pts.size();
  // Ghost points beyond the ends: the quadratic through the last three points continued (a
  // circle's points give ghosts near the circle), or the end chord for two points.
  auto at = [&](std::ptrdiff_t i) {
    if (i < 0) return n > 2 ? 3.0 * pts[0] - 3.0 * pts[1] + pts[2] : 2.0 * pts[0] - pts[1];
    if (i >= static_cast<std::ptrdiff_t>(n)) {
      return n > 2 ? 3.0 * pts[n - 1] - 3.0 * pts[n - 2] + pts[n - 3]
                   : 2.0 * pts[n - 1] - pts[n - 2];
    }
    return pts[static_cast<std::size_t>(i)];
  };
  // At most about kMaxSamples samples however many points the shape has.
  const int per = static_cast<int>(std::clamp<std::size_t>(kMaxSamples / n, 1, kSamplesPerSegment));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto k = static_cast<std::ptrdiff_t>(i);
    for (int j = 0; j < per; ++j) {
      const double u = static_cast<double>(j) / per;
      const Vec3 q = catmull_rom(at(k - 1), at(k), at(k + 1), at(k + 2), u);
      out.samples.push_back(flat(q));
      out.heights.push_back(q.z);
    }
  }
  out.samples.push_back(flat(pts.back()));
  out.heights.push_back(pts.back().z);
  out.arc.push_back(0);
  for (std::size_t i = 1; i < out.samples.size(); ++i)
    out.arc.push_back(out.arc.back() + glm::length(out.samples[i] - out.samples[i - 1]));
  return out;
}

std::optional<double> midpoint_arc(const LaidPath& path, const Vec3& c0, double half,
                                   double after) {
  if (path.samples.size() < 2 || half <= 0) return std::nullopt;
  auto distance = [&](double s) { return glm::length(flat(path.point(s) - c0)); };
  const double ds = 0.005;  // 5 mm scan, then bisection
  const double last = path.length() + 4 * half + glm::length(flat(c0 - path.point(after)));
  double s0 = after, d0 = distance(after);
  for (double s1 = after + ds; s1 <= last + ds; s1 += ds) {
    const double d1 = distance(s1);
    if (d0 < half && d1 >= half) {
      for (int k = 0; k < 50; ++k) {
        const double m = (s0 + s1) / 2;
        (distance(m) < half ? s0 : s1) = m;
      }
      return (s0 + s1) / 2;
    }
    s0 = s1;
    d0 = d1;
  }
  return std::nullopt;
}

void ProgressionProcessor::lay_shapes(const Rational& t, actors::BodyPort& port) {
  if (laid_.size() != context_.whole_body.size()) laid_.assign(context_.whole_body.size(), false);
  if (path_steps_.size() != context_.plan.signs.size())
    path_steps_.assign(context_.plan.signs.size(), {});
  for (std::size_t i = 0; i < context_.whole_body.size(); ++i) {
    const auto* shape = std::get_if<messages::ShapeDescription>(context_.whole_body[i].first);
    const Rational start = context_.whole_body[i].second;
    if (laid_[i] || !shape || start > t) continue;
    laid_[i] = true;
    // §6.1: "A shape description of the position kind must describe the relative positions of
    // support joints" (shape_positions.cpp); "when the shape description is a movement, it
    // defines the (approximate) path of the center of gravity".
    if (shape->kind != messages::DescriptionKind::movement) continue;
    const Mat3 stance = port.cross(body::SegmentName::whole_body);
    LaidPath path = lay_path(*shape, start, port.position(JointName::center_of_gravity), stance);
    if (path.samples.empty()) continue;
    const std::size_t index = paths_.size();
    paths_.push_back(std::move(path));
    const LaidPath& p = paths_.back();
    // The steps under the path, one after the other: each from where the last one ended, its
    // midpoint on the path (Figure 6.1), its length the sign's step length.
    Vec3 c = flat(port.position(JointName::center_of_gravity));
    double after = 0;
    double yaw = yaw_of(flat(stance[0]));
    std::vector<std::size_t> chain;
    std::optional<Rational> previous_start;
    for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
      const SignInterval& sg = context_.plan.signs[k];
      if (sg.start < p.start || sg.start >= p.end || !context_.sign_at(k) ||
          !stance_.feet().count(sg.joint))
        continue;
      if (path_steps_[k] || (previous_start && *previous_start == sg.start)) continue;
      previous_start = sg.start;
      const Vec3 delta = context_.displacement_of(*context_.sign_at(k), port);
      const double length = glm::length(delta);
      PathStep ps;
      ps.path = index;
      ps.c0 = c;
      ps.mid = c;
      ps.c1 = c;
      ps.mid_arc = after;
      ps.yaw = yaw;
      if (length > 1e-9) {
        const auto m = midpoint_arc(p, c, length / 2, after);
        if (!m) continue;
        // The sign's direction in the stance (forward, side, diagonal) stays that direction
        // relative to the path: the stance turns so that it points along the step's chord.
        const double bearing = yaw_of(delta) - yaw_of(flat(stance[0]));
        ps.mid_arc = *m;
        ps.mid = p.point(*m);
        ps.c1 = 2.0 * ps.mid - c;
        ps.yaw = yaw + std::remainder(yaw_of(ps.c1 - c) - bearing - yaw, 2 * body::kPi);
      }
      path_steps_[k] = ps;
      chain.push_back(k);
      c = ps.c1;
      after = ps.mid_arc;
      yaw = ps.yaw;
    }
    // The facing is the step's at its midpoint and turns steadily between midpoints (chosen:
    // each sign turns from the mean of its and the previous step's facing to the mean of its
    // and the next one's).
    double begin = yaw_of(flat(stance[0]));
    for (std::size_t j = 0; j < chain.size(); ++j) {
      PathStep& ps = *path_steps_[chain[j]];
      ps.yaw_begin = begin;
      ps.yaw_end = j + 1 < chain.size() ? (ps.yaw + path_steps_[chain[j + 1]]->yaw) / 2 : ps.yaw;
      begin = ps.yaw_end;
    }
  }
}

double ProgressionProcessor::path_rise_at(const PathStep& ps, double w) const {
  // The centre of gravity at `w` of its step (0 at c0, 1 at c1): its station along the path is
  // from half a step before the midpoint to half a step after.
  const double station = ps.mid_arc + (w - 0.5) * glm::length(ps.c1 - ps.c0);
  return std::clamp(
      paths_.at(ps.path).height(station),
      -(context_.options.support_reach - context_.options.low_reach) * context_.figure.reach,
      levels_.high_lift());
}

const PathStep* ProgressionProcessor::path_step(std::size_t sign) const {
  return sign < path_steps_.size() && path_steps_[sign] ? &*path_steps_[sign] : nullptr;
}

void ProgressionProcessor::follow_path(const Rational& t, const Rational& t1,
                                       actors::BodyPort& port) {
  // The sign under a path that is active now (the latest begun).
  const PathStep* ps = nullptr;
  const SignInterval* sg = nullptr;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    const SignInterval& s = context_.plan.signs[k];
    if (s.start <= t && t < s.end && path_step(k)) {
      ps = path_step(k);
      sg = &s;
    }
  }
  if (!ps) return;
  // The whole body turns about the vertical through the centre of gravity; planted feet keep
  // their spot and frame (the legs turn at the hips), the landing foot comes down turned.
  const double f = std::clamp(to_double((t1 - sg->start) / (sg->end - sg->start)), 0.0, 1.0);
  // §6.1 "the path is defined in three dimensions": the centre of gravity rises or sinks with
  // the path's z where it is along the step (its station: from half a step before the midpoint
  // to half a step after, as the pendulum carries it), within what the legs can do (chosen: down to
  // the low level's bend, up to the high level's rise; docs/progression.md, "Paths that rise").
  double w = f;  // where the centre of gravity is along its step: the pendulum's parameter
  if (active_ && &context_.plan.signs[active_->sign] == sg &&
      std::abs(active_->s1 - active_->s0) > 1e-12)
    w = (std::sin(active_->theta0 + (active_->theta1 - active_->theta0) * f) - active_->s0) /
        (active_->s1 - active_->s0);
  path_rise_ = path_rise_at(*ps, w);
  // A turn taken by a step under the path adds to its facing (turns.cpp, turn_on_path).
  const double target = ps->yaw_begin + (ps->yaw_end - ps->yaw_begin) * f + path_turn_;
  const double now = yaw_of(flat(port.cross(body::SegmentName::whole_body)[0]));
  const double delta = std::remainder(target - now, 2 * body::kPi);
  if (std::abs(delta) > 1e-12)
    port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
}

Vec3 ProgressionProcessor::path_landing(const PathStep& ps, const Vec3& offset) const {
  // The offset of the foot from its step's midpoint, in the step's facing: its part along the
  // chord is laid along the path (the foot's station), the rest across the path's tangent there
  // (so that side steps put both feet on the path, forward steps either side of it).
  const LaidPath& p = paths_.at(ps.path);
  const Vec3 u = horizontal_unit(ps.c1 - ps.c0, p.tangent(ps.mid_arc));
  const double along = glm::dot(offset, u);
  const Vec3 across = flat(offset) - along * u;
  const double station = ps.mid_arc + along;
  const Vec3 t = p.tangent(station);
  const double turn = std::atan2(glm::cross(u, t).z, glm::dot(u, t));
  return p.point(station) + body::rotation_about(Vec3(0, 0, 1), turn) * across;
}

}  // namespace labansim::progression
