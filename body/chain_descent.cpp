// The limit-respecting descent that every MOVE falls back on, for linkages of any length
// (docs/body.md "MOVE").
#include <bitset>
#include <cmath>

#include "body/chain.hpp"

namespace labansim::body::detail {
namespace {
constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }
}  // namespace

Chain make_chain(const BodyDataBase& db, const JointPath& joints) {
  Chain c{{joints.begin(), joints.end()}, {}, {}};
  for (std::size_t i = 1; i < joints.size(); ++i) {
    const SegmentName s = *db.rooting().proximal_segment(joints[i]);
    c.segs.push_back(s);
    c.len.push_back(db.segment(s).distance);
  }
  return c;
}

// Limit-respecting descent toward the target: cyclic coordinate descent about each chain joint
// (hinges about their axis), then a pattern search of small rotations. Every step is admissible.
void descend(BodyDataBase& db, const Chain& ch, const Vec3& target) {
  const std::size_t k = ch.segs.size();
  const JointName end = ch.joints[k];
  auto distance = [&] { return glm::length(db.position(end) - target); };
  // Whether every relation register is what relation_of measures in the current pose.
  bool measured = false;
  auto try_rotation = [&](std::size_t i, const Mat3& q, bool partial) {
    // partial_rotation(q, t) with q's axis and angle found once (the same bits for every t).
    Vec3 axis(0.0);
    const double angle = partial ? axis_angle(q, axis) : 0.0;
    auto make = [&](double t) {
      Candidate c(db);
      const Mat3 turn = !partial ? q : angle == 0.0 ? Mat3(1.0) : rotation_about(axis, angle * t);
      detail::rotate_beyond(db, c, ch.joints[i + 1], turn, 1);
      return c;
    };
    if (!partial) {
      Candidate c = make(1.0);
      if (!detail::admissible(db, c)) return false;
      const double before = distance();
      Pose saved = db.pose();
      const auto changed = c.changed(db);
      db.commit(c.pose, changed);
      if (distance() < before - 1e-12) {
        measured = false;
        return true;
      }
      // Undone with every relation register measured from the restored pose. When they all
      // were already (an undo of this pose came before), only those the commit refreshed
      // differ: refreshing them alone gives the same registers.
      db.commit(saved, measured ? changed : std::bitset<kBodySegmentCount>().set());
      measured = true;
      return false;
    }
    std::vector<LimitHit> ignored;
    const double t = detail::admissible_fraction(db, make, ignored);
    if (t > 0) {
      detail::commit(db, make(t));
      measured = false;
    }
    return t > 0;
  };
  for (int round = 0; round < 32 && distance() > kReachTolerance; ++round) {
    bool moved = false;
    for (std::size_t i = k; i-- > 0;) {
      const Vec3 pivot = db.position(ch.joints[i]);
      const Vec3 a = db.position(end) - pivot, b = target - pivot;
      if (glm::length(a) < 1e-9 || glm::length(b) < 1e-9) continue;
      moved |= try_rotation(
          i, minimal_rotation(glm::normalize(a), glm::normalize(b), Vec3(0, 0, 1)), true);
    }
    // A round that committed nothing left the data base as it was: every later round would
    // repeat it exactly.
    if (!moved) break;
  }
  // The axes tried about chain joint i: the room's, the next segment's own, and the hinge
  // axis when the articulation there is a hinge (the only admissible turn of a hinge).
  auto axes_at = [&](std::size_t i) {
    std::vector<Vec3> axes{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    axes.push_back(glm::normalize(db.position(ch.joints[i + 1]) - db.position(ch.joints[i])));
    if (i > 0) {
      for (auto [a, b] :
           {std::pair{ch.segs[i], ch.segs[i - 1]}, std::pair{ch.segs[i - 1], ch.segs[i]}}) {
        const Segment& sa = db.segment(a);
        if (sa.reference == b && sa.stop.kind == StopKind::hinge) {
          axes.push_back(db.pose().frames[at(b)] * sa.stop.hinge_axis());
        }
      }
    }
    return axes;
  };
  int budget = 4000;
  for (double step = 8 * kDegree;
       step > 1e-6 * kDegree && distance() > kReachTolerance && budget > 0; step /= 2) {
    bool improved = true;
    while (improved && budget > 0 && distance() > kReachTolerance) {
      improved = false;
      for (std::size_t i = 0; i < k; ++i) {
        for (const Vec3& axis : axes_at(i)) {
          for (double sign : {1.0, -1.0}) {
            --budget;
            if (try_rotation(i, rotation_about(axis, sign * step), false)) improved = true;
          }
        }
      }
    }
  }
}

}  // namespace labansim::body::detail
