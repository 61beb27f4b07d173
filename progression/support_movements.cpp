// §6.1 the support movements of the progression processor: feet planted, rolling and
// swinging, the centre of gravity on its path (docs/progression.md; turns are in turns.cpp).
#include "progression/progression_processor.hpp"

#include "progression/support_levels.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);
// §6.1: legs change the centre of gravity a little, so a few rounds settle both.
constexpr int kSettleRounds = 5;
const std::vector<Vec3> kHeld = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }
Vec3 horizontal_unit(const Vec3& v, const Vec3& fallback) {
  const Vec3 f = flat(v);
  return glm::length(f) > 1e-12 ? glm::normalize(f) : fallback;
}

}  // namespace

void ProgressionProcessor::place_feet(const Rational& t, actors::BodyPort& port) {
  if (flight_ && flight_->lift <= t && t < flight_->land) return;  // in the air
  stance_.place_planted_feet(port);
  // A dispatched swing is the ankle and end-of-foot processors' (swing_dispatch.cpp): nothing
  // here. A swing under a shape path that turns the stance is not dispatched (its prediction
  // assumes a stance that does not turn) and is moved here.
  for (auto& [ankle, sw] : swinging_) {
    if (sw.dispatched) continue;
    Foot& f = stance_.feet().at(ankle);
    const double u = std::clamp(to_double((t - sw.lift) / (sw.end - sw.lift)), 0.0, 1.0);
    const double s = u * u * (3 - 2 * u);
    // A step at high level comes down on the ball of the foot (support_levels.cpp).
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
    // A foot crossing in front lands as it will stand (place_planted: on the ball of the foot;
    // behind, the turn about its long axis left the later placements worse: docs).
    bool in_front = sw.cross && sw.rise > 0;
    for (const auto& [a, g] : stance_.feet()) {
      if (a != ankle && g.planted) in_front = in_front && glm::dot(sw.p1 - g.spot, sw.forward) > 0;
    }
    if (u >= 1 && in_front) {
      place_planted(port, f.leg, p, frame, true, true);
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
}

void ProgressionProcessor::free_feet(actors::BodyPort& port) {
  for (const auto& [ankle, f] : stance_.feet()) {
    port.forbid(f.leg.ankle, {});
    port.forbid(f.leg.toe, {});
  }
}

void ProgressionProcessor::hold_feet(actors::BodyPort& port) {
  // §3.2: the forbidden register keeps a supporting joint where it is for the rest of the cycle
  // (§5.1: "a supporting joint ... cannot be moved with respect to the point of support").
  for (const auto& [ankle, f] : stance_.feet()) {
    // A foot that its processor turns this cycle (a dispatched facing or revolution, §6.1) is
    // left free for it.
    if (!f.planted || turned_by_processor(ankle, context_.now)) continue;
    port.forbid(f.leg.ankle, kHeld);
    port.forbid(f.leg.toe, kHeld);
  }
}

void ProgressionProcessor::begin_swing(const Swing& s, actors::BodyPort& port) {
  Foot& f = stance_.feet()[s.joint];
  f.planted = false;
  f.crossed = false;
  f.rise = 0;  // the swing starts from the foot's pose as it is
  f.rise_from = 0;
  if (s.kind == Between::jump) {
    // §6: no support: the centre of gravity follows a ballistic path until the landing.
    if (!flight_ || flight_->lift != s.lift) {
      flight_ = Flight{s.lift, *s.land, flat(port.position(JointName::center_of_gravity)),
                       port.position(JointName::center_hip).z};
      flight_->travel = jump_travel(*s.land, port);  // jumps.cpp
      plan_landing(port);
    }
    return;
  }
  // The swing itself was dispatched in advance to the leg's processors with its planned
  // landing (swing_dispatch.cpp); the foot is theirs until it lands.
  const std::size_t i = static_cast<std::size_t>(&s - context_.plan.swings.data());
  if (const auto p = planned_.find(i); p != planned_.end()) {
    SwingState sw = p->second;
    if (!sw.dispatched) {  // moved here from the foot's pose at the lift-off
      sw.p0 = port.position(s.joint);
      sw.f0 = port.cross(f.leg.foot);
    }
    swinging_[s.joint] = sw;
  }
}

void ProgressionProcessor::begin_sign(std::size_t k, actors::BodyPort& port) {
  const SignInterval& sg = context_.plan.signs[k];
  const auto foot = stance_.feet().find(sg.joint);
  active_.reset();
  if (foot == stance_.feet().end() || !context_.sign_at(k)) return;
  Active a;
  a.sign = k;
  a.start = sg.start;
  a.end = sg.end;
  a.joint = sg.joint;
  a.c0 = flat(port.position(JointName::center_of_gravity));
  Vec3 delta = lands_from_jump(context_.plan, k)
                   ? Vec3(0.0)
                   : context_.displacement_of(*context_.sign_at(k), port);
  const PathStep* ps = path_step(k);  // §6.1 under a shape path (shape_paths.cpp)
  if (ps) delta = ps->c1 - ps->c0;
  bool last = true;  // no support instruction after this one
  for (const auto& other : context_.plan.signs) {
    if (other.start >= sg.end) last = false;
  }
  // §2.4: with nothing to follow, "leaves the body balanced by bringing the center of gravity
  // over the contact area" of the supporting foot.
  a.c1 = last ? flat(contact_centre(port, foot->second.leg.foot)) : ps ? ps->c1 : a.c0 + delta;
  a.pivot = foot->second.spot;
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  a.along = horizontal_unit(delta, horizontal_unit(stance[0], Vec3(1, 0, 0)));
  const double r = levels_.support_radius();
  a.s0 = std::clamp(glm::dot(a.c0 - flat(a.pivot), a.along) / r, -0.95, 0.95);
  a.s1 = std::clamp(glm::dot(a.c1 - flat(a.pivot), a.along) / r, -0.95, 0.95);
  a.theta0 = std::asin(a.s0);
  a.theta1 = std::asin(a.s1);
  const Vec3 hip = port.position(foot->second.leg.hip);
  const Vec3 ankle =
      foot->second.rise > 0 ? raised_ankle(foot->second, foot->second.rise) : a.pivot;
  const Vec3 h = flat(hip - ankle);
  a.z_offset = hip.z - (ankle.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) + path_rise_);
  active_ = a;
}

void ProgressionProcessor::settle(const Rational& t, const Vec3& c, JointName hip_joint,
                                  double z_offset, actors::BodyPort& port) {
  const double r = levels_.support_radius();  // the support level's (support_levels.cpp)
  for (int round = 0; round < kSettleRounds; ++round) {
    const Vec3 cog = port.position(JointName::center_of_gravity);
    const Vec3 hip = port.position(hip_joint);
    Vec3 d = flat(c - cog);
    if (steer_ && active_ && hip_joint != JointName::center_hip && t <= steer_->until &&
        steer_->from < steer_->until) {
      // The pelvis from where the centre of gravity's path puts it toward that path with the
      // offset the dispatched swing was computed for, all the way there at the landing.
      const double u = std::clamp(
          boost::rational_cast<double>((t - steer_->from) / (steer_->until - steer_->from)), 0.0,
          1.0);
      const double w = u * u * (3 - 2 * u);
      d += w * (steer_->offset - flat(port.position(JointName::center_hip) - cog));
    }
    double dz = 0;
    if (active_ && hip_joint != JointName::center_hip) {
      // §6.1 assumption 1: the supporting leg turns about its fixed end; the hip stays at
      // the leg's distance from the planted ankle.
      const Foot& sf = stance_.feet().at(active_->joint);
      const Vec3 pivot = sf.rise > 0 ? raised_ankle(sf, sf.rise) : active_->pivot;
      const Vec3 h = flat(hip + d - pivot);
      dz = pivot.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) + z_offset + path_rise_ -
           hip.z;
      // Stepping to the side, no higher than every leg reaches across (side_steps.cpp).
      dz = std::min(dz, reach_across(t, hip_joint, d, port) - hip.z);
    } else if (hip_joint == JointName::center_hip) {
      dz = z_offset - hip.z;  // ballistic: z_offset is the hip's height
    }
    const Vec3 delta = d + Vec3(0, 0, dz);
    if (glm::length(delta) > 1e-10) port.move(JointName::center_of_gravity, cog + delta, hip_joint);
    place_feet(t, port);
    if (glm::length(delta) < 1e-8) break;
  }
}

}  // namespace labansim::progression
