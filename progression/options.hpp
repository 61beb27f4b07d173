#pragma once
// The progression processor's numbers where the paper gives none (docs/progression.md).
#include "messages/program.hpp"
#include "messages/rational.hpp"

namespace labansim::progression {

/// The processor's defaults where the paper gives no number (docs/progression.md).
struct ProgressionOptions {
  /// Seconds per time unit (ballistic flight and the balance horizon are in seconds).
  messages::Rational seconds_per_unit{1};
  /// §6.1 assumption 2: the preparation phase, a fraction of the previous direction sign.
  messages::Rational preparation{1, 2};
  /// Step length as a fraction of leg length (hip joint height); a slow walk (docs).
  double step_fraction = 0.45;
  /// A side step's displacement of the centre of gravity as a fraction of leg length (chosen;
  /// docs/progression.md, "Side steps").
  double side_fraction = 0.15;
  /// Distance hip to ankle of a supporting leg as a fraction of thigh + shank.
  double support_reach = 0.995;
  /// Largest distance hip to ankle of a rear foot before its heel lifts, same fraction.
  double rear_reach = 0.999;
  /// Swing foot clearance at mid-swing, fraction of leg length.
  double clearance = 0.05;
  /// §6.2: one support needs balance when no support sign is active and none begins within
  /// this many seconds.
  double balance_horizon = 0.5;
  double gravity = 9.81;
  /// A support sign at low level (bent legs): hip to ankle as a fraction of thigh + shank
  /// (chosen, limited by the ankle's 20° dorsiflexion; docs/progression.md).
  double low_reach = 0.94;
  /// A support sign at high level (on the balls of the feet): the heel's lift about the toe
  /// sphere, radians (chosen; docs/progression.md).
  double high_rise = 0.5;
  /// The score's convention, for the direction of a whole-body facing sign.
  messages::CoordinateConvention convention = messages::CoordinateConvention::cube;
};

}  // namespace labansim::progression
