// The points of a segment's surface in the room (§3.1 spheres, Figure 3.7's twist) and the
// centre of gravity, with what is kept of them per pose (data_base.hpp: twisted_points,
// placed_points): BodyDataBase's members that the collision check, the support ledger and the
// contacts call most.
#include <bit>
#include <cassert>
#include <cstring>

#include "body/data_base.hpp"

namespace labansim::body {
namespace {

constexpr std::size_t at(SegmentName s) { return static_cast<std::size_t>(index(s)); }

}  // namespace

namespace {
// Figure 3.7: a point twists in proportion to its distance along the segment.
Vec3 twisted(const Segment& seg, const Vec3& local) {
  const double frac = seg.distance > 0 ? local.z / seg.distance : 1.0;
  const Mat3 twist = rotation_about(Vec3(0, 0, 1), seg.twist.current * (frac - 1.0));
  return twist * local;
}
}  // namespace

Vec3 BodyDataBase::point_on(SegmentName s, const Vec3& local) const {
  if (s == SegmentName::room) return local;
  if (s == SegmentName::whole_body) return position(JointName::center_of_gravity) + stance_ * local;
  return position(anatomical_ends(s).proximal) + pose_.frames[at(s)] * twisted(segment(s), local);
}

Vec3 BodyDataBase::sphere_centre(SegmentName s, std::size_t sphere) const {
  return point_on(s, segment(s).surface[sphere].origin);
}

std::span<const Vec3> BodyDataBase::twisted_points(std::size_t i) const {
  const Segment& seg = segments_[i];
  const std::uint32_t bit = std::uint32_t{1} << i;
  Vec3* out = twisted_.data() + points_at_[i];
  // The same twist (bit for bit), the same points: twisted() depends on nothing else that
  // changes.
  if ((twisted_valid_ & bit) == 0 || std::bit_cast<std::uint64_t>(twisted_for_[i]) !=
                                         std::bit_cast<std::uint64_t>(seg.twist.current)) {
    const std::size_t n = seg.surface.size();
    for (std::size_t k = 0; k < n; ++k) out[k] = twisted(seg, seg.surface[k].origin);
    out[n] = twisted(seg, seg.enclosure.origin);
    out[n + 1] = twisted(seg, seg.centroid);
    twisted_for_[i] = seg.twist.current;
    twisted_valid_ |= bit;
  }
  return {out, points_at_[i + 1] - points_at_[i]};
}

std::span<const Vec3> BodyDataBase::placed_points(std::size_t i) const {
  const std::uint32_t bit = std::uint32_t{1} << i;
  Vec3* out = placed_.data() + points_at_[i];
  const std::size_t count = points_at_[i + 1] - points_at_[i] - 1;  // all but the centroid
  if ((placed_valid_ & bit) == 0) {
    const auto local = twisted_points(i);
    // As point_on: the proximal joint's position plus the frame times the twisted point.
    const Vec3 origin = position(anatomical_ends(segment_at(static_cast<int>(i))).proximal);
    const Mat3& frame = pose_.frames[i];
    bool changed = false;
    for (std::size_t k = 0; k < count; ++k) {
      const Vec3 v = origin + frame * local[k];
      changed |= std::memcmp(&v, &out[k], sizeof(Vec3)) != 0;
      out[k] = v;
    }
    // The same bits as before: what was computed from them (find_collisions) still holds.
    if (changed) ++placed_generation_[i];
    placed_valid_ |= bit;
  }
  return {out, count};
}

std::span<const Vec3> BodyDataBase::sphere_centres(SegmentName s) const {
  assert(index(s) < kBodySegmentCount);
  return placed_points(at(s)).first(segment(s).surface.size());
}

Vec3 BodyDataBase::enclosure_centre(SegmentName s) const {
  assert(index(s) < kBodySegmentCount);
  return placed_points(at(s))[segment(s).surface.size()];
}

Vec3 BodyDataBase::weighted_centroids() const {
  Vec3 sum(0.0);
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    if (!(s.mass > 0)) continue;
    // point_on(s.name, s.centroid), with the twisted centroid kept while the twist is the same.
    const Vec3 centroid =
        position(anatomical_ends(s.name).proximal) + pose_.frames[i] * twisted_points(i).back();
    sum += s.mass * centroid;
  }
  return total_mass_ > 0 ? sum / total_mass_ : position(JointName::center_hip);
}

}  // namespace labansim::body
