#pragma once
// §6.1 changes of the whole body's orientation: "Revolutions to the whole body change its
// orientation"; "A facing sign for the whole body causes a whole body rotation"; the feet
// swivel about their contact centres "unless a simultaneous step is called for" (then the step
// takes the turn, about the supporting foot, or adds it to a shape path's facing), and a turn
// during a flight is done in the air; "Revolutions of the support joints ... may induce a
// change in the orientation of the whole body": a pivot about that foot's contact centre
// (docs/progression.md, "Turns", "Turns during a step", "Turns in the air").
#include <cstddef>
#include <optional>

#include "actors/body_port.hpp"
#include "messages/program.hpp"
#include "progression/context.hpp"
#include "progression/jumps.hpp"
#include "progression/pass_on.hpp"
#include "progression/path_following.hpp"
#include "progression/stance.hpp"
#include "progression/steps.hpp"
#include "progression/support_sign.hpp"
#include "progression/swing_dispatch.hpp"

namespace labansim::progression {

/// The whole turn (radians about +Z, counterclockwise) of a whole-body revolution (its amount;
/// `absolute`: the turn that takes the stance to the room's front) or facing sign (the turn
/// about the vertical that brings the area's outward direction over the sign's direction, read
/// in the stance with `convention`; chosen, a placement modifier is not read), as the body is
/// now; 0 for any other instruction or a vertical direction.
double turn_angle_of(const messages::Instruction& i, actors::BodyPort& port,
                     messages::CoordinateConvention convention);

/// The turn and the pivot in progress. Writes the feet, the landings of the swings the
/// processor moves, the active sign's path and a shape path's added turn.
class Turns {
 public:
  Turns(const ProgressionContext& context, Stance& stance, Steps& steps, SwingDispatch& dispatch,
        SupportSign& support, PathFollowing& paths, Jumps& jumps, const PassOn& pass_on);

  /// The cycle [t, t + interval) of the first whole-body revolution or facing sign active at t
  /// (its whole turn fixed when it begins): in the air when it overlaps a flight, taken by the
  /// step when it overlaps a step, else the feet swivel.
  void turn(const Rational& t, const Rational& interval, actors::BodyPort& port);
  /// The cycle of the first revolution of a planted support joint active at t: the whole body
  /// turns about the vertical through that foot's contact centre when the sign began (another
  /// foot on the floor slides round with it; while a foot swings, as a turn a step takes).
  void pivot(const Rational& t, const Rational& interval, actors::BodyPort& port);
  /// Under a shape path, once the body has moved this cycle: the supporting foot pivots by the
  /// turns the step took this cycle (turn_on_path) about the centre of its spheres on the floor.
  void pivot_under_path(const Rational& t, actors::BodyPort& port);

 private:
  // The feet swivel by `delta` about their contact centres (a foot its processor turns keeps
  // its spot), the body sinking as far as the legs need to reach them flat.
  void swivel(const Rational& t, double delta, actors::BodyPort& port);
  // The body turns rigidly by `delta` about the vertical through the supporting foot's contact
  // centre, with the active path and the landings.
  void turn_on_support(const Rational& t, double delta, actors::BodyPort& port);
  // A turn taken by a step under a shape path: added to the path's facing (chosen).
  void turn_on_path(double delta);
  // The landings of the swings the processor moves (begun, and planned not yet begun).
  void turn_landings(const Vec3& centre, const Mat3& q);

  const ProgressionContext& context_;
  Stance& stance_;
  Steps& steps_;
  SwingDispatch& dispatch_;
  SupportSign& support_;
  PathFollowing& paths_;
  Jumps& jumps_;
  const PassOn& pass_on_;
  std::optional<std::size_t> turning_;   // index into the whole body's instructions
  std::optional<std::size_t> pivoting_;  // index into the pivots
  // The whole turn of the latest turn or pivot begun (one register for both: a pivot that
  // begins during a turn sets it for the turn's remaining cycles too).
  double turn_angle_ = 0;
  Vec3 pivot_centre_{0.0};  // the pivot's contact centre when it began
  double path_pivot_ = 0;   // the part of a turn under a path the supporting foot has to pivot
};

}  // namespace labansim::progression
