// §6 jumps that travel: "if no other support joint has a direction sign during this gap, then
// the result is jump"; the direction of the support signs that land it is the jump's direction
// (Labanotation: a forward support after a gap is a jump forward). The centre of gravity flies
// a ballistic path: its horizontal displacement grows linearly in time, its height as
// z0 + g τ (T − τ) / 2 (docs/progression.md, "Travelling jumps").
#include <algorithm>

#include "progression/progression_processor.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

Vec3 ProgressionProcessor::jump_travel(const Rational& land, actors::BodyPort& port) const {
  // The mean displacement of the signs that land the jump (each the step length in its
  // direction, read in the stance, changed by bend/stretch like a step); none: on the spot.
  Vec3 sum(0.0);
  int n = 0;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    if (context_.plan.signs[k].start != land || !context_.sign_at(k) ||
        !stance_.feet().count(context_.plan.signs[k].joint))
      continue;
    sum += context_.displacement_of(*context_.sign_at(k), port);
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : sum;
}

void ProgressionProcessor::plan_landing(actors::BodyPort& port) {
  // A jump landing at high level comes down on the balls of the feet (Labanotation: the
  // landing's level is its support sign's): each foot whose landing sign is high lands with its
  // heel lifted by high_rise about the toe sphere (support_levels.cpp), so that the toe sphere
  // touches first and stays; in the air the feet point toward that pose and the hips come down
  // higher by the ankles' rise (chosen: the legs keep their take-off shape, the feet only turn
  // about the toe spheres as they will stand).
  Flight& fl = *flight_;
  fl.z1 = fl.z0;
  fl.hip0 = port.position(body::JointName::center_hip);
  double up = 0;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    const SignInterval& sg = context_.plan.signs[k];
    if (sg.start != fl.land || !context_.sign_at(k) || !stance_.feet().count(sg.joint)) continue;
    if (support_level(*context_.sign_at(k)) != messages::Level::high) continue;
    const Foot& f = stance_.feet().at(sg.joint);
    Foot landing = f;
    landing.spot = f.spot + fl.travel;
    Flight::Landing l;
    l.p0 = port.position(sg.joint);
    l.f0 = port.cross(f.leg.foot);
    l.rise = context_.options.high_rise;
    l.p1 = raised_ankle(landing, l.rise);
    l.f1 = raised_frame(landing, l.rise);
    // From the ankle's height at the take-off (raised too: support_levels.cpp, take_off_rise).
    up = std::max(up, l.p1.z - l.p0.z);
    fl.feet[sg.joint] = l;
  }
  fl.z1 = fl.z0 + up;
}

void ProgressionProcessor::fly_feet(double done, actors::BodyPort& port) {
  // The feet of a high landing: carried with the body (the legs keep their pose) and drawn to
  // their raised landing pose (smoothstep over the flight), the foot turning likewise.
  if (!flight_ || flight_->feet.empty()) return;
  const Flight& fl = *flight_;
  const double s = done * done * (3 - 2 * done);
  const Vec3 carried = port.position(body::JointName::center_hip) - fl.hip0;
  const Vec3 total = fl.travel + Vec3(0, 0, fl.z1 - fl.z0);
  for (const auto& [ankle, l] : fl.feet) {
    const Vec3 target = l.p0 + carried + s * (l.p1 - (l.p0 + total));
    const Mat3 frame = body::partial_rotation(l.f1 * glm::transpose(l.f0), s) * l.f0;
    place_leg(port, stance_.feet().at(ankle).leg, target, frame);
  }
}

}  // namespace labansim::progression
