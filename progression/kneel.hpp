#pragma once
// Kneeling (§6.2 "unless a new supporting joint is indicated"; docs/progression.md, "Kneeling"):
// a progression instruction whose agent is a knee, a direction sign `place low place`, brings
// that knee to the floor as a support; the next instruction of that leg's ankle rises back onto
// the foot. Plain data and free functions; the movement is Kneels' (kneels.hpp).
#include <optional>
#include <vector>

#include "actors/body_port.hpp"
#include "messages/stream.hpp"
#include "progression/support_geometry.hpp"

namespace labansim::progression {

using messages::Rational;

/// One kneel: `knee` comes to the floor over [start, end); the leg's foot is free from start.
/// The rise (the first instruction of `ankle` starting at or after `end`) brings the foot back
/// to its spot over [rise_start, rise_end).
struct KneelSign {
  body::JointName knee = body::JointName::left_knee;
  body::JointName ankle = body::JointName::left_ankle;
  Rational start{0}, end{0};
  std::optional<Rational> rise_start, rise_end;
};

/// Whether a joint is a knee (a kneeling agent of the progression stream).
bool is_knee(body::JointName j);
/// The ankle of a knee's leg.
body::JointName ankle_of_knee(body::JointName knee);

/// The kneels of the stream in start order, each with its rise (if any).
std::vector<KneelSign> kneel_signs(const messages::ProgressionStream& stream);

/// The stream without its knee instructions and the rises of `kneels`: what the progression
/// registers plan (§6) as steps and jumps of the ankles.
messages::ProgressionStream without_kneels(const messages::ProgressionStream& stream,
                                           const std::vector<KneelSign>& kneels);

/// The turn of a kneeling leg's lower leg (shank and foot as they are, through the port) about
/// the knee's lateral axis `left` at which its lowest knee-sphere point and its lowest foot
/// point meet the floor together (`psi`, radians, scanned by 0.01 from 0 to 3 and bisected;
/// a quarter turn when none is found), and the knee sphere's height from the knee `knee0` then
/// (`knee_z`, metres; 0 without a knee sphere).
struct LowerLegTurn {
  double psi = 0;
  double knee_z = 0;
};
LowerLegTurn lower_leg_turn(actors::BodyPort& port, const Leg& leg, const Vec3& left,
                            const Vec3& knee0);

}  // namespace labansim::progression
