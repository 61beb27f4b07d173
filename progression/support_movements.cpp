// §6.1 the support movements of the progression processor: feet planted, rolling and
// swinging, the centre of gravity on its path (docs/progression.md; turns are in turns.cpp).
#include "progression/progression_processor.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::progression {

using body::JointName;
using messages::Rational;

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
  for (auto& [ankle, f] : feet_) {
    if (!f.planted) continue;
    Vec3 spot = f.spot;
    Mat3 frame = f.frame;
    // A rear foot rolls onto its toes when the hip draws away or the ankle cannot bend far
    // enough (§2.4 toe-off): the heel lifts about the toe sphere's centre, so that its floor
    // point does not move. The least lift that the leg can take is found by bisection.
    const Vec3 hip = port.position(f.leg.hip);
    const double limit = options_.rear_reach * reach_;
    if (glm::length(hip - spot) > limit || !place_leg(port, f.leg, spot, frame)) {
      const Vec3 pivot = f.spot + f.frame * f.toe;
      const Vec3 axis = glm::cross(Vec3(0, 0, 1), horizontal_unit(pivot - f.spot, Vec3(1, 0, 0)));
      auto lifted = [&](double phi, Vec3& p, Mat3& fr) {
        const Mat3 r = body::rotation_about(axis, phi);
        p = pivot + r * (f.spot - pivot);
        fr = r * f.frame;
      };
      // The least lift that works: scanned upward, then refined (the admissible lifts are a
      // window: too much lift meets the plantar flexion limit).
      auto residual = [&](double phi) {
        Vec3 p;
        Mat3 fr;
        lifted(phi, p, fr);
        if (glm::length(hip - p) > limit) return 1e9;
        return leg_residual(port, f.leg, p, fr);
      };
      double lo = 0, hi = -1, best = 1e300, best_phi = 0;
      for (double phi = 0.05; phi <= 1.0 + 1e-9; phi += 0.05) {
        const double r = residual(phi);
        if (r < best) {
          best = r;
          best_phi = phi;
        }
        if (r < 1e-6) {
          hi = phi;
          break;
        }
        lo = phi;
      }
      if (hi < 0) {
        hi = best_phi;  // nothing admissible: the lift that leaves the least undone
      } else {
        for (int k = 0; k < 10; ++k) {
          const double mid = (lo + hi) / 2;
          (residual(mid) < 1e-6 ? hi : lo) = mid;
        }
      }
      lifted(hi, spot, frame);
      place_leg(port, f.leg, spot, frame);
    }
  }
  // A swinging foot is the ankle and end-of-foot processors' (dispatched instructions,
  // swing_dispatch.cpp): nothing here.
}

void ProgressionProcessor::free_feet(actors::BodyPort& port) {
  for (const auto& [ankle, f] : feet_) {
    port.forbid(f.leg.ankle, {});
    port.forbid(f.leg.toe, {});
  }
}

void ProgressionProcessor::hold_feet(actors::BodyPort& port) {
  // §3.2: the forbidden register keeps a supporting joint where it is for the rest of the cycle
  // (§5.1: "a supporting joint ... cannot be moved with respect to the point of support").
  for (const auto& [ankle, f] : feet_) {
    // A foot that its processor turns this cycle (a dispatched facing or revolution, §6.1) is
    // left free for it.
    if (!f.planted || turned_by_processor(ankle, now_)) continue;
    port.forbid(f.leg.ankle, kHeld);
    port.forbid(f.leg.toe, kHeld);
  }
}

void ProgressionProcessor::begin_swing(const Swing& s, actors::BodyPort& port) {
  Foot& f = feet_[s.joint];
  f.planted = false;
  if (s.kind == Between::jump) {
    // §6: no support: the centre of gravity follows a ballistic path until the landing.
    if (!flight_ || flight_->lift != s.lift) {
      flight_ = Flight{s.lift, *s.land, flat(port.position(JointName::center_of_gravity)),
                       port.position(JointName::center_hip).z};
    }
    return;
  }
  // The swing itself was dispatched in advance to the leg's processors with its planned
  // landing (swing_dispatch.cpp); the foot is theirs until it lands.
  const std::size_t i = static_cast<std::size_t>(&s - plan_.swings.data());
  if (const auto p = planned_.find(i); p != planned_.end()) swinging_[s.joint] = p->second;
}

void ProgressionProcessor::begin_sign(std::size_t k, actors::BodyPort& port) {
  const SignInterval& sg = plan_.signs[k];
  const auto foot = feet_.find(sg.joint);
  active_.reset();
  if (foot == feet_.end() || !sign_at(k)) return;
  Active a;
  a.sign = k;
  a.start = sg.start;
  a.end = sg.end;
  a.joint = sg.joint;
  a.c0 = flat(port.position(JointName::center_of_gravity));
  const Vec3 delta = displacement_of(*sign_at(k), port);
  bool last = true;  // no support instruction after this one
  for (const auto& other : plan_.signs) {
    if (other.start >= sg.end) last = false;
  }
  // §2.4: with nothing to follow, "leaves the body balanced by bringing the center of gravity
  // over the contact area" of the supporting foot.
  a.c1 = last ? flat(contact_centre(port, foot->second.leg.foot)) : a.c0 + delta;
  a.pivot = foot->second.spot;
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  a.along = horizontal_unit(delta, horizontal_unit(stance[0], Vec3(1, 0, 0)));
  const double r = options_.support_reach * reach_;
  a.s0 = std::clamp(glm::dot(a.c0 - flat(a.pivot), a.along) / r, -0.95, 0.95);
  a.s1 = std::clamp(glm::dot(a.c1 - flat(a.pivot), a.along) / r, -0.95, 0.95);
  a.theta0 = std::asin(a.s0);
  a.theta1 = std::asin(a.s1);
  const Vec3 hip = port.position(foot->second.leg.hip);
  const Vec3 h = flat(hip - a.pivot);
  a.z_offset = hip.z - (a.pivot.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))));
  active_ = a;
}

void ProgressionProcessor::settle(const Rational& t, const Vec3& c, JointName hip_joint,
                                  double z_offset, actors::BodyPort& port) {
  const double r = options_.support_reach * reach_;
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
      const Vec3 h = flat(hip + d - active_->pivot);
      dz = active_->pivot.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) + z_offset - hip.z;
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
