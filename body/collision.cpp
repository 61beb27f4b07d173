#include "body/collision.hpp"

#include <array>

namespace labansim::body {
namespace {

bool shares_joint(SegmentName a, SegmentName b) {
  const auto ea = anatomical_ends(a), eb = anatomical_ends(b);
  return ea.proximal == eb.proximal || ea.proximal == eb.distal || ea.distal == eb.proximal ||
         ea.distal == eb.distal;
}

bool is_rigid_link(SegmentName s) {
  return s == SegmentName::left_pelvic_link || s == SegmentName::right_pelvic_link ||
         s == SegmentName::left_sternal_link || s == SegmentName::right_sternal_link;
}

std::string nearest_feature(const BodyDataBase& db, SegmentName s, std::size_t sphere,
                            const Vec3& toward) {
  const Sphere& sp = db.segment(s).surface[sphere];
  const Mat3 cross = db.cross(s);
  std::string best;
  double best_dot = -2;
  for (const Feature& f : sp.features) {
    const double d = glm::dot(cross * f.direction, toward);
    if (d > best_dot) {
      best_dot = d;
      best = f.name;
    }
  }
  return best;
}

bool adjacent_by_skeleton(SegmentName a, SegmentName b) {
  if (a == b || shares_joint(a, b)) return true;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName l = segment_at(i);
    if (is_rigid_link(l) && shares_joint(a, l) && shares_joint(b, l)) return true;
  }
  return false;
}

}  // namespace

bool adjacent(SegmentName a, SegmentName b) {
  // The anatomy does not change: a table of every pair, made once.
  static const auto table = [] {
    std::array<std::array<bool, kBodySegmentCount>, kBodySegmentCount> t{};
    for (int i = 0; i < kBodySegmentCount; ++i)
      for (int k = 0; k < kBodySegmentCount; ++k)
        t[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
            adjacent_by_skeleton(segment_at(i), segment_at(k));
    return t;
  }();
  const auto ia = static_cast<std::size_t>(index(a)), ib = static_cast<std::size_t>(index(b));
  if (ia >= table.size() || ib >= table.size()) return adjacent_by_skeleton(a, b);
  return table[ia][ib];
}

std::vector<Collision> find_collisions(const BodyDataBase& db, double tolerance) {
  // Every pair of non-adjacent segments is compared (no pair is skipped), but each segment's
  // enclosure centre and sphere centres are computed once per call instead of once per pair:
  // the same point_on of the same pose, so the same numbers (tests/body/collision_test.cpp
  // compares with the pair-by-pair computation on random poses).
  std::array<Vec3, kBodySegmentCount> enclosure{};
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName a = segment_at(i);
    const Segment& sa = db.segment(a);
    if (!sa.surface.empty())
      enclosure[static_cast<std::size_t>(i)] = db.point_on(a, sa.enclosure.origin);
  }
  // Sphere centres of a segment, computed when one of its pairs first passes the enclosures.
  std::array<std::vector<Vec3>, kBodySegmentCount> centres;
  auto centres_of = [&](int i) -> const std::vector<Vec3>& {
    auto& c = centres[static_cast<std::size_t>(i)];
    const SegmentName s = segment_at(i);
    if (c.empty()) {
      const std::size_t n = db.segment(s).surface.size();
      c.reserve(n);
      for (std::size_t p = 0; p < n; ++p) c.push_back(db.sphere_centre(s, p));
    }
    return c;
  };
  std::vector<Collision> out;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName a = segment_at(i);
    const Segment& sa = db.segment(a);
    if (sa.surface.empty()) continue;
    const Vec3& ea = enclosure[static_cast<std::size_t>(i)];
    for (int k = i + 1; k < kBodySegmentCount; ++k) {
      const SegmentName b = segment_at(k);
      const Segment& sb = db.segment(b);
      if (sb.surface.empty() || adjacent(a, b)) continue;
      const Vec3& eb = enclosure[static_cast<std::size_t>(k)];
      if (glm::length(ea - eb) >= sa.enclosure.radius + sb.enclosure.radius) continue;
      const auto& ca_all = centres_of(i);
      const auto& cb_all = centres_of(k);
      Collision deepest;
      for (std::size_t p = 0; p < sa.surface.size(); ++p) {
        const Vec3& ca = ca_all[p];
        for (std::size_t q = 0; q < sb.surface.size(); ++q) {
          const Vec3& cb = cb_all[q];
          const double depth = sa.surface[p].radius + sb.surface[q].radius - glm::length(ca - cb);
          if (depth > tolerance && depth > deepest.depth) {
            deepest = {a,
                       b,
                       p,
                       q,
                       nearest_feature(db, a, p, cb - ca),
                       nearest_feature(db, b, q, ca - cb),
                       depth};
          }
        }
      }
      if (deepest.depth > 0) out.push_back(deepest);
    }
  }
  return out;
}

}  // namespace labansim::body
