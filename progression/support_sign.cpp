#include "progression/support_sign.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/side_steps.hpp"

namespace labansim::progression {

using body::JointName;
using messages::to_double;

namespace {

// §6.1: legs change the centre of gravity a little, so a few rounds settle both.
constexpr int kSettleRounds = 5;

}  // namespace

SupportSign::SupportSign(const ProgressionContext& context, const Stance& stance, Steps& steps,
                         const SupportLevels& levels, const PathFollowing& paths)
    : context_(context), stance_(stance), steps_(steps), levels_(levels), paths_(paths) {}

void SupportSign::update(const Rational& t, actors::BodyPort& port) {
  std::optional<std::size_t> k;
  for (std::size_t i = 0; i < context_.plan.signs.size(); ++i) {
    if (context_.plan.signs[i].start <= t && t < context_.plan.signs[i].end) k = i;
  }
  if (!k) active_.reset();
  if (k && (!active_ || active_->sign != *k)) begin(*k, port);
}

void SupportSign::move_along(const Rational& t1, actors::BodyPort& port) {
  const auto& a = *active_;
  const double f = std::clamp(to_double((t1 - a.start) / (a.end - a.start)), 0.0, 1.0);
  const double theta = a.theta0 + (a.theta1 - a.theta0) * f;
  const double w = std::abs(a.s1 - a.s0) > 1e-12 ? (std::sin(theta) - a.s0) / (a.s1 - a.s0) : f;
  settle(t1, a.c0 + w * (a.c1 - a.c0), stance_.feet().at(a.joint).leg.hip, a.z_offset * (1 - f),
         port);
}

void SupportSign::stand_on(std::size_t k, JointName joint, const Vec3& pivot, const Rational& t,
                           const Vec3& c, actors::BodyPort& port) {
  Active a;
  a.sign = k;
  a.pivot = pivot;
  a.joint = joint;
  active_ = a;
  settle(t, c, stance_.feet().at(joint).leg.hip, 0.0, port);
  active_.reset();
}

void SupportSign::turn_path(const Vec3& centre, const Mat3& q) {
  if (!active_) return;
  auto round = [&](const Vec3& v) { return centre + q * (v - centre); };
  Active& a = *active_;
  a.c0 = flat(round(a.c0));
  a.c1 = flat(round(a.c1));
  a.pivot = round(a.pivot);
  a.along = q * a.along;
}

void SupportSign::turn_pivot(const Vec3& centre, const Mat3& q) {
  if (active_) active_->pivot = centre + q * (active_->pivot - centre);
}

void SupportSign::begin(std::size_t k, actors::BodyPort& port) {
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
  const PathStep* ps = paths_.step(k);  // §6.1 under a shape path (path_following.hpp)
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
  a.z_offset = hip.z - (ankle.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) + paths_.rise());
  active_ = a;
}

void SupportSign::settle(const Rational& t, const Vec3& c, JointName hip_joint, double z_offset,
                         actors::BodyPort& port) {
  const double r = levels_.support_radius();  // the support level's (support_levels.hpp)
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
      dz = pivot.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) + z_offset + paths_.rise() -
           hip.z;
      // Stepping to the side, no higher than every leg reaches across (side_steps.hpp).
      dz = std::min(dz, reach_across(t, hip_joint, d, port) - hip.z);
    } else if (hip_joint == JointName::center_hip) {
      dz = z_offset - hip.z;  // ballistic: z_offset is the hip's height
    }
    const Vec3 delta = d + Vec3(0, 0, dz);
    if (glm::length(delta) > 1e-10) port.move(JointName::center_of_gravity, cog + delta, hip_joint);
    steps_.place_feet(t, port);
    if (glm::length(delta) < 1e-8) break;
  }
}

double SupportSign::reach_across(const Rational& t, JointName hip_joint, const Vec3& d,
                                 actors::BodyPort& port) const {
  // Chosen: while a side step is active or a foot swings to a side step's landing, the hips
  // sink so that each leg reaches its foot across, the part of hip to ankle along the stance's
  // left taken at the support level's reach (the legs open as in a second position; the
  // sagittal part is a rear foot's, whose heel lifts as in the walk: Stance).
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  bool aside =
      active_ && context_.sign_at(active_->sign) &&
      steps_aside(context_.displacement_of(*context_.sign_at(active_->sign), port), stance);
  for (const auto& [ankle, sw] : steps_.swinging()) aside = aside || (sw.side && !sw.dispatched);
  double top = 1e300;
  if (!aside) return top;
  const Vec3 left = glm::cross(Vec3(0, 0, 1), horizontal_unit(stance[0], Vec3(1, 0, 0)));
  const double r = levels_.support_radius();
  const double z = port.position(hip_joint).z;
  for (const auto& [ankle, f] : stance_.feet()) {
    Vec3 at = f.rise > 0 ? raised_ankle(f, f.rise) : f.spot;
    if (!f.planted) {
      const auto sw = steps_.swinging().find(ankle);
      if (sw == steps_.swinging().end() || sw->second.dispatched) continue;
      // Where its swing puts it at t, without the clearance (steps.hpp).
      const SwingState& s = sw->second;
      const double u = std::clamp(messages::to_double((t - s.lift) / (s.end - s.lift)), 0.0, 1.0);
      Foot landing = f;
      landing.spot = s.p1;
      landing.frame = s.f1;
      const Vec3 p1 = s.rise > 0 ? raised_ankle(landing, s.rise) : s.p1;
      at = swing_path(s, p1, u);
    }
    const Vec3 hip = port.position(f.leg.hip) + d;
    double across = glm::dot(flat(hip - at), left);
    // A foot crossing in the air reaches forward (backward) and across at once: all of its
    // horizontal distance from the hip counts (chosen: the knees bend for a cross step).
    const auto sw = steps_.swinging().find(ankle);
    if (!f.planted && sw != steps_.swinging().end() && (sw->second.cross || sw->second.uncross))
      across = glm::length(flat(hip - at));
    top = std::min(top, z + at.z + std::sqrt(std::max(0.0, r * r - across * across)) - hip.z);
  }
  return top;
}

}  // namespace labansim::progression
