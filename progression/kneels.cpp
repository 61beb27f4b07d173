#include "progression/kneels.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

namespace {

// Chosen: the supporting leg's shank leans this far forward when the other knee is down
// (within the ankle's 20° dorsiflexion, the foot flat).
constexpr double kShankLean = 10.0 * body::kPi / 180.0;
// Chosen: the kneeling foot's path rises this many leg lengths at its middle.
constexpr double kKneelClearance = 0.12;
// Chosen: kneeling on both knees, the hips this far behind the knees (metres per metre of
// thigh), so that the centre of gravity is over the knees' and toes' polygon.
constexpr double kSitBack = 0.25;

JointName other_ankle_of(JointName ankle) {
  return ankle == JointName::left_ankle ? JointName::right_ankle : JointName::left_ankle;
}

}  // namespace

Kneels::Kneels(const ProgressionContext& context, Stance& stance)
    : context_(context), stance_(stance) {
  kneels_.resize(context.kneels.size());
  for (std::size_t i = 0; i < context.kneels.size(); ++i) kneels_[i].sign = context.kneels[i];
}

bool Kneels::governs(const Rational& t) const {
  for (const auto& k : kneels_) {
    if (k.sign.start <= t && (!k.sign.rise_end || t <= *k.sign.rise_end)) return true;
  }
  return false;
}

Vec3 Kneels::hip_at(const KneelState& k, double s) const {
  if (k.both) {
    const Vec3 knee = k.toe + body::rotation_about(k.left, k.psi * s) * (k.knee0 - k.toe);
    const Mat3 bend = body::partial_rotation(k.thigh_turn, s);
    return knee + bend * k.thigh_dir0 * k.thigh - k.hip_from_centre;
  }
  if (!k.other) return k.centre0;
  const double lambda = k.lambda0 + (k.lambda1 - k.lambda0) * s;
  const double beta = k.beta0 + (k.beta1 - k.beta0) * s;
  const Vec3 up(0, 0, 1);
  const Vec3 hip = stance_.feet().at(*k.other).spot +
                   k.shank * (std::sin(lambda) * k.fwd + std::cos(lambda) * up) +
                   k.thigh * (-std::sin(beta) * k.fwd + std::cos(beta) * up) + k.hip_rest;
  return hip + k.centre_from_other + s * k.shift;
}

void Kneels::begin(KneelState& k, actors::BodyPort& port) {
  k.begun = true;
  const Leg leg = leg_of(k.sign.ankle);
  const Vec3 up(0, 0, 1);
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  k.fwd = flat(stance[0]);
  k.fwd = glm::length(k.fwd) > 1e-12 ? glm::normalize(k.fwd) : Vec3(1, 0, 0);
  const Vec3 left = glm::cross(up, k.fwd);
  k.a0 = port.position(leg.ankle);
  k.f0 = port.cross(leg.foot);
  k.centre0 = port.position(JointName::center_hip);
  const Vec3 knee0 = start_from_lifted(k, leg, stance, port);
  const LowerLegTurn lower = lower_leg_turn(port, leg, left, knee0);
  k.psi = lower.psi;
  const Mat3 turn = body::rotation_about(left, lower.psi);
  const double thigh = port.segment(leg.thigh).distance;
  const Vec3 hip_now = port.position(leg.hip);
  const Vec3 hip_from_centre = hip_now - k.centre0;
  // The other leg standing on its foot: the hips go down and back along it (a kneel while the
  // other knee is down is rejected by the validator; without a standing foot the hips stay).
  const JointName other_ankle = other_ankle_of(k.sign.ankle);
  k.other.reset();
  k.left = left;
  k.knee0 = knee0;
  k.hip_from_centre = hip_from_centre;
  k.both = std::any_of(kneels_.begin(), kneels_.end(), [&](const KneelState& o) {
    return o.sign.knee != k.sign.knee && o.sign.start == k.sign.start && o.sign.end == k.sign.end;
  });
  if (k.both) {
    begin_both(k, leg, hip_now, thigh, port);
    return;
  }
  if (const auto f = stance_.feet().find(other_ankle);
      f != stance_.feet().end() && f->second.planted)
    lean_on(k, other_ankle, hip_now, thigh, lower.knee_z, port);
  const Vec3 hip1 = hip_at(k, 1.0) + hip_from_centre;
  const Vec3 knee1 = hip1 - thigh * up;
  k.a1 = knee1 + turn * (k.a0 - knee0);
  k.f1 = turn * k.f0;
  stance_.feet()[k.sign.ankle].planted = false;
  if (k.lifted) {  // the descent starts from the lifted foot
    std::swap(k.a0, k.a_end);
    std::swap(k.f0, k.f_end);
    place_leg(port, leg, k.a0, k.f0);
  }
}

