#pragma once
// §6.1 "A shape description of the position kind must describe the relative positions of support
// joints. This position is assumed by a process similar to that presented in Section 4.2.1": a
// whole-body shape of the position kind in the progression stream names the places of the left
// and the right ankle (its first and second point) in the whole body's cross of axes, in metres
// (X forward, Y left; both on the floor). Only their difference is read: one foot moves, the
// other stays (docs/progression.md, "Shapes of the position kind"). Plain data and free
// functions; the processor's side is PositionShapes (position_shapes.hpp).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "actors/body_port.hpp"
#include "body/geometry.hpp"
#include "body/skeleton.hpp"
#include "messages/instructions.hpp"
#include "messages/stream.hpp"
#include "progression/context.hpp"
#include "progression/registers.hpp"
#include "progression/stance.hpp"

namespace labansim::progression {

using body::Mat3;
using body::Vec3;
using messages::Rational;

/// The right ankle's place from the left ankle's, in the whole body's cross (x forward, y left,
/// z = 0). None unless the path has two or four points, the first two with equal z (the
/// validator's rule).
std::optional<Vec3> right_from_left(const messages::ShapeDescription& shape);

/// Each foot's turn from parallel (radians, counterclockwise seen from above: left, right), read
/// from the path's third and fourth points, the left and the right foot's directions in the
/// whole body's cross (chosen: a turned-out first position is ((0, 0.07, 0), (0, -0.07, 0),
/// (1, 1, 0), (1, -1, 0))). A two-point path keeps the feet parallel: (0, 0). None unless the
/// directions are horizontal (z = 0) and not zero, each turn within kMaxFootTurn.
struct FootTurns {
  double left = 0, right = 0;
};
std::optional<FootTurns> foot_turns(const messages::ShapeDescription& shape);
/// Chosen: a foot turns from parallel by at most this (radians; Hutchinson's turn-out is 45°
/// a foot at most in practice, a dancer's full turn-out 90°).
constexpr double kMaxFootTurn = 1.5707963267948966;

/// The times of the three phases of assuming a position over [start, start + duration)
/// (chosen): the weight goes over the foot that stays (the first quarter), the other foot is
/// lifted, carried and set down (the middle half), the centre of gravity goes to the middle of
/// the feet (the last quarter). Exact rationals.
struct PositionPhases {
  Rational start{0};  ///< the shape begins: the weight starts to go over the staying foot
  Rational lift{0};   ///< the moving foot leaves the floor (start + duration / 4)
  Rational land{0};   ///< it lands on its place (start + 3 duration / 4)
  Rational end{0};    ///< the centre of gravity is between the feet (start + duration)
};
PositionPhases phases_of(const Rational& start, const Rational& duration);

/// The progression processor's state for one whole-body shape of the position kind.
struct PositionShape {
  PositionPhases times;
  std::size_t index = 0;         ///< its place in the processor's whole-body instructions
  std::optional<Vec3> relative;  ///< right_from_left of the shape
  bool refused = false;          ///< not assumed (reported once: position_shapes.hpp)
  bool begun = false;
  body::JointName moving = body::JointName::right_ankle;  ///< the foot that is put in its place
  body::JointName staying = body::JointName::left_ankle;  ///< the foot that keeps its spot
  Vec3 target{0.0};             ///< where the moving ankle is to stand (room)
  Mat3 frame{1.0};              ///< the moving foot's frame there (flat, turned as the shape says)
  Vec3 heel{0.0};               ///< the staying foot's heel floor point: it pivots about it
  double stay_turn = 0;         ///< the staying foot's turn about the heel (radians, over phase 0)
  Vec3 stay_spot{0.0};          ///< the staying ankle's spot when the shape begins
  Mat3 stay_frame{1.0};         ///< the staying foot's frame when the shape begins
  Vec3 stay_end{0.0};           ///< the staying ankle's spot after its pivot
  int phase = -1;               ///< the phase begun last (0 shift, 1 step, 2 centre)
  Vec3 c_from{0.0}, c_to{0.0};  ///< the centre of gravity's floor point over the phase
  double z_from = 0, z_to = 0;  ///< the centre hip's height over the phase
  double z_floor = 0;           ///< the lowest it may sink while the foot is lifted
  double z_flat = -1e300;       ///< the lowest it may sink with the staying foot flat (found)
  bool reported = false;        ///< a landing short of the place reported
  std::string refusal;          ///< why it is not assumed, found when it begins (reported once)
};

/// The time until which the feet stand by the whole body's position shapes: the latest end of
/// those that end by the first direction sign of an ankle (0 when none). The plan of steps
/// starts there (chosen): the time before a joint's first sign is otherwise a gap, a step or a
/// jump from the start (registers.hpp), which would lift a foot during the shapes.
Rational standing_until(const messages::ProgressionStream& stream);

/// Where the centre of gravity is along a phase: a smoothstep of the phase's elapsed fraction.
double phase_weight(const Rational& from, const Rational& to, const Rational& t);

/// Where the centre of gravity stands over a foot (chosen): the point of the line from its
/// ankle's floor point to its contact centre (the mean of its spheres' floor points) nearest to
/// `c`, within that segment: the back half of the foot, where a standing figure's weight is.
Vec3 standing_point(actors::BodyPort& port, body::SegmentName foot, const Vec3& ankle,
                    const Vec3& c);

/// The floor point of a foot's heel sphere (the one farthest back along the foot, from the ankle
/// toward the toe sphere's centre `toe`) standing with its ankle at `spot` and its frame `frame`.
Vec3 heel_point(actors::BodyPort& port, body::SegmentName foot, const Vec3& toe, const Vec3& spot,
                const Mat3& frame);

/// The least gap between two feet's footprints (chosen: each sphere of a foot as the disc of its
/// radius about its floor point), standing at the given spots and frames (metres; negative: they
/// overlap). A sphere's distance in space is never less than its floor points', so feet whose
/// footprints are apart do not collide.
double footprint_gap(actors::BodyPort& port, body::SegmentName a, const Vec3& spot_a,
                     const Mat3& frame_a, body::SegmentName b, const Vec3& spot_b,
                     const Mat3& frame_b);

/// Why the position shape `ps` (its times and relative places read) cannot be assumed, as read
/// when it begins; empty when it can. Refused: places the validator refuses, a plan that lifts a
/// foot during it (a step or jump planned between support signs), crossed places (chosen: the
/// right ankle's place on or left of the left ankle's; the swing around the other foot is not
/// searched), a hip twist beginning before its end (chosen: the places are read in the whole
/// body's cross), `supports` other than the two ankles. The last reason found is given.
std::string refusal_of(const PositionShape& ps, const messages::ShapeDescription& shape,
                       const Plan& plan, const std::vector<HipTwist>& hip_twists,
                       std::size_t supports);

/// The foot that moves to assume a position (chosen): a lifted one (§2.4's freed foot); with
/// both on the floor, the one that bears less weight (farther from the centre of gravity; within
/// 1 cm of the same distance, the right one).
body::JointName moving_foot(const Foot& left, const Foot& right, actors::BodyPort& port);

/// The places of the position shape `ps` as it begins (ps.moving, ps.staying and ps.relative
/// set), read in `stance` (X forward, Y left) from the feet as they stand: the staying foot
/// pivots on its heel to its turn (stay_spot, stay_frame, stay_turn, heel, stay_end; chosen: the
/// heel sphere's floor point stays, the toes swivel), the moving ankle's place is the relative
/// place from the staying ankle's spot after its pivot, at its own flat height, its frame turned
/// as the shape says (target, frame).
void place_position(PositionShape& ps, const messages::ShapeDescription& shape, const Mat3& stance,
                    const Foot& staying, const Foot& moving, actors::BodyPort& port);

}  // namespace labansim::progression
