#pragma once
// §6.1 the feet in the air: each step's swing from its lift-off to its landing, and each
// cycle's placement of the feet. A swing dispatched to the leg's processors is theirs
// (swing_dispatch.hpp); the others (under a shape path that turns the stance, side and cross
// steps, a landing on the ball of the foot, a swing during a turn: the cases the dispatched
// instruction cannot foresee) this processor moves, the foot along its path with its clearance
// (docs/progression.md, "Support movements", "Dispatching").
#include <map>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/jumps.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

/// A foot in the air on its way from p0 to p1.
struct SwingState {
  Rational lift{0}, end{0};
  Vec3 p0{0.0}, p1{0.0};
  Mat3 f0{1.0}, f1{1.0};
  bool lands = true;
  double rise = 0;         ///< the heel's lift it lands with: a landing at high level (radians)
  bool dispatched = true;  ///< to the leg's processors; else moved by this processor
  bool side = false;       ///< its landing sign steps to the side (side_steps.hpp)
  bool cross = false;      ///< a cross step: forward (backward) first, across later
  bool uncross = false;    ///< from the other foot's side back to its own: across first
  Vec3 forward{1, 0, 0};   ///< the stance's forward when it was planned (horizontal)
  double yaw = 0;          ///< the turn a revolution of the swinging foot has given it so far
};

/// The ankle's way from its lift-off to `p1` at `u` of the swing (0 to 1), without the
/// clearance: a smoothstep; a cross step goes forward (backward) first and across later, so
/// that the foot passes the supporting leg in front of (behind) it (chosen: the sagittal part
/// over the first 60% of the swing, the lateral over the last 60%); uncrossing, across first.
Vec3 swing_path(const SwingState& sw, const Vec3& p1, double u);

/// The swings in the air, by ankle. Writes the feet at a landing and while it moves a swing.
class Steps {
 public:
  Steps(const ProgressionContext& context, Stance& stance, const Jumps& jumps);

  std::map<body::JointName, SwingState>& swinging() { return swinging_; }
  const std::map<body::JointName, SwingState>& swinging() const { return swinging_; }
  /// Whether the foot of `ankle` is in a swing.
  bool swings(body::JointName ankle) const { return swinging_.count(ankle) > 0; }

  /// The swing `sw` planned for `ankle` begins: one this processor moves starts from the foot's
  /// pose as it is.
  void begin(body::JointName ankle, SwingState sw, actors::BodyPort& port);
  /// The swings ended by t leave the air; those that land plant their foot at p1, turned by
  /// their yaw, with their rise and crossing; a dispatched one whose foot came down flat (every
  /// sphere on the floor) where its foot is. True when one landed.
  bool land_due(const Rational& t, actors::BodyPort& port);
  /// §6.1 each cycle: the planted legs placed (Stance::place_planted_feet) and every swing this
  /// processor moves put where it is at t; nothing while the body is in the air (Jumps).
  void place_feet(const Rational& t, actors::BodyPort& port);
  /// The landings of the swings in the air turned by q about the vertical through `centre`.
  void turn_landings(const Vec3& centre, const Mat3& q);
  /// The turn the revolutions of `ankle`'s foot during its swing have reached at t (radians,
  /// counterclockwise; ProgressionContext::swing_turns).
  double swing_turn_at(body::JointName ankle, const Rational& t) const;

 private:
  // One cycle of a swing this processor moves: the ankle on its path with its clearance,
  // within the leg's reach, the foot turning to its landing frame; at u = 1 its landing.
  void move_swing(const Rational& t, body::JointName ankle, SwingState& sw, actors::BodyPort& port);
  // Puts the leg on the swing's ankle point `p` and foot frame `frame` at `u` of the swing; a
  // crossing foot lands as it will stand.
  void place_swinging_leg(double u, body::JointName ankle, const Foot& f, SwingState& sw,
                          const Vec3& p, const Mat3& frame, actors::BodyPort& port);

  const ProgressionContext& context_;
  Stance& stance_;
  const Jumps& jumps_;
  std::map<body::JointName, SwingState> swinging_;
};

}  // namespace labansim::progression
