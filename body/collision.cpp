#include "body/collision.hpp"

#include <array>
#include <bit>
#include <cstdint>

namespace labansim::body {
namespace {

/// One bit per body segment (bit i: segment_at(i)).
using SegmentMask = std::uint32_t;
static_assert(kBodySegmentCount <= 32, "a SegmentMask holds every body segment");

bool shares_joint(SegmentName a, SegmentName b) {
  const auto ea = anatomical_ends(a), eb = anatomical_ends(b);
  return ea.proximal == eb.proximal || ea.proximal == eb.distal || ea.distal == eb.proximal ||
         ea.distal == eb.distal;
}

bool is_rigid_link(SegmentName s) {
  return s == SegmentName::left_pelvic_link || s == SegmentName::right_pelvic_link ||
         s == SegmentName::left_sternal_link || s == SegmentName::right_sternal_link;
}

bool adjacent_by_skeleton(SegmentName a, SegmentName b) {
  if (a == b || shares_joint(a, b)) return true;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const SegmentName l = segment_at(i);
    if (is_rigid_link(l) && shares_joint(a, l) && shares_joint(b, l)) return true;
  }
  return false;
}

// The anatomy does not change: for each segment, the mask of the segments adjacent to it,
// made once.
const std::array<SegmentMask, kBodySegmentCount>& adjacency() {
  static const auto table = [] {
    std::array<SegmentMask, kBodySegmentCount> t{};
    for (int i = 0; i < kBodySegmentCount; ++i)
      for (int k = 0; k < kBodySegmentCount; ++k)
        if (adjacent_by_skeleton(segment_at(i), segment_at(k)))
          t[static_cast<std::size_t>(i)] |= SegmentMask{1} << k;
    return t;
  }();
  return table;
}

std::string nearest_feature(const BodyDataBase& db, SegmentName s, std::size_t sphere,
                            const Vec3& toward) {
  const Sphere& sp = db.segment(s).surface[sphere];
  if (sp.features.empty()) return {};
  const Mat3 cross = db.cross(s);
  const Feature* best = nullptr;
  double best_dot = -2;
  for (const Feature& f : sp.features) {
    const double d = glm::dot(cross * f.direction, toward);
    if (d > best_dot) {
      best_dot = d;
      best = &f;
    }
  }
  return best != nullptr ? best->name : std::string();
}

}  // namespace

bool adjacent(SegmentName a, SegmentName b) {
  const int ia = index(a), ib = index(b);
  if (ia >= kBodySegmentCount || ib >= kBodySegmentCount) return adjacent_by_skeleton(a, b);
  return (adjacency()[static_cast<std::size_t>(ia)] >> ib & 1U) != 0;
}

std::vector<Collision> find_collisions(const BodyDataBase& db, double tolerance) {
  // Broadphase: each segment's enclosure once per call, adjacency from the table, and only the
  // pairs whose enclosures overlap go on to their surface spheres. The pairs are visited in
  // segment order and every number is computed as the pair-by-pair definition computes it
  // (tests/body/collision_test.cpp compares the two on random poses), so the list is the same.
  // A pair is computed again only when the centres of one of its segments have other bits
  // than at the last call (placed_generation): the same centres give the same numbers; the
  // features, which also depend on the frames, are named anew for every colliding pair.
  const auto& adjacent_to = adjacency();
  CollisionMemo& memo = db.collision_memo();
  const bool reuse = memo.valid && std::bit_cast<std::uint64_t>(memo.tolerance) ==
                                       std::bit_cast<std::uint64_t>(tolerance);
  std::array<Vec3, kBodySegmentCount> enclosure{};
  SegmentMask with_surface = 0, moved = 0;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    const auto at = static_cast<std::size_t>(i);
    const SegmentName a = segment_at(i);
    if (db.segment(a).surface.empty()) continue;
    enclosure[at] = db.enclosure_centre(a);
    with_surface |= SegmentMask{1} << i;
    if (!reuse || memo.generation[at] != db.placed_generation(at)) moved |= SegmentMask{1} << i;
    memo.generation[at] = db.placed_generation(at);
  }
  memo.valid = true;
  memo.tolerance = tolerance;
  for (SegmentMask left = with_surface; left != 0; left &= left - 1) {
    const int i = std::countr_zero(left);
    const SegmentName a = segment_at(i);
    const Segment& sa = db.segment(a);
    const Vec3& ea = enclosure[static_cast<std::size_t>(i)];
    // The segments after `a` with a surface that are not adjacent to it, of which those whose
    // pair with `a` may have changed.
    SegmentMask others =
        with_surface & ~adjacent_to[static_cast<std::size_t>(i)] & ~((SegmentMask{2} << i) - 1);
    if ((moved >> i & 1U) == 0) others &= moved;
    SegmentMask& colliding = memo.colliding[static_cast<std::size_t>(i)];
    for (; others != 0; others &= others - 1) {
      const int k = std::countr_zero(others);
      const SegmentMask bit = SegmentMask{1} << k;
      colliding &= ~bit;
      const SegmentName b = segment_at(k);
      const Segment& sb = db.segment(b);
      const Vec3& eb = enclosure[static_cast<std::size_t>(k)];
      if (glm::length(ea - eb) >= sa.enclosure.radius + sb.enclosure.radius) continue;
      const auto ca = db.sphere_centres(a);
      const auto cb = db.sphere_centres(b);
      double deepest = 0;
      std::size_t best_p = 0, best_q = 0;
      for (std::size_t p = 0; p < sa.surface.size(); ++p) {
        for (std::size_t q = 0; q < sb.surface.size(); ++q) {
          const double depth =
              sa.surface[p].radius + sb.surface[q].radius - glm::length(ca[p] - cb[q]);
          if (depth > tolerance && depth > deepest) {
            deepest = depth;
            best_p = p;
            best_q = q;
          }
        }
      }
      if (deepest > 0) {
        colliding |= bit;
        memo.deepest[static_cast<std::size_t>(i * kBodySegmentCount + k)] = {
            deepest, static_cast<std::uint32_t>(best_p), static_cast<std::uint32_t>(best_q)};
      }
    }
  }
  std::vector<Collision> out;
  for (int i = 0; i < kBodySegmentCount; ++i) {
    for (SegmentMask c = memo.colliding[static_cast<std::size_t>(i)]; c != 0; c &= c - 1) {
      const int k = std::countr_zero(c);
      const SegmentName a = segment_at(i), b = segment_at(k);
      const auto& d = memo.deepest[static_cast<std::size_t>(i * kBodySegmentCount + k)];
      const Vec3 pa = db.sphere_centres(a)[d.sphere_a], pb = db.sphere_centres(b)[d.sphere_b];
      out.push_back({a, b, d.sphere_a, d.sphere_b, nearest_feature(db, a, d.sphere_a, pb - pa),
                     nearest_feature(db, b, d.sphere_b, pa - pb), d.depth});
    }
  }
  return out;
}

}  // namespace labansim::body
