// §3.3 MOVE: the candidate pose of a linkage of one to three segments whose joints take given
// positions (chain.hpp, chain_candidate).
#include <cmath>

#include "body/chain.hpp"

namespace labansim::body::detail {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }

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

}  // namespace

Candidate chain_candidate(const BodyDataBase& db, const Chain& ch, const Points& p,
                          const TwistChoice& twists) {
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

}  // namespace labansim::body::detail