Vec3 Kneels::start_from_lifted(KneelState& k, const Leg& leg, const Mat3& stance,
                               actors::BodyPort& port) {
  // After a step the leg that did not take the weight is free, lifted beside the other.
  // Chosen: the kneel starts from there; its geometry (and where the rise sets the foot down)
  // is that of the leg standing straight below its hip, the foot flat beside the other foot
  // (as far forward, at its height, parallel to the stance as it was planted).
  k.lifted = false;
  k.a_end = k.a0;
  k.f_end = k.f0;
  Vec3 knee0 = port.position(leg.knee);
  const auto f = stance_.feet().find(k.sign.ankle);
  const auto o = stance_.feet().find(other_ankle_of(k.sign.ankle));
  if (f != stance_.feet().end() && !f->second.planted && o != stance_.feet().end() &&
      o->second.planted) {
    k.lifted = true;
    const Vec3 hip = port.position(leg.hip);
    const Vec3 ahead = o->second.spot - port.position(o->second.leg.hip);
    k.a_end = Vec3(hip.x, hip.y, o->second.spot.z) + k.fwd * glm::dot(flat(ahead), k.fwd);
    k.f_end = stance * f->second.flat_local;
    place_leg(port, leg, k.a_end, k.f_end);
    knee0 = port.position(leg.knee);
    std::swap(k.a0, k.a_end);
    std::swap(k.f0, k.f_end);
  }
  return knee0;
}

void Kneels::begin_both(KneelState& k, const Leg& leg, const Vec3& hip_now, double thigh,
                        actors::BodyPort& port) {
  // The lower leg turns about the toe sphere's centre by psi; the thigh ends leaning back
  // from the knee so that the hips are kSitBack of its length behind it.
  const Vec3 up(0, 0, 1);
  k.toe = toe_pivot(port, leg.foot);
  k.thigh = thigh;
  k.thigh_dir0 = glm::normalize(hip_now - k.knee0);
  const double back = std::asin(kSitBack);
  const Vec3 dir1 = std::cos(back) * up - std::sin(back) * k.fwd;
  const Vec3 axis = glm::cross(k.thigh_dir0, dir1);
  const double angle = std::atan2(glm::length(axis), glm::dot(k.thigh_dir0, dir1));
  k.thigh_turn =
      glm::length(axis) > 1e-12 ? body::rotation_about(glm::normalize(axis), angle) : Mat3(1.0);
  const Mat3 turn1 = body::rotation_about(k.left, k.psi);
  k.a1 = k.toe + turn1 * (k.a0 - k.toe);
  k.f1 = turn1 * k.f0;
  stance_.feet()[k.sign.ankle].planted = false;
}

void Kneels::lean_on(KneelState& k, JointName other, const Vec3& hip_now, double thigh,
                     double knee_z, actors::BodyPort& port) {
  const Vec3 up(0, 0, 1);
  const Leg ol = leg_of(other);
  k.other = other;
  k.thigh = port.segment(ol.thigh).distance;
  k.shank = port.segment(ol.shank).distance;
  const Vec3 a = stance_.feet().at(other).spot;
  const Vec3 kn = port.position(ol.knee);
  const Vec3 hp = port.position(ol.hip);
  const Vec3 v = kn - a, w = hp - kn;
  k.lambda0 = std::atan2(glm::dot(v, k.fwd), v.z);
  k.beta0 = std::atan2(-glm::dot(w, k.fwd), w.z);
  k.lambda1 = kShankLean;
  k.hip_rest = hp - (a + k.shank * (std::sin(k.lambda0) * k.fwd + std::cos(k.lambda0) * up) +
                     k.thigh * (-std::sin(k.beta0) * k.fwd + std::cos(k.beta0) * up));
  k.centre_from_other = k.centre0 - hp;
  // Chosen: the hips shift sideways as they go down so that the centre hip ends midway
  // between the standing foot and the knee (which lands under its hip): none when the hips
  // start midway between the feet, as standing; after a step (the weight over the standing
  // foot) the knee lands a hip's width from that foot.
  const double across = glm::dot(a + hip_now - 2.0 * k.centre0, k.left);
  k.shift = across * k.left;
  const double hip_z = knee_z + thigh + (hp.z - hip_now.z);
  const Vec3 knee1 = a + k.shank * (std::sin(k.lambda1) * k.fwd + std::cos(k.lambda1) * up);
  k.beta1 = std::acos(std::clamp((hip_z - knee1.z - k.hip_rest.z) / k.thigh, -1.0, 1.0));
}

