#pragma once
// What the progression processor reads from its stream once, when it is made, and what it
// measures of the figure at its first message: the plan of its registers (§6), the direction
// signs of the supports, the whole body's instructions, the revolutions of the support joints
// and of the hips, and the instructions it passes on (§6.1). Its collaborators read it through
// a const reference; only the processor writes it (the figure, once, and its time).
#include <cstddef>
#include <vector>

#include "actors/body_port.hpp"
#include "progression/dispatch.hpp"
#include "progression/kneel.hpp"
#include "progression/options.hpp"
#include "progression/plan_queries.hpp"
#include "progression/registers.hpp"
#include "progression/support_geometry.hpp"

namespace labansim::progression {

/// The figure's measures, taken through the port at the processor's first message.
struct Figure {
  bool measured = false;
  double leg_length = 0;   ///< the left hip joint's height as the figure stands (metres)
  double reach = 0;        ///< thigh + shank (metres)
  double step_length = 0;  ///< a step of a sign with no bend or stretch: step_fraction × leg
  double toe_radius = 0;   ///< the radius of the foot's toe sphere (its farthest from the ankle)
};
/// Measures the figure standing as it is (the left leg's dimensions).
Figure measure_figure(actors::BodyPort& port, const ProgressionOptions& options);

/// §6.1 a revolution of a support joint whose foot supports at its start: the body pivots
/// about that foot (turns.hpp).
struct Pivot {
  const messages::RevolutionSign* sign = nullptr;
  Rational start{0};
  body::JointName joint = body::JointName::right_ankle;
};

/// §4.2.1 the twist of the hips between the supports: a revolution or a facing sign of the
/// agent center hip (hip_twist.hpp).
struct HipTwist {
  const messages::Instruction* sign = nullptr;  ///< a RevolutionSign or a FacingSign
  Rational start{0};
};

/// A revolution of a foot during its step's swing: the foot turns about the vertical through
/// its ankle by `amount` (radians, counterclockwise) over [start, end) (steps.hpp).
struct SwingTurn {
  body::JointName joint = body::JointName::left_ankle;
  Rational start{0}, end{0};
  double amount = 0;
};

/// The stream as the processor reads it. Every list is fixed when it is made; `figure` is
/// filled at the first message, `now` at every message.
struct ProgressionContext {
  /// Reads `stream` (which must outlive the context).
  ProgressionContext(const messages::ProgressionStream& stream, const ProgressionOptions& options);

  const messages::ProgressionStream& stream;
  ProgressionOptions options;
  /// The kneels of the stream (kneel.hpp), left out of the plan.
  std::vector<KneelSign> kneels;
  /// §6 the plan of the supports (the ankles): without the kneels, without the revolutions of a
  /// lifted foot, from the time the position shapes stand until (shape_positions.hpp).
  Plan plan;
  /// The direction sign of each support sign of the plan (parallel to plan.signs; null when
  /// none is found).
  std::vector<const messages::DirectionSign*> signs;
  /// The whole body's instructions, every substream, with their starts.
  std::vector<TimedInstruction> whole_body;
  std::vector<Pivot> pivots;
  std::vector<HipTwist> hip_twists;
  std::vector<SwingTurn> swing_turns;
  /// §6.1 the instructions passed on to the support joints' processors (dispatch.hpp): facing
  /// signs, the revolutions a whole-body revolution introduces (not for a turn a step or a
  /// flight takes), and the revolutions of a lifted foot, in that order.
  std::vector<PassedOn> passed_on;
  Figure figure;
  /// The processor's time: its last ProgressionStart or BeginCycle, the end of its last
  /// Progress (the cycle a heel lift is kept for, a dispatched swing's earliest start).
  Rational now{0};

  /// The direction sign of support sign k (null when none or beyond the plan).
  const messages::DirectionSign* sign_at(std::size_t k) const;
  /// A time of the score in seconds.
  double seconds(const Rational& r) const;
  /// §2.4 "moved forward from its present location by a fixed amount depending on the step
  /// length": the horizontal displacement of the centre of gravity for a support sign, read in
  /// the stance (the whole body's cross of axes, through the port); its sagittal part a step
  /// length, its side part a side step's, both changed by a bend or stretch (side_steps.hpp).
  Vec3 displacement_of(const messages::DirectionSign& d, actors::BodyPort& port) const;
};

}  // namespace labansim::progression
