#pragma once
// §6 "the progression processor must determine a movement in advance of its actual starting
// time": each step's swing planned when the last support sign beginning before its lift-off
// begins, its landing placed (half a step ahead of where the pelvis will be, on a shape path,
// across for a cross step, raised at high level), and, when the joint processors can do it,
// dispatched to the swinging leg's ankle and end-of-foot processors as direction instructions
// (docs/progression.md, "Dispatching"). The swings they cannot foresee are left to Steps.
#include <cstddef>
#include <map>
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/network.hpp"
#include "progression/context.hpp"
#include "progression/path_following.hpp"
#include "progression/registers.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_sign.hpp"

namespace labansim::progression {

/// The plan's swings (by index into the plan's swings): planned in advance, and begun.
class SwingDispatch {
 public:
  /// Steers the pelvis through `support` when a dispatched swing ends with the active sign.
  SwingDispatch(const ProgressionContext& context, Stance& stance, SupportSign& support,
                const PathFollowing& paths);

  /// Plans every step's swing (not a jump's) whose issue time (plan_queries.hpp) has come by t
  /// and that is not planned yet; a swing the joint processors can take goes to `out` (the
  /// ankle's path, the foot levelled and held) and into `interpreted` with the sign it
  /// interprets.
  void dispatch_due(const Rational& t, actors::BodyPort& port, std::vector<messages::Dispatch>& out,
                    std::vector<InterpretedInstruction>& interpreted);
  /// The swings of the plan that lift by t and have not begun, in plan order, marked begun.
  std::vector<std::size_t> begin_due(const Rational& t);
  /// The planned swing of plan index i; null when it was not planned.
  const SwingState* planned(std::size_t i) const;
  /// The landings of the planned swings not begun yet turned by q about the vertical through
  /// `centre` (a turn the step takes).
  void turn_landings(const Vec3& centre, const Mat3& q);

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
  void dispatch(std::size_t i, actors::BodyPort& port, std::vector<messages::Dispatch>& out,
                std::vector<InterpretedInstruction>& interpreted);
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
  // A freed foot (§2.4's left foot at the end): lifted free beside the supporting foot.
  void free_swing(const Swing& s, const Foot& f, const Mat3& stance, SwingState& sw) const;
  // The ankle's and the foot's direction instructions for the swing, sent.
  void send(const Swing& s, const Foot& f, const SwingState& sw, const Mat3& stance,
            const Vec3& hip_end, std::size_t source, actors::BodyPort& port,
            std::vector<messages::Dispatch>& out,
            std::vector<InterpretedInstruction>& interpreted) const;
  // The least heel lift (radians) that lets a leg whose hip is at `hip` reach the foot `f`.
  double reaching_rise(const Foot& f, const Vec3& hip) const;
  // A cross step's foot lands at least a foot's length ahead of (behind) the other ankle.
  void keep_clear(body::JointName joint, const Vec3& delta, SwingState& sw) const;

  const ProgressionContext& context_;
  Stance& stance_;
  SupportSign& support_;
  const PathFollowing& paths_;
  std::map<std::size_t, SwingState> planned_;
  std::vector<bool> begun_;  // parallel to the plan's swings
};

}  // namespace labansim::progression
