#pragma once
// §4.1: interpretation of an instruction at its start: the registers of §4.1.1–§4.1.4 filled
// from the instruction, the processor's cross of axes and the body as it is now (through the
// BodyPort). Defaults where the paper leaves them to the processor are in InterpretOptions and
// docs/execution.md.
#include <optional>
#include <string>
#include <vector>

#include "actors/body_port.hpp"
#include "actors/cross_of_axes.hpp"
#include "actors/interpolation.hpp"
#include "actors/registers.hpp"
#include "messages/program.hpp"

namespace labansim::actors {

/// The processor's defaults (our choices; docs/execution.md).
struct InterpretOptions {
  messages::CoordinateConvention convention = messages::CoordinateConvention::cube;
  /// §4.2.2 gestural movements: "some reasonable default movement rate", metres per time unit.
  double movement_rate = 0.25;
  /// §4.2.2 "a maximum displacement": at most this fraction of the chain's straight length.
  double max_movement = 0.5;
  /// §4.2.1 90° <= Δ < 180°: the slight deviation's peak, as a fraction of the chain length
  /// (the least; more where the chain cannot fold as near as the chord passes, docs).
  double straight_path_deviation = 0.1;
  /// §2.2.1 deviation degrees greater / normal / lesser: peak as a fraction of the chain length.
  double deviation_greater = 0.2, deviation_normal = 0.1, deviation_lesser = 0.05;
  /// §4.1.1 inclusion degrees as maximum bend fractions.
  Rational inclusion_greater{1, 2}, inclusion_normal{1, 4}, inclusion_lesser{1, 8};
  /// §4.1.1 leading / following / successions: the small bend before its cancellation.
  Rational succession_bend{1, 4};
  /// §4.1.1 guidance: "during an initial fraction of the direction sign".
  Rational guidance_fraction{1, 2};
  /// §4.2.2 shapes: the points joined by straight lines (the paper's) or a cubic curve.
  ShapePaths shape_paths = ShapePaths::linear;
};

/// What interpretation produced.
struct Interpretation {
  /// The instruction's registers first; then any the processor generated (a guidance facing,
  /// §4.1.1). Empty for a null instruction or when refused.
  std::vector<Registers> registers;
  /// Parallel to `registers` where not empty: the delay after the instruction's start before
  /// that register begins (a generated guidance facing keeps its modifier's delay, §2.2.1
  /// `intermediate joints = (delay; ...)`). Empty: all begin with the instruction.
  std::vector<messages::Rational> delays;
  /// Set when the instruction cannot be executed (a fixed end that is not proximal to the
  /// processor's joint, a degenerate cross, a facing without a direction); nothing to run.
  std::optional<std::string> refused;
  /// What the processor chose where the instruction was silent or could not be followed to
  /// the letter, for the report.
  std::vector<std::string> notes;
};

/// §4.1: interprets `instruction` for the processor of `joint`. `cross` is the processor's
/// current cross of axes and is updated by a placement modifier (§2.4).
Interpretation interpret(const messages::Instruction& instruction, body::JointName joint,
                         ProcessorCross& cross, BodyPort& port,
                         const InterpretOptions& options = {});

/// §4.1.1 direction signs (interpret_direction.cpp).
Interpretation interpret_direction(const messages::DirectionSign& sign, body::JointName joint,
                                   ProcessorCross& cross, BodyPort& port,
                                   const InterpretOptions& options);

/// §4.1.3 the facing axis, in any one cross: perpendicular to `area` and `goal` such that
/// `area` turns toward `goal` through an acute angle (less than 180°); for opposed vectors the
/// perpendicular of `area` closest to `segment_z`, or when that is impossible (both parallel to
/// Z) the one closest to `segment_x`. nullopt when they already agree (the goal is achieved).
std::optional<body::Vec3> facing_axis(const body::Vec3& area, const body::Vec3& goal,
                                      const body::Vec3& segment_z = {0, 0, 1},
                                      const body::Vec3& segment_x = {1, 0, 0});

}  // namespace labansim::actors
