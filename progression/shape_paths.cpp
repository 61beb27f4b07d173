// §6.1 shape descriptions as paths of the centre of gravity: laying the path on the floor and
// the midpoint rule of Figure 6.1 (docs/progression.md, "Shape paths").
#include "progression/shape_paths.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"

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

}  // namespace labansim::progression
