#include "progression/jumps.hpp"

#include <algorithm>

#include "progression/horizontal.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

using body::JointName;

Jumps::Jumps(const ProgressionContext& context, Stance& stance)
    : context_(context), stance_(stance) {}

void Jumps::take_off(const Swing& s, actors::BodyPort& port) {
  // §6: no support: the centre of gravity follows a ballistic path until the landing.
  if (!flight_ || flight_->lift != s.lift) {
    flight_ = Flight{s.lift, *s.land, flat(port.position(JointName::center_of_gravity)),
                     port.position(JointName::center_hip).z};
    flight_->travel = jump_travel(*s.land, port);
    plan_landing(port);
  }
}

void Jumps::land_due(const Rational& t) {
  if (!flight_ || flight_->land > t) return;
  for (const auto& s : context_.plan.swings) {
    if (s.kind != Between::jump || s.land != flight_->land) continue;
    stance_.feet()[s.joint].planted = true;
    stance_.feet()[s.joint].spot += flight_->travel;  // a travelling jump lands on the new spot
    if (const auto l = flight_->feet.find(s.joint); l != flight_->feet.end())
      stance_.feet()[s.joint].rise = l->second.rise;  // on the balls of the feet
  }
  flight_.reset();
}

Ballistic Jumps::ballistic(const Rational& t1) const {
  const double tau = std::max(0.0, context_.seconds(t1 - flight_->lift));
  const double span = context_.seconds(flight_->land - flight_->lift);
  const double done = span > 0 ? std::min(tau, span) / span : 1.0;
  const double z = flight_->z0 + (flight_->z1 - flight_->z0) * done +
                   0.5 * context_.options.gravity * std::min(tau, span) * std::max(0.0, span - tau);
  return {flight_->c + done * flight_->travel, z, done};
}

Vec3 Jumps::jump_travel(const Rational& land, actors::BodyPort& port) const {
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

void Jumps::plan_landing(actors::BodyPort& port) {
  // A jump landing at high level comes down on the balls of the feet (Labanotation: the
  // landing's level is its support sign's): each foot whose landing sign is high lands with its
  // heel lifted by high_rise about the toe sphere (support_levels.hpp), so that the toe sphere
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
    // From the ankle's height at the take-off (raised too: SupportLevels, take_off_rise).
    up = std::max(up, l.p1.z - l.p0.z);
    fl.feet[sg.joint] = l;
  }
  fl.z1 = fl.z0 + up;
}

void Jumps::fly_feet(double done, actors::BodyPort& port) {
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

void Jumps::turn_in_air(double delta, actors::BodyPort& port) {
  if (!flight_) return;
  Flight& fl = *flight_;
  port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
  const auto round = [&](const Vec3& v, const Vec3& c) {
    const Vec3 cc(c.x, c.y, v.z);
    return cc + q * (v - cc);
  };
  for (auto& [a, f] : stance_.feet()) {
    f.spot = round(f.spot, fl.c);
    f.frame = body::orthonormalized(q * f.frame);
  }
  fl.hip0 = round(fl.hip0, fl.c);
  for (auto& [a, l] : fl.feet) {
    l.p0 = round(l.p0, fl.c);
    l.f0 = body::orthonormalized(q * l.f0);
    l.p1 = round(l.p1, fl.c + fl.travel);
    l.f1 = body::orthonormalized(q * l.f1);
  }
}

}  // namespace labansim::progression
