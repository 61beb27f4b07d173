#pragma once
// §6 "the progression processor must determine a movement in advance of its actual starting
// time": where a step's swing lands, planned when it is dispatched (half a step ahead of where
// the pelvis will be at onset, on a shape path, across for a cross step, raised at high level,
// within the leg's reach), where the hip will be at its end, and whether the joint processors
// can take it or this processor moves it (docs/progression.md, "Dispatching").
#include <cstddef>
#include <optional>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/path_following.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_sign.hpp"

namespace labansim::progression {

/// A swing as planned.
struct PlannedSwing {
  SwingState swing;            ///< its path; `dispatched` false when this processor moves it
  Mat3 stance{1.0};            ///< the stance when it was planned
  Vec3 hip_end{0.0};           ///< where the swinging leg's hip will be when it ends
  std::size_t source = 0;      ///< the support sign (plan index) whose interpretation it is
  std::optional<Steer> steer;  ///< the pelvis's steering that makes hip_end exact, if any
};

/// Plans swings from the body as it is, through the port (reads only).
class SwingPlanner {
 public:
  SwingPlanner(const ProgressionContext& context, const Stance& stance, const SupportSign& support,
               const PathFollowing& paths);

  /// The swing `s` of the plan (a step's, not a jump's; its joint has a foot): a landing swing
  /// lands by its landing sign (displacement, level, path), a freed one (§2.4's left foot at
  /// the end) is lifted free beside the supporting foot. This processor moves it when the
  /// dispatched instructions cannot foresee it: under a shape path, a side or cross step, an
  /// uncrossing, a landing on the ball of the foot, a turn, a revolution of the foot or a pivot
  /// of the other foot during it. A dispatched landing comes down within the leg's reach from
  /// where the hip will be; when the active sign ends with it, the pelvis is steered there.
  PlannedSwing plan(const Swing& s, actors::BodyPort& port) const;

 private:
  // How the hip of the swinging leg moves until the swing ends, and whether the steering makes
  // it exact (the active sign ends with the swing).
  struct HipShift {
    Vec3 shift{0.0};
    bool exact = false;
  };
  // The landing sign of a swing: its displacement, its step under a path, its plan index.
  struct LandingSign {
    Vec3 delta{0.0};
    const PathStep* path = nullptr;
    std::optional<std::size_t> sign;
  };
  HipShift hip_shift(const Swing& s, const Vec3& cog, actors::BodyPort& port) const;
  LandingSign landing_sign(const Swing& s, actors::BodyPort& port, SwingState& sw) const;
  // Where a landing swing comes down: p1 and f1, straight or on the path; crossing or not.
  void aim(const Foot& f, const Mat3& stance, const Vec3& cog, const Vec3& onset,
           const LandingSign& l, actors::BodyPort& port, SwingState& sw) const;
  // Its rise, its kind (side, cross, uncross) and whether this processor moves it.
  void shape(const Swing& s, const Foot& f, const Mat3& stance, const LandingSign& l,
             const Vec3& hip_end, actors::BodyPort& port, SwingState& sw) const;
  // Whether a turn, a revolution of the foot or a pivot of the other foot during the swing
  // turns its landing (which a dispatched instruction cannot follow).
  bool turned_during(const Swing& s) const;
  // A landing beyond the leg's reach from where the hip will be comes down shorter.
  void within_reach(const Foot& f, const Vec3& hip_end, SwingState& sw) const;
  // A freed foot: lifted free beside the supporting foot.
  void free_swing(const Swing& s, const Foot& f, const Mat3& stance, SwingState& sw) const;
  // The least heel lift (radians) that lets a leg whose hip is at `hip` reach the foot `f`.
  double reaching_rise(const Foot& f, const Vec3& hip) const;
  // A cross step's foot lands at least a foot's length ahead of (behind) the other ankle.
  void keep_clear(body::JointName joint, const Vec3& delta, SwingState& sw) const;

  const ProgressionContext& context_;
  const Stance& stance_;
  const SupportSign& support_;
  const PathFollowing& paths_;
};

}  // namespace labansim::progression
