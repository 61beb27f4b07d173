#pragma once
// §3 the body data base: segments, joints, the room -> center_of_gravity -> whole_body ->
// root chain of Figure 3.3, and the derived registers (positions with valid flags, twists,
// orientations). Only the primitives of primitives.hpp change it (§3.3).
#include <array>
#include <bitset>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "body/joint.hpp"
#include "body/limit_hit.hpp"
#include "body/one_segment_plan.hpp"
#include "body/segment.hpp"
#include "body/skeleton.hpp"
#include "body/two_segment_plan.hpp"

namespace labansim::body {

struct BodyOverrides;  // body_file.hpp

/// The world rotation of every body segment and the room position of the root joint: all that
/// varies in the data base. Everything else is derived from it.
struct Pose {
  std::array<Mat3, kBodySegmentCount> frames;
  Vec3 root_position;
};

/// find_collisions' results per segment pair (collision.cpp), valid for the centres of the
/// generations (BodyDataBase::placed_generation) it saw.
struct CollisionMemo {
  struct Deepest {
    double depth = 0;
    std::uint32_t sphere_a = 0, sphere_b = 0;
  };
  bool valid = false;
  double tolerance = 0;
  std::array<std::uint32_t, kBodySegmentCount> generation{};
  /// Bit k of colliding[i]: the pair (segment_at(i), segment_at(k)), i < k, collides.
  std::array<std::uint32_t, kBodySegmentCount> colliding{};
  std::array<Deepest, kBodySegmentCount * kBodySegmentCount> deepest{};
};

class BodyDataBase {
 public:
  /// The standard position of §3, dimensioned from the published tables (anthropometry.hpp)
  /// for `height` metres and `mass` kilograms, with body-file overrides applied.
  static BodyDataBase standard(double height = kDefaultHeight, double mass = kDefaultMass);
  static BodyDataBase standard(const BodyOverrides& overrides);

  double height() const { return height_; }
  double total_mass() const { return total_mass_; }

  const Segment& segment(SegmentName s) const {
    return segments_[static_cast<std::size_t>(index(s))];
  }
  /// The joint's registers. `location.new_` is brought up to date first.
  const Joint& joint(JointName j) const;
  /// Room position of a joint (center_of_gravity included), brought up to date (§3.2).
  Vec3 position(JointName j) const {
    const Location& loc = joints_[static_cast<std::size_t>(index(j))].location;
    if (loc.valid) return loc.new_;
    return locate(j);
  }
  /// World rotation of a segment's cross at its anatomical distal end (twist included).
  /// room and whole_body included.
  Mat3 cross(SegmentName s) const;
  /// The segment's cross at its anatomical proximal end (before twist).
  Mat3 proximal_cross(SegmentName s) const;
  /// Room position of a point given in a segment's cross (origin: anatomical proximal joint),
  /// twisted in proportion to its Z as for sphere origins (Figure 3.7).
  Vec3 point_on(SegmentName s, const Vec3& local) const;
  /// Room position of a sphere's centre.
  Vec3 sphere_centre(SegmentName s, std::size_t sphere) const;
  /// Room positions of all the sphere centres of a body segment, in surface order (what
  /// sphere_centre gives for each), computed once per pose.
  std::span<const Vec3> sphere_centres(SegmentName s) const;
  /// Room position of a body segment's enclosure centre (point_on of the enclosure's origin),
  /// computed once per pose.
  Vec3 enclosure_centre(SegmentName s) const;
  /// Changes whenever body segment i's sphere and enclosure centres are computed with other
  /// bits than they had (read them first: it counts the computations made so far).
  std::uint32_t placed_generation(std::size_t i) const { return placed_generation_[i]; }
  /// What find_collisions (collision.cpp) keeps from its last call.
  CollisionMemo& collision_memo() const { return collision_memo_; }

  const Rooting& rooting() const { return rooting_; }
  /// §3: makes `root` the root of the body tree. Changes which joints are proximal, nothing else.
  void reroot(JointName root);

  /// Start of a simulation cycle (§3.2): every valid `new` location is copied to `previous`.
  void begin_cycle();
  /// Sets a joint's forbidden directions (unit vectors, room axes).
  void set_forbidden(JointName j, std::vector<Vec3> directions);
  /// The monitor begins step 3 or 4 of its cycle: MOVE's two-segment plans (and the
  /// relations they cache) live for one step (docs/body.md, "MOVE").
  void begin_step() { forget_plans(); }

