#include "body/surface_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace labansim::body {

std::optional<SurfaceHit> closest_point_on_spheres(const std::vector<Sphere>& spheres,
                                                   const Vec3& origin, const Mat3& cross,
                                                   const Vec3& p) {
  if (spheres.empty()) return std::nullopt;
  auto centre = [&](std::size_t k) { return origin + cross * spheres[k].origin; };
  // Between spheres a and b (centres c_a, c_b, radii r_a, r_b, length L apart), the sphere at
  // s along the axis has radius r_a + k s, k = (r_b - r_a) / L; the signed distance from p to it,
  // sqrt((x - s)^2 + h^2) - r_a - k s (x along the axis, h across it), is convex in s and least
  // at s = x + k h / sqrt(1 - k^2), clamped to [0, L] (|k| >= 1: one sphere holds the other,
  // the better end).
  double best_gap = std::numeric_limits<double>::infinity();
  Vec3 best_centre = centre(0);
  double best_radius = spheres[0].radius;
  auto consider = [&](const Vec3& c, double r) {
    if (const double g = glm::length(p - c) - r; g < best_gap) {
      best_gap = g;
      best_centre = c;
      best_radius = r;
    }
  };
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    consider(centre(a), spheres[a].radius);
    if (a + 1 == spheres.size()) break;
    const Vec3 ca = centre(a), d = centre(a + 1) - ca;
    const double length = glm::length(d);
    if (length < 1e-12) continue;
    const Vec3 u = d / length;
    const double k = (spheres[a + 1].radius - spheres[a].radius) / length;
    if (std::abs(k) >= 1.0) continue;
    const double x = glm::dot(p - ca, u);
    const double h = glm::length(p - ca - x * u);
    const double s = std::clamp(x + k * h / std::sqrt(1.0 - k * k), 0.0, length);
    consider(ca + s * u, spheres[a].radius + k * s);
  }
  const Vec3 out = p - best_centre;
  if (glm::length(out) < 1e-12) return std::nullopt;
  const Vec3 n = glm::normalize(out);
  return SurfaceHit{best_centre + best_radius * n, n, best_radius};
}

namespace {

// The alternating rounds from `start`: the surface point they end on and the gap of its
// sphere to the other place (the distance from the sphere's centre to the other place's
// point nearest it, less the radius: negative when the sphere dips into the other).
struct SlideEnd {
  Vec3 point{0.0};
  double gap = std::numeric_limits<double>::infinity();
};

SlideEnd alternate(const std::vector<Sphere>& spheres, const Vec3& origin, const Mat3& cross,
                   const Vec3& start, const std::function<Vec3(const Vec3&)>& other) {
  SlideEnd end{start};
  std::optional<SurfaceHit> last;
  for (int k = 0; k < kSlideRounds; ++k) {
    const auto hit = closest_point_on_spheres(spheres, origin, cross, other(end.point));
    if (!hit) break;
    const double moved = glm::length(hit->point - end.point);
    end.point = hit->point;
    last = hit;
    if (moved < 1e-9) break;
  }
  if (last) {
    const Vec3 centre = last->point - last->radius * last->normal;
    end.gap = glm::length(other(centre) - centre) - last->radius;
  }
  return end;
}

}  // namespace

Vec3 slide_on_spheres(const std::vector<Sphere>& spheres, const Vec3& origin, const Mat3& cross,
                      const Vec3& start, const std::function<Vec3(const Vec3&)>& other) {
  // §5.2 "a sliding location will allow a contact to occur anywhere": alternating nearest
  // points (our choice: the paper says nothing of how the sliding point is found).
  const SlideEnd local = alternate(spheres, origin, cross, start, other);
  // The joined surface sampled: the sphere whose centre lies nearest the other place, less
  // its radius (docs/contacts.md, "Sliding active places").
  double best_gap = std::numeric_limits<double>::infinity();
  Vec3 best_point(0.0);
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    for (int i = 0; i < kSlideSamples && (i == 0 || a + 1 < spheres.size()); ++i) {
      const double t = static_cast<double>(i) / kSlideSamples;
      const Vec3 c =
          origin + cross * (i == 0 ? spheres[a].origin
                                   : glm::mix(spheres[a].origin, spheres[a + 1].origin, t));
      const double r =
          i == 0 ? spheres[a].radius : glm::mix(spheres[a].radius, spheres[a + 1].radius, t);
      const Vec3 q = other(c);
      const double d = glm::length(q - c);
      if (d < 1e-12 || !(d - r < best_gap)) continue;
      best_gap = d - r;
      best_point = c + (q - c) * (r / d);
    }
  }
  if (!(best_gap < local.gap - 1e-5)) return local.point;
  const SlideEnd sampled = alternate(spheres, origin, cross, best_point, other);
  return sampled.gap < local.gap ? sampled.point : local.point;
}

Vec3 sphere_point_toward(const Sphere& sphere, const Vec3& origin, const Mat3& cross,
                         const Vec3& toward) {
  const Vec3 centre = origin + cross * sphere.origin;
  const Vec3 d = toward - centre;
  const double length = glm::length(d);
  if (length < 1e-12) return centre;
  return centre + d * (sphere.radius / length);
}

PlaceAlong place_along(std::span<const double> lengths, double fraction) {
  double total = 0;
  for (const double l : lengths) total += l;
  const double target = fraction * total;
  double s = 0;
  std::size_t k = 0;
  for (; k + 1 < lengths.size(); ++k) {
    if (s + lengths[k] > target) break;
    s += lengths[k];
  }
  const double l = lengths[k];
  return {k, l > 0 ? std::clamp((target - s) / l, 0.0, 1.0) : 0.0};
}

Vec3 surface_normal(const Vec3& axis, const Mat3& cross, const Vec3& forward, double turn,
                    bool right) {
  Vec3 zero = cross * forward;
  zero -= glm::dot(zero, axis) * axis;
  zero = glm::length(zero) > 1e-9 ? glm::normalize(zero) : any_perpendicular(axis);
  const double sense = right ? -1.0 : 1.0;
  const double angle = sense * 2 * kPi * turn;
  return rotation_about(axis, angle) * zero;
}

}  // namespace labansim::body
