#pragma once
// §6.1 the feet on the floor: each support joint's foot as the progression processor keeps it
// (where it is planted, its heel's lift, whether it crossed) and the placement of the planted
// legs each cycle: a rear foot rolls onto its toes (§2.4 toe-off), a crossed leg turns its
// knee and lowers its heel smoothly, a foot crossed behind pivots on its ball
// (docs/progression.md, "Support movements", "Cross steps").
#include <cstddef>
#include <map>
#include <optional>

#include "actors/body_port.hpp"
#include "progression/context.hpp"
#include "progression/support_geometry.hpp"

namespace labansim::progression {

/// A support joint's foot.
struct Foot {
  Leg leg;
  bool planted = true;
  Vec3 spot{0.0};        ///< the ankle's position while planted
  Mat3 frame{1.0};       ///< the foot's frame while planted
  Mat3 flat_local{1.0};  ///< the flat foot's frame in the stance
  double lateral = 0;    ///< its offset from the centre of gravity along the stance's left
  Vec3 toe{0.0};         ///< the toe sphere's centre from the ankle, in the flat foot's frame
  double rise = 0;       ///< the heel's lift by the level of its support sign (radians)
  double rise_from = 0;  ///< that lift when its latest support sign began
  std::optional<std::size_t> level_sign;  ///< its latest support sign begun (plan index)
  bool crossed = false;       ///< planted by a cross step, across the other foot (side_steps)
  bool pivot_failed = false;  ///< pivot_on_ball found no turn: not searched again until it lifts
};

/// The ankle of `f` with its heel lifted `rise` radians about the toe sphere's centre (as at
/// toe-off: the toe sphere's floor point stays), and the foot's frame so lifted.
Vec3 raised_ankle(const Foot& f, double rise);
Mat3 raised_frame(const Foot& f, double rise);

/// Places a supporting leg (place_leg) with its knee over the toes or, when the foot cannot then
/// be turned to its frame and the leg is `crossed` (it leans across its foot onto the foot's
/// twist limit), with the knee turned the least about the line from hip to ankle that lets it,
/// in steps of 0.05 rad up to 0.8 (chosen; docs/progression.md, "Cross steps").
/// At a crossing foot's landing on the ball of the foot (`raised`), before that, the foot turned
/// the least about the line from its ankle to its toe sphere's centre, which leaves the toe sphere
/// where it is: the crossed leg's foot stopped by its twist limit turned about its own long axis
/// (chosen, in steps of 0.05 rad up to 0.4). True when the leg was placed.
bool place_planted(actors::BodyPort& port, const Leg& leg, const Vec3& spot, const Mat3& frame,
                   bool crossed, bool raised = false);

/// The feet of the two ankles. Others change them through feet(): a landing plants a foot, a
/// lift-off frees it, a turn moves its spot and frame, a level lifts its heel.
class Stance {
 public:
  explicit Stance(const ProgressionContext& context);

  /// Takes each ankle's foot as it stands: spot, frame, lateral offset, toe sphere.
  void measure(actors::BodyPort& port);
  std::map<body::JointName, Foot>& feet() { return feet_; }
  const std::map<body::JointName, Foot>& feet() const { return feet_; }

  /// The foot of `ankle` leaves the floor: not planted, not crossed, its heel's lift by its
  /// sign gone (a swing starts from the foot's pose as it is).
  void lift(body::JointName ankle);
  /// Places every planted leg on its foot (a foot crossed behind on its ball pivots on it); a
  /// foot in the air forgets its heel lift and its failed pivot.
  void place_planted_feet(actors::BodyPort& port);
  /// Places one planted leg on its foot, rolling a rear foot onto its toes when the hip is
  /// beyond rear_reach or the ankle cannot bend so far (the least lift that works, scanned by
  /// 0.05 rad and bisected; the one leaving least undone when none works). A crossed foot's
  /// heel lowers by at most kLowering a second from its last cycle's lift. False when the leg
  /// could not be placed.
  bool place_planted_foot(actors::BodyPort& port, const Foot& f);
  /// A foot crossed behind, on its ball, that its leg cannot reach at its frame pivots on the
  /// ball of the foot: the least turn about the vertical through its toe sphere's centre that
  /// lets the leg be placed (0.05 rad steps up to 0.8), kept; when none works the foot stays and
  /// pivot_failed is set.
  void pivot_on_ball(actors::BodyPort& port, Foot& f);
  /// Whether `spot` is behind every other planted foot along `forward` (and there is one).
  bool behind_the_others(body::JointName ankle, const Vec3& spot, const Vec3& forward) const;
  /// Whether the foot of `joint` stands at the other foot's side: its offset from every other
  /// planted foot along the stance's left is against its own lateral offset (after a cross step).
  bool on_other_side(body::JointName joint, const Mat3& stance) const;

 private:
  // The heel lift (radians about the toe sphere) that a crossed foot's placement took in the
  // cycle `cycle` and in the one before: the next lift continues from it.
  struct HeelLift {
    Rational cycle{-1}, before_cycle{-1};
    double now = -1, before = -1;
    bool failed = false, failed_before = false;  // no lift placed the leg
  };
  // The ankle's heel lift, its last cycle's moved to `before` when the cycle is new.
  HeelLift& heel_lift_of(body::JointName ankle);
  // The heel lifts place_planted_foot tries for `f` above its rise, in order.
  std::vector<double> lifts_to_try(const Foot& f, const HeelLift* memory) const;

  const ProgressionContext& context_;
  std::map<body::JointName, Foot> feet_;
  std::map<body::JointName, HeelLift> heel_lifts_;
};

}  // namespace labansim::progression