  /// The centre of gravity from segment masses and centroids (room coordinates), computed once
  /// per pose (the location of center_of_gravity).
  Vec3 center_of_gravity() const { return position(JointName::center_of_gravity); }
  /// The whole_body segment's rotation (the stance: its X is the line of direction).
  const Mat3& stance() const { return stance_; }

  // --- What the primitives work with (primitives.cpp). ---
  const Pose& pose() const { return pose_; }
  /// Room positions of all body joints for a pose under the current rooting.
  std::array<Vec3, kBodyJointCount> positions_of(const Pose& p) const;
  /// The derived registers of a segment relative to its reference in a pose: unit direction in
  /// the reference cross and current twist (radians).
  struct Relation {
    Vec3 direction;
    double twist;
  };
  Relation relation_of(const Pose& p, SegmentName s) const;
  /// The frame a segment would have with direction `v` (unit, reference cross) and twist `tau`
  /// relative to a reference whose frame is `reference_frame`.
  Mat3 frame_for(SegmentName s, const Mat3& reference_frame, const Vec3& v, double tau) const;
  /// Checks a candidate pose in which the segments marked in `changed_relation` may have a new
  /// relation to their reference; appends the limits violated. Empty means admissible.
  /// `moved` (optional) marks the segments whose frames differ from the current pose, so that
  /// only joints that can have moved are checked against their forbidden directions.
  void check(const Pose& candidate, const std::bitset<kBodySegmentCount>& changed_relation,
             std::vector<LimitHit>& hits,
             const std::bitset<kBodySegmentCount>* moved = nullptr) const;
  /// The smallest margin (radians) of the changed relations to their stop functions and twist
  /// limits: >= 0 when none is violated. Forbidden directions are not included.
  double margin(const Pose& candidate,
                const std::bitset<kBodySegmentCount>& changed_relation) const;
  /// Replaces the pose; refreshes derived registers of the segments marked, invalidates joint
  /// positions.
  void commit(const Pose& p, const std::bitset<kBodySegmentCount>& changed_relation);
  /// MOVE's fast path (two_segment.cpp): the new frames of a two-segment linkage (`plan`,
  /// ending at `end`) with their relation registers, and the new frames of the segments
  /// beyond `end` (plan.beyond). Only the locations of the subtree of the middle joint
  /// change: those of the middle joint and `end` are computed at once (as position() would),
  /// the others become invalid.
  void apply_linkage(const TwoSegmentPlan& plan, JointName end, const Mat3& f1, const Relation& r1,
                     const Mat3& f2, const Relation& r2, std::span<const Mat3> beyond);
  /// MOVE's fast-path plan for a moved joint (two_segment_plan.hpp); made unknown by reroot()
  /// and set_forbidden() (an unknown plan is reset before it is decided again).
  TwoSegmentPlan& two_segment_plan(JointName end) {
    return plans_[static_cast<std::size_t>(index(end))];
  }
  /// MOVE's one-segment fast path (one_segment.cpp): the new frames of the moved segments
  /// (plan.slot order: the segment, then plan.beyond), the relation registers of the changed
  /// segments (plan.changed order) and the moved joint's new location (as position() would
  /// compute it); the locations of the joints beyond become invalid.
  void apply_one_segment(const OneSegmentPlan& plan, JointName end, std::span<const Mat3> frames,
                         std::span<const Relation> changed, const Vec3& end_position);
  /// MOVE's one-segment plan for a moved joint (one_segment_plan.hpp); made unknown by reroot().
  OneSegmentPlan& one_segment_plan(JointName end) {
    return one_plans_[static_cast<std::size_t>(index(end))];
  }
  /// A joint's forbidden directions (room unit vectors).
  const std::vector<Vec3>& forbidden(JointName j) const {
    return joints_[static_cast<std::size_t>(index(j))].location.forbidden;
  }
  /// True when a joint has forbidden directions.
  bool has_forbidden(JointName j) const {
    return !joints_[static_cast<std::size_t>(index(j))].location.forbidden.empty();
  }
  /// Sets the stance (whole_body rotation); the body's frames are not changed.
  void set_stance(const Mat3& stance) { stance_ = stance; }

