#include "progression/support_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::progression {

using body::JointName;
using body::SegmentName;

Leg leg_of(JointName ankle) {
  if (ankle == JointName::right_ankle) {
    return {JointName::right_ankle,       JointName::right_hip,    JointName::right_knee,
            JointName::right_end_of_foot, SegmentName::right_foot, SegmentName::right_thigh,
            SegmentName::right_shank};
  }
  return {};
}

namespace {
Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }
}  // namespace

std::vector<Vec3> floor_points(actors::BodyPort& port, SegmentName foot) {
  std::vector<Vec3> out;
  const auto spheres = port.segment(foot).surface;
  for (const auto& s : spheres) {
    const Vec3 c = port.point_on(foot, s.origin);
    if (c.z - s.radius <= kFloorTolerance) out.push_back(flat(c));
  }
  return out;
}

std::vector<Vec3> sole_points(actors::BodyPort& port, SegmentName foot) {
  std::vector<Vec3> out;
  const auto spheres = port.segment(foot).surface;
  for (const auto& s : spheres) out.push_back(flat(port.point_on(foot, s.origin)));
  return out;
}

Vec3 contact_centre(actors::BodyPort& port, SegmentName foot) {
  const auto pts = sole_points(port, foot);
  Vec3 sum(0.0);
  for (const auto& p : pts) sum += p;
  return pts.empty() ? sum : sum / static_cast<double>(pts.size());
}

Vec3 toe_pivot(actors::BodyPort& port, SegmentName foot) {
  const auto spheres = port.segment(foot).surface;
  Vec3 best(0.0);
  double far = -1e300;
  for (const auto& s : spheres) {
    if (s.origin.z > far) {  // Z runs from the ankle toward the toes
      far = s.origin.z;
      best = port.point_on(foot, s.origin);
    }
  }
  return best;
}

bool place_leg(actors::BodyPort& port, const Leg& leg, const Vec3& ankle, const Mat3& frame,
               double swivel_offset) {
  return leg_residual(port, leg, ankle, frame, swivel_offset) < 1e-6;
}

double leg_residual(actors::BodyPort& port, const Leg& leg, const Vec3& ankle, const Mat3& frame,
                    double swivel_offset) {
  const auto m = port.move(leg.ankle, ankle, leg.hip);
  {
    const Vec3 h = port.position(leg.hip);
    const Vec3 a = port.position(leg.ankle);
    const Vec3 k = port.position(leg.knee);
    if (glm::length(a - h) > 1e-6) {
      const Vec3 axis = glm::normalize(a - h);
      const Vec3 fwd = frame[2];
      const Vec3 u = fwd - glm::dot(fwd, axis) * axis;
      const Vec3 v = (k - h) - glm::dot(k - h, axis) * axis;
      if (glm::length(u) > 1e-6 && glm::length(v) > 1e-6) {
        const double swivel =
            std::atan2(glm::dot(axis, glm::cross(v, u)), glm::dot(v, u)) + swivel_offset;
        if (std::abs(swivel) > 1e-9) port.rotate(leg.ankle, axis, swivel, leg.hip);
      }
    }
  }
  const Mat3 now = port.cross(leg.foot);
  Vec3 axis;
  const double angle = body::axis_angle(frame * glm::transpose(now), axis);
  body::PrimitiveResult r;
  if (angle > 1e-12) r = port.rotate(leg.toe, axis, angle, leg.ankle);
  return (m.completed ? 0.0 : m.residual) + (r.completed ? 0.0 : r.residual);
}

std::vector<Vec3> convex_hull(std::vector<Vec3> pts) {
  for (auto& p : pts) p = flat(p);
  std::sort(pts.begin(), pts.end(),
            [](const Vec3& a, const Vec3& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [](const Vec3& a, const Vec3& b) { return glm::length(a - b) < 1e-12; }),
            pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Vec3& o, const Vec3& a, const Vec3& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Vec3> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // Andrew's monotone chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 1e-15) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 1e-15) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

namespace {
Vec3 nearest_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 d = b - a;
  const double l2 = glm::dot(d, d);
  const double t = l2 > 0 ? std::clamp(glm::dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return a + t * d;
}
Vec3 nearest_on_boundary(const std::vector<Vec3>& hull, const Vec3& p) {
  if (hull.size() == 1) return hull[0];
  Vec3 best = hull[0];
  double bd = 1e300;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec3 q = nearest_on_segment(hull[i], hull[(i + 1) % hull.size()], p);
    const double d = glm::length(q - p);
    if (d < bd) {
      bd = d;
      best = q;
    }
  }
  return best;
}
}  // namespace

bool inside(const std::vector<Vec3>& hull, const Vec3& p, double tolerance) {
  const Vec3 q = flat(p);
  if (hull.empty()) return false;
  if (hull.size() < 3) return glm::length(nearest_on_boundary(hull, q) - q) <= tolerance;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec3& a = hull[i];
    const Vec3& b = hull[(i + 1) % hull.size()];
    const double c = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    if (c < -tolerance * glm::length(b - a)) return false;
  }
  return true;
}

Vec3 nearest_inside(const std::vector<Vec3>& hull, const Vec3& p, double margin) {
  const Vec3 q = flat(p);
  Vec3 centroid(0.0);
  for (const auto& h : hull) centroid += h;
  centroid /= static_cast<double>(std::max<std::size_t>(1, hull.size()));
  const Vec3 n = inside(hull, q) ? q : nearest_on_boundary(hull, q);
  const Vec3 to_c = centroid - n;
  const double d = glm::length(to_c);
  return d > margin ? n + to_c * (margin / d) : centroid;
}

}  // namespace labansim::progression