void Kneels::pose(const KneelState& k, double s, bool rising, actors::BodyPort& port) {
  const Vec3 up(0, 0, 1);
  const Vec3 d = hip_at(k, s) - port.position(JointName::center_hip);
  if (glm::length(d) > 1e-12) {
    const Vec3 cog = port.position(JointName::center_of_gravity);
    port.move(JointName::center_of_gravity, cog + d, JointName::center_of_gravity);
  }
  if (k.other) {
    const Foot& o = stance_.feet().at(*k.other);
    place_leg(port, o.leg, o.spot, o.frame);
  }
  // The foot's horizontal travel ends before its descent (chosen: by 4/5 of the way), so that
  // it comes down onto the floor, and off it, without sliding.
  const double h = smoothstep(std::clamp(s / 0.8, 0.0, 1.0));
  const Leg leg = leg_of(k.sign.ankle);
  if (!k.both) {
    // Going down from where the foot was; rising to where it is set down (the same unless it
    // was lifted).
    const Vec3& a0 = rising ? k.a_end : k.a0;
    const Mat3& f0 = rising ? k.f_end : k.f0;
    const Vec3 p = a0 + h * flat(k.a1 - a0) + up * (s * (k.a1.z - a0.z)) +
                   up * (kKneelClearance * context_.figure.leg_length * std::sin(body::kPi * s));
    place_leg(port, leg, p, body::partial_rotation(k.f1 * glm::transpose(f0), s) * f0);
    return;
  }
  // Both knees at once: the lower leg turns forward about its toe sphere's centre (the toes stay
  // on the floor), the thigh from its standing direction to its kneeling one.
  const Mat3 turn = body::rotation_about(k.left, k.psi * s);
  place_leg(port, leg, k.toe + turn * (k.a0 - k.toe), turn * k.f0);
}

bool Kneels::kneel(const Rational& t, const Rational& t1, actors::BodyPort& port,
                   std::vector<messages::GeneratedContact>& contacts) {
  using Action = messages::GeneratedContact::Action;
  bool moving = false;
  // Every kneel due begins before any moves the body (both knees at once).
  for (auto& k : kneels_) {
    if (k.begun || k.sign.start > t) continue;
    {
      begin(k, port);
      // The foot leaves the floor as the sign begins; from its end the knee is a support, and
      // the foot again on its toes (the ledger's support points are a joint's distal segment's:
      // the knee's shank, the ankle's foot).
      // Kneeling on both knees the toes never leave the floor.
      if (!k.both && !k.lifted)
        contacts.push_back(
            {Action::release, k.sign.ankle, messages::SupportPart::sole, k.sign.start});
      contacts.push_back({Action::make, k.sign.knee, messages::SupportPart::sole, k.sign.end});
      if (!k.both)
        contacts.push_back({Action::make, k.sign.ankle, messages::SupportPart::toe, k.sign.end});
    }
  }
  for (auto& k : kneels_) {
    if (k.done || !k.begun) continue;
    moving = true;
    if (t < k.sign.end) {
      const double u =
          std::clamp(to_double((t1 - k.sign.start) / (k.sign.end - k.sign.start)), 0.0, 1.0);
      pose(k, smoothstep(u), false, port);
    } else if (k.sign.rise_start && *k.sign.rise_start <= t) {
      const Rational rs = *k.sign.rise_start, re = *k.sign.rise_end;
      if (!k.rising) {
        k.rising = true;
        contacts.push_back({Action::release, k.sign.knee, messages::SupportPart::sole, rs});
        if (!k.both) {
          contacts.push_back({Action::release, k.sign.ankle, messages::SupportPart::toe, rs});
          contacts.push_back({Action::make, k.sign.ankle, messages::SupportPart::sole, re});
        }
      }
      const double u = re > rs ? std::clamp(to_double((t1 - rs) / (re - rs)), 0.0, 1.0) : 1.0;
      pose(k, smoothstep(1 - u), true, port);
      if (u >= 1) {
        k.done = true;
        Foot& f = stance_.feet()[k.sign.ankle];
        f.planted = true;
        f.spot = k.a_end;
        f.frame = k.f_end;
        f.rise = 0;
      }
    }
  }
  return moving;
}

}  // namespace labansim::progression