 private:
  // What standard(overrides) returns, built from the tables (standard_figure.cpp; standard()
  // keeps the default figure's once built: it is the same every time).
  static BodyDataBase built(const BodyOverrides& overrides);

  BodyDataBase() = default;
  void refresh_relation(SegmentName s);
  /// position() when the location is not valid.
  Vec3 locate(JointName j) const;
  /// The centre of gravity, computed afresh.
  Vec3 weighted_centroids() const;
  void invalidate_all() const;
  /// Forgets what is kept for the pose (placed_points(), the centre of gravity's location):
  /// called by every change of the pose (frames, root position, twists, rooting).
  void pose_changed() const;
  /// The fixed points of body segment i that are placed every pose (its sphere origins, its
  /// enclosure's origin, its centroid), twisted as point_on twists them; kept while the
  /// segment's twist is the same.
  std::span<const Vec3> twisted_points(std::size_t i) const;
  /// Room positions of twisted_points(i) but the centroid (sphere centres, then the enclosure
  /// centre), as point_on gives them, computed once per pose.
  std::span<const Vec3> placed_points(std::size_t i) const;
  /// Every two-segment plan becomes unknown (to be decided again by its next MOVE).
  void forget_plans();

  double height_ = kDefaultHeight;
  double total_mass_ = 0;
  std::array<Segment, kBodySegmentCount> segments_{};
  mutable std::array<Joint, kJointCount> joints_{};
  /// Where body segment i's points start in twisted_ and placed_ (surface size + 2 each).
  std::array<std::uint32_t, kBodySegmentCount + 1> points_at_{};
  /// twisted_points(), valid where twisted_valid_ has bit i and the twist is twisted_for_[i].
  mutable std::vector<Vec3> twisted_;
  mutable std::array<double, kBodySegmentCount> twisted_for_{};
  mutable std::uint32_t twisted_valid_ = 0;
  /// placed_points(), valid where placed_valid_ has bit i.
  mutable std::vector<Vec3> placed_;
  mutable std::uint32_t placed_valid_ = 0;
  mutable std::array<std::uint32_t, kBodySegmentCount> placed_generation_{};
  mutable CollisionMemo collision_memo_;
  Rooting rooting_;
  Pose pose_{};
  Mat3 stance_{1.0};
  std::array<TwoSegmentPlan, kBodyJointCount> plans_{};
  std::array<OneSegmentPlan, kBodyJointCount> one_plans_{};
};

/// The cross that counts as untwisted when a segment whose rest relation is `rest_relation`
/// points along the unit `t` (reference cross): the rest cross swung minimally from rest to t.
Mat3 untwisted_at(const Mat3& rest_relation, const Vec3& t);
/// Twist of a segment's relation: the rotation about the segment's own Z that remains of
/// `relation` (its cross in the reference cross) after the minimal swing from the rest cross,
/// the swing measured from `twist_reference` (unit, reference cross).
double twist_of(const Mat3& rest_relation, const Mat3& relation, const Vec3& twist_reference);
/// twist_of with the untwisted cross at `twist_reference` already computed.
double twist_from_base(const Mat3& base, const Mat3& relation, const Vec3& twist_reference);
/// The same from the relation's X and Z columns only.
double twist_from_base(const Mat3& base, const Vec3& relation_x, const Vec3& relation_z,
                       const Vec3& twist_reference);
/// frame_for's parts: the segment's twist base turned about its Z by `tau`, and the frame with
/// unit direction `v` (reference cross) from such a turned base.
Mat3 twisted_base(const Segment& seg, double tau);
inline Mat3 frame_from_twisted(const Segment& seg, const Mat3& reference_frame, const Vec3& v,
                               const Mat3& twisted) {
  return reference_frame * minimal_rotation(seg.twist_reference, v, seg.twist_base[1]) * twisted;
}
/// The relation with unit direction `v` and twist `tau` (the inverse of twist_of).
Mat3 relation_for(const Mat3& rest_relation, const Vec3& v, double tau,
                  const Vec3& twist_reference);

}  // namespace labansim::body
