#pragma once
// §6 what the progression processor dispatches to the joint processors, as plain functions:
// the instructions of the progression stream "passed on to their respective processor input
// streams" (§6.1: facing signs of a support joint; the revolution signs that a whole-body
// revolution introduces to the support joints "unless these already exist"), and the direction
// sign that takes a joint to a given point of its processor's cross of axes (the swing of a
// step, dispatched to the ankle processor: docs/progression.md, "Dispatching").
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "body/geometry.hpp"
#include "messages/network.hpp"
#include "messages/program.hpp"
#include "messages/stream.hpp"

namespace labansim::progression {

/// §6.1 the instructions passed on as they are: every facing sign whose agent is one of
/// `supports`, to that joint's processor, at its absolute start; and for every revolution sign
/// of the whole body, the same revolution (proximal joint the support leg's hip, chosen) to
/// each support joint, unless the stream already has a revolution sign for that joint whose
/// time overlaps it. In start order, then support order.
struct PassedOn {
  /// The instruction of the stream, with its agent (a support joint, or the whole body).
  messages::Agent agent;
  messages::Instruction original;
  messages::Dispatch dispatch;
};
std::vector<PassedOn> passed_on(const messages::ProgressionStream& stream,
                                const std::vector<body::JointName>& supports);

/// A coordinate triple and its modifications that name the point `to` of a cross of axes (X
/// forward, Y left, Z up) for a chain from the fixed end with straight length `full` and
/// shortest reach `minimum` (actors::min_reach): the head (place; low; place), an angular
/// modifier toward (place; middle; forward) or backward, one toward (left or right; middle;
/// place), and a bend of the degree that shortens the chain to |to| (none for a one-segment
/// chain or when |to| is the full length). The fractions are rationals of denominator 10^9
/// (the point is met within a micrometre). `bend_surface` is the surface the bend covers.
messages::ModifiedCoordinateTriple direction_to(const body::Vec3& to, double full, double minimum,
                                                const messages::Surface& bend_surface);

/// What the joint processor makes of `direction_to`'s result: the unit direction and the
/// distance (actors::resolve_direction, actors::radial_distance), for checking.
body::Vec3 point_named(const messages::ModifiedCoordinateTriple& d, double full, double minimum,
                       messages::CoordinateConvention convention);

/// The cross a joint processor uses when an instruction has no placement modifier
/// (actors::default_cross): up against gravity, forward the stance's forward made horizontal.
body::Mat3 processor_cross(const body::Mat3& stance);

/// A position direction sign of `joint` from `proximal` lasting `duration` that ends at the
/// point `to` of its processor's cross (direction_to for the chain's straight length and
/// shortest reach, through the port; the bend covers the back of the chain).
messages::DirectionSign reaching_sign(const body::Vec3& to, body::JointName proximal,
                                      body::JointName joint, const messages::Rational& duration,
                                      actors::BodyPort& port);

}  // namespace labansim::progression
