#include "progression/steps.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

Vec3 swing_path(const SwingState& sw, const Vec3& p1, double u) {
  auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3 - 2 * x);
  };
  const Vec3 d = p1 - sw.p0;
  if (!sw.cross && !sw.uncross) return sw.p0 + smooth(u) * d;
  const Vec3 along = glm::dot(d, sw.forward) * sw.forward;
  const Vec3 across = d - along;
  // Uncrossing (from the other foot's side back to its own), the reverse: across first, so
  // that the foot passes behind (in front of) the crossed one, which stands ahead (behind).
  // Back from behind, the foot ends its way backward by 90% of the swing, so that it comes down
  // rather than dragging its toes backward over the floor in the last frames (chosen).
  const double back = glm::dot(d, sw.forward) < 0 ? 0.5 : 0.6;
  if (sw.uncross) return sw.p0 + smooth(u / 0.6) * across + smooth((u - 0.4) / back) * along;
  // Behind, the foot comes down on its ball near the floor: across by 90% of the swing, so that
  // in the last frames it comes down rather than brushing the floor sideways (chosen).
  const double end = glm::dot(d, sw.forward) < 0 ? 0.5 : 0.6;
  return sw.p0 + smooth(u / 0.6) * along + smooth((u - 0.4) / end) * across;
}

Steps::Steps(const ProgressionContext& context, Stance& stance, const Jumps& jumps)
    : context_(context), stance_(stance), jumps_(jumps) {}

void Steps::begin(JointName ankle, SwingState sw, actors::BodyPort& port) {
  if (!sw.dispatched) {  // moved here from the foot's pose at the lift-off
    sw.p0 = port.position(ankle);
    sw.f0 = port.cross(stance_.feet()[ankle].leg.foot);
  }
  swinging_[ankle] = sw;
}

bool Steps::land_due(const Rational& t, actors::BodyPort& port) {
  bool landed = false;
  for (auto it = swinging_.begin(); it != swinging_.end();) {
    if (it->second.end > t) {
      ++it;
      continue;
    }
    if (it->second.lands) {
      Foot& f = stance_.feet()[it->first];
      f.planted = true;
      f.spot = it->second.p1;
      f.frame = body::rotation_about(Vec3(0, 0, 1), it->second.yaw) * it->second.f1;
      // A dispatched swing that came down flat is planted as it landed: its processors reach
      // the landing spot and the foot's direction, not its twist about its own axis (which the
      // leg carries: a pelvis drawn by a held hand turns it), and a supporting foot stays where
      // it touched the floor (chosen; docs/progression.md, "Dispatching").
      if (it->second.dispatched && it->second.rise <= 0 &&
          floor_points(port, f.leg.foot).size() == port.segment(f.leg.foot).surface.size()) {
        f.spot = port.position(it->first);
        f.frame = port.cross(f.leg.foot);
      }
      f.rise = it->second.rise;
      f.crossed = it->second.cross;
      landed = true;
    }
    it = swinging_.erase(it);
  }
  return landed;
}

void Steps::place_feet(const Rational& t, actors::BodyPort& port) {
  if (jumps_.in_air(t)) return;
  stance_.place_planted_feet(port);
  // A dispatched swing is the ankle and end-of-foot processors' (swing_dispatch.hpp): nothing
  // here. A swing under a shape path that turns the stance is not dispatched (its prediction
  // assumes a stance that does not turn) and is moved here.
  for (auto& [ankle, sw] : swinging_) {
    if (!sw.dispatched) move_swing(t, ankle, sw, port);
  }
}

