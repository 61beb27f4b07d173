#pragma once
// The checks of a kneel's frames (docs/progression.md, "Kneeling"), shared by the kneel tests:
// spheres on the floor, supports by name, knee spheres not sliding, the centre of gravity over
// the frame's support polygon (§6.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "progression/support_geometry.hpp"
#include "score_run.hpp"

namespace labansim::testing {

// The lowest point of a segment's spheres in a pose.
inline double lowest(const PoseGeometry& g, body::SegmentName s) {
  double low = 1e300;
  for (std::size_t k = 0; k < g.spheres(s); ++k)
    low = std::min(low, g.sphere(s, k).z - g.radius(s, k));
  return low;
}

inline bool supports_with(const messages::PoseRecord& p, const std::string& prefix) {
  for (const auto& s : p.supports) {
    if (s.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

// Nothing below the floor by more than 1 mm, in any frame from `from`; the lowest point seen.
inline double expect_above_floor(const network::FigureResult& f,
                                 const messages::Rational& from = messages::Rational(0)) {
  double worst = 1e300;
  for (const auto& p : f.poses) {
    if (p.time < from) continue;
    const PoseGeometry g{f.standard, p};
    for (int i = 0; i < body::kBodySegmentCount; ++i) {
      const auto s = body::segment_at(i);
      if (g.spheres(s) == 0) continue;
      const double low = lowest(g, s);
      worst = std::min(worst, low);
      EXPECT_GT(low, -1e-3) << body::name(s) << " at " << messages::to_double(p.time);
    }
  }
  return worst;
}

// While a knee supports (its name in the frame's supports), every sphere of its shank and foot
// that touches the floor in two successive frames keeps its floor point within 1 mm.
inline std::size_t expect_knee_no_slide(const network::FigureResult& f, const std::string& name,
                                        body::SegmentName shank, body::SegmentName foot,
                                        double& worst) {
  std::size_t compared = 0;
  for (std::size_t k = 1; k < f.poses.size(); ++k) {
    if (!supports_with(f.poses[k], name) || !supports_with(f.poses[k - 1], name)) continue;
    const PoseGeometry g0{f.standard, f.poses[k - 1]}, g1{f.standard, f.poses[k]};
    for (body::SegmentName s : {shank, foot}) {
      for (std::size_t i = 0; i < g1.spheres(s); ++i) {
        const body::Vec3 a = g0.sphere(s, i), b = g1.sphere(s, i);
        const double r = g1.radius(s, i);
        if (a.z - r > 1e-3 || b.z - r > 1e-3) continue;
        ++compared;
        const double slide = glm::length(body::Vec3(b.x - a.x, b.y - a.y, 0.0));
        worst = std::max(worst, slide);
        EXPECT_LT(slide, 1e-3) << body::name(s) << " " << i << " at "
                               << messages::to_double(f.poses[k].time);
      }
    }
  }
  return compared;
}

// How far (metres, horizontally) the centre of gravity's projection lies outside the polygon
// (or line, or point) of the frame's support points (§6.2); 0 inside.
inline double outside_support(const messages::PoseRecord& p) {
  std::vector<body::Vec3> points;
  for (const auto& s : p.support_points) points.push_back(s.point);
  const auto hull = progression::convex_hull(points);
  if (hull.empty()) return 1e300;
  const body::Vec3 c = at(p, body::JointName::center_of_gravity);
  const body::Vec3 q(c.x, c.y, 0.0);
  if (progression::inside(hull, q)) return 0.0;
  return glm::length(progression::nearest_inside(hull, q, 0.0) - q);
}

// The centre of gravity over the polygon of the frame's support points (§6.2).
inline bool balanced(const messages::PoseRecord& p) {
  std::vector<body::Vec3> points;
  for (const auto& s : p.support_points) points.push_back(s.point);
  const auto hull = progression::convex_hull(points);
  return hull.size() >= 3 && progression::inside(hull, at(p, body::JointName::center_of_gravity));
}

inline bool has_contact(const network::FigureResult& f, messages::GeneratedContact::Action action,
                        body::JointName j, const messages::Rational& t) {
  for (const auto& c : f.contact_notes) {
    if (c.action == action && c.joint == j && c.at == t) return true;
  }
  return false;
}

}  // namespace labansim::testing
