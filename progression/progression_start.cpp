// Before the first frame (§2.3 step 0, `ProgressionStart`): the progression processor measures
// the figure (leg length, step length, the feet) and puts it in its stance: soft knees, and
// §2.4's "in the midst of the walk" (a step that begins at the start has its foot already where
// it lands; docs/progression.md, "Stance at the start").
#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;

namespace {

constexpr JointName kAnkles[] = {JointName::left_ankle, JointName::right_ankle};

}  // namespace

void ProgressionProcessor::measure(actors::BodyPort& port) {
  if (context_.figure.measured) return;
  context_.figure = measure_figure(port, context_.options);
  stance_.measure(port);
}

messages::ProgressReport ProgressionProcessor::start(const messages::ProgressionStart& s,
                                                     actors::BodyPort& port) {
  measure(port);
  context_.now = s.time;
  messages::ProgressReport report;
  free_feet(port);
  soften_knees(port);
  paths_.lay(s.time, port);
  // The figure stands on every foot at the start.
  for (JointName a : kAnkles) {
    report.contacts.push_back(
        {messages::GeneratedContact::Action::make, a, messages::SupportPart::sole, s.time});
  }
  stand_in_the_midst(s.time, port, report.contacts);
  hold_feet(port);
  for (auto& c : due_contacts(s.time)) report.contacts.push_back(c);
  // Those that start with the first cycle.
  pass_on_.due(s.time, report.dispatches, registers_.interpreted);
  return report;
}

void ProgressionProcessor::soften_knees(actors::BodyPort& port) {
  // Chosen: the figure stands with soft knees: each knee flexed by a tenth of its range and
  // the body lowered until hip and ankle are a supporting leg's distance apart, so that the
  // two-segment MOVE of the legs (which keeps the knee nearest where it was) bends them
  // forward, in their hinge plane, and never from the straight leg's degenerate circle (the
  // knee must lie off the line from hip to ankle: the thigh first swings a little forward).
  const Vec3 left_axis = port.cross(body::SegmentName::whole_body)[1];
  for (auto& [a, f] : stance_.feet()) {
    const body::JointName knee =
        a == JointName::left_ankle ? JointName::left_knee : JointName::right_knee;
    port.rotate(knee, left_axis, -0.15, f.leg.hip);  // the thigh a little forward
    port.bend(knee, a, 0.1, std::nullopt);
  }
  const Foot& f = stance_.feet().begin()->second;
  const double drop = port.position(f.leg.hip).z - f.spot.z -
                      context_.options.support_reach * context_.figure.reach;
  const Vec3 cog = port.position(JointName::center_of_gravity);
  port.move(JointName::center_of_gravity, cog - Vec3(0, 0, std::max(0.0, drop)),
            JointName::center_of_gravity);
  for (auto& [a, g] : stance_.feet()) place_leg(port, g.leg, g.spot, g.frame);
}

void ProgressionProcessor::stand_in_the_midst(const Rational& time, actors::BodyPort& port,
                                              std::vector<messages::GeneratedContact>& contacts) {
  // §2.4: "the left heel strike actually occurs at the start of the segment; therefore, the
  // position at this time will appear to be in the midst of the walk": a step that begins at
  // the start has its foot already half a step ahead of the centre of gravity, the others
  // half a step behind.
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    const auto& sg = context_.plan.signs[k];
    if (sg.start != time || !context_.sign_at(k) || !stance_.feet().count(sg.joint)) continue;
    const PathStep* ps = paths_.step(k);  // under a shape path: the step's chord (§6.1)
    const Vec3 delta = ps ? ps->c1 - ps->c0 : context_.displacement_of(*context_.sign_at(k), port);
    if (glm::length(delta) < 1e-12) return;
    free_feet(port);
    const Mat3 stance = port.cross(body::SegmentName::whole_body);
    const Vec3 c = flat(port.position(JointName::center_of_gravity));
    for (auto& [a, f] : stance_.feet()) {
      // The stepping foot where it lands for this step, the other where it landed for the
      // same step one sign before (forward: half a step ahead and behind; side_steps.hpp).
      // (A cross step at the start: only the stepping foot crosses.)
      const bool cross = !ps && a == sg.joint && crosses(f, delta, stance);
      const Vec3 spot =
          c + landing_offset(f, delta, stance, cross) - (a == sg.joint ? 0.0 : 1.0) * delta;
      f.spot = Vec3(spot.x, spot.y, f.spot.z);
      f.crossed = cross;  // planted across: its knee may turn (Stance)
      // On the ball of the foot, as a cross step lands (swing_planner.hpp): its heel lowers
      // over the sign (support_levels.hpp).
      if (cross) f.rise = 0.5 * context_.options.high_rise;
    }
    // The supporting leg at its reach, its hip at the pendulum's height over the new spot.
    support_.stand_on(k, sg.joint, stance_.feet()[sg.joint].spot, time, c, port);
    contacts.push_back(
        {messages::GeneratedContact::Action::make, sg.joint, messages::SupportPart::heel, time});
    return;
  }
}

}  // namespace labansim::progression