void Steps::move_swing(const Rational& t, JointName ankle, SwingState& sw, actors::BodyPort& port) {
  Foot& f = stance_.feet().at(ankle);
  const double u = std::clamp(to_double((t - sw.lift) / (sw.end - sw.lift)), 0.0, 1.0);
  const double s = u * u * (3 - 2 * u);
  // A step at high level comes down on the ball of the foot (support_levels.hpp).
  Foot landing = f;
  landing.spot = sw.p1;
  landing.frame = sw.f1;
  const Vec3 p1 = sw.rise > 0 ? raised_ankle(landing, sw.rise) : sw.p1;
  const Mat3 f1 = sw.rise > 0 ? raised_frame(landing, sw.rise) : sw.f1;
  Vec3 p = swing_path(sw, p1, u);
  p.z += context_.options.clearance * context_.figure.leg_length * std::sin(body::kPi * u);
  // Within the leg's reach (chosen: a step lands shorter rather than off the floor).
  const Vec3 hip = port.position(f.leg.hip);
  const double limit = context_.options.rear_reach * context_.figure.reach;
  const Vec3 d = p - hip;
  if (glm::length(d) > limit && std::abs(d.z) < limit) {
    const Vec3 h = flat(d);
    const double keep = std::sqrt(limit * limit - d.z * d.z) / glm::length(h);
    p = hip + Vec3(h.x * keep, h.y * keep, d.z);
  }
  if (u >= 1) {  // where it lands
    sw.p1 = sw.rise > 0 ? sw.p1 + flat(p - p1) : p;
    f.rise = sw.rise;
  }
  // A revolution of the swinging foot turns it about the vertical through its ankle
  // (swing_turn_at); it lands so turned.
  sw.yaw = swing_turn_at(ankle, t);
  const Mat3 frame = body::rotation_about(Vec3(0, 0, 1), sw.yaw) *
                     body::partial_rotation(f1 * glm::transpose(sw.f0), s) * sw.f0;
  place_swinging_leg(u, ankle, f, sw, p, frame, port);
}

void Steps::place_swinging_leg(double u, JointName ankle, const Foot& f, SwingState& sw,
                               const Vec3& p, const Mat3& frame, actors::BodyPort& port) {
  // A foot crossing in front lands as it will stand (place_planted: on the ball of the foot;
  // behind, the turn about its long axis left the later placements worse: docs).
  bool in_front = sw.cross && sw.rise > 0;
  for (const auto& [a, g] : stance_.feet()) {
    if (a != ankle && g.planted) in_front = in_front && glm::dot(sw.p1 - g.spot, sw.forward) > 0;
  }
  if (u >= 1 && in_front) {
    place_planted(port, f.leg, p, frame, true, true);
  } else if (u >= 1 && sw.rise > 0 && !sw.cross) {
    // On the ball of the foot (high level, a step backward), the foot lands as it will stand
    // from the next cycle on (Stance::place_planted_foot: its heel lifted about the toe sphere,
    // by its rise or the least more that the leg can take), so that the toe sphere stays.
    Foot landing = f;
    landing.spot = sw.p1;
    landing.frame = body::rotation_about(Vec3(0, 0, 1), sw.yaw) * sw.f1;
    landing.rise = sw.rise;
    stance_.place_planted_foot(port, landing);
  } else if (u >= 1 && sw.cross && sw.rise > 0 &&
             stance_.behind_the_others(ankle, sw.p1, sw.forward)) {
    // Crossing behind, the foot lands as it will stand: pivoting on the ball of the foot
    // (pivot_on_ball); the turn it takes is its landing's.
    Foot landing = f;
    landing.spot = sw.p1;
    landing.frame = sw.f1;
    landing.rise = sw.rise;
    landing.crossed = true;
    stance_.pivot_on_ball(port, landing);
    sw.p1 = landing.spot;
    sw.f1 = landing.frame;
  } else if (!place_leg(port, f.leg, p, frame) && u > 0.8 &&
             ((sw.cross && stance_.behind_the_others(ankle, sw.p1, sw.forward)) ||
              (sw.uncross && glm::dot(sw.p1 - sw.p0, sw.forward) < 0))) {
    // Crossing behind (or back from behind), the leg reaching across may hold the foot at its
    // twist limit short of its frame, toes down into the floor: near the landing the foot turns
    // the least about the vertical that lets it be placed (as it will pivot on its ball:
    // pivot_on_ball; chosen).
    for (int k = 1; k <= 4; ++k) {
      const double a = 0.05 * k;
      if (place_leg(port, f.leg, p, body::rotation_about(Vec3(0, 0, 1), a) * frame) ||
          place_leg(port, f.leg, p, body::rotation_about(Vec3(0, 0, 1), -a) * frame))
        break;
    }
  }
}

void Steps::turn_landings(const Vec3& centre, const Mat3& q) {
  auto round = [&](const Vec3& v) { return centre + q * (v - centre); };
  for (auto& [a, sw] : swinging_) {
    sw.p1 = round(sw.p1);
    sw.f1 = body::orthonormalized(q * sw.f1);
  }
}

double Steps::swing_turn_at(JointName ankle, const Rational& t) const {
  double yaw = 0;
  for (const auto& st : context_.swing_turns) {
    if (st.joint != ankle || st.end <= st.start || t <= st.start) continue;
    yaw += st.amount * to_double(std::min(Rational(1), (t - st.start) / (st.end - st.start)));
  }
  return yaw;
}

}  // namespace labansim::progression
