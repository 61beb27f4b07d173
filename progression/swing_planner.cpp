#include "progression/swing_planner.hpp"

#include <algorithm>
#include <cmath>

#include "progression/horizontal.hpp"
#include "progression/side_steps.hpp"
#include "progression/support_levels.hpp"

namespace labansim::progression {

using body::JointName;

SwingPlanner::SwingPlanner(const ProgressionContext& context, const Stance& stance,
                           const SupportSign& support, const PathFollowing& paths)
    : context_(context), stance_(stance), support_(support), paths_(paths) {}

PlannedSwing SwingPlanner::plan(const Swing& s, actors::BodyPort& port) const {
  PlannedSwing out;
  const Foot& f = stance_.feet().at(s.joint);
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  out.stance = stance;
  const Vec3 cog = flat(port.position(JointName::center_of_gravity));
  const Vec3 hip = port.position(f.leg.hip);
  const HipShift shift = hip_shift(s, cog, port);
  const Vec3 hip_end = hip + shift.shift;
  out.hip_end = hip_end;
  SwingState& sw = out.swing;
  sw.lift = s.lift;
  sw.end = s.swing_end;
  sw.p0 = port.position(s.joint);
  sw.f0 = port.cross(f.leg.foot);
  sw.f1 = stance * f.flat_local;
  sw.lands = s.land.has_value();
  const std::optional<Active>& active = support_.active();
  out.source = active ? active->sign : 0;
  if (sw.lands) {
    // The landing sign: its displacement from where the centre of gravity will be at onset;
    // the foot lands half a step ahead of it (Figure 6.1's midpoint rule along a straight
    // path). Chosen: half a step ahead of where the pelvis will be, so that the leg reaches.
    Vec3 c = flat(port.position(JointName::center_hip));
    if (active && active->end == *s.land) c += active->c1 - cog;
    const LandingSign l = landing_sign(s, port, sw);
    if (l.sign) out.source = *l.sign;
    aim(f, stance, cog, c, l, port, sw);
    shape(s, f, stance, l, hip_end, port, sw);
    if (turned_during(s)) sw.dispatched = false;
    if (!sw.dispatched) return out;
    within_reach(f, hip_end, sw);
    if (shift.exact)
      out.steer = Steer{flat(port.position(JointName::center_hip)) - cog, s.lift, s.swing_end};
  } else {
    free_swing(s, f, stance, sw);
    if (turn_taken_by_step(context_.plan, context_.whole_body, s.lift, s.swing_end))
      sw.dispatched = false;
  }
  return out;
}

SwingPlanner::HipShift SwingPlanner::hip_shift(const Swing& s, const Vec3& cog,
                                               actors::BodyPort& port) const {
  // Where the hip will be when the swing ends: carried with the pelvis along the active sign's
  // path; when the sign ends with the swing, the supporting hip at the pendulum's height over
  // its planted ankle (SupportSign::settle), which the steering makes exact.
  HipShift out;
  const std::optional<Active>& active = support_.active();
  if (!active || !stance_.feet().count(active->joint)) return out;
  const Vec3 support = port.position(stance_.feet().at(active->joint).leg.hip);
  Vec3 end = flat(support) + (active->c1 - cog);
  end.z = support.z;
  if (active->end == s.swing_end) {
    // At the sign's end its support level is reached (support_levels.hpp): the leg's reach,
    // and the supporting ankle raised on the ball of the foot at high level.
    const messages::Level level = context_.sign_at(active->sign)
                                      ? support_level(*context_.sign_at(active->sign))
                                      : messages::Level::middle;
    const double r = (level == messages::Level::low ? context_.options.low_reach
                                                    : context_.options.support_reach) *
                     context_.figure.reach;
    const Vec3 pivot =
        level == messages::Level::high
            ? raised_ankle(stance_.feet().at(active->joint), context_.options.high_rise)
            : active->pivot;
    const Vec3 h = end - Vec3(pivot.x, pivot.y, end.z);
    // Under a shape path, the path's height where the centre of gravity ends the step.
    const PathStep* under = paths_.step(active->sign);
    end.z = pivot.z + std::sqrt(std::max(0.0, r * r - glm::dot(h, h))) +
            (under ? paths_.rise_at(*under, 1.0) : paths_.rise());
    out.exact = true;
  }
  out.shift = end - support;
  return out;
}

SwingPlanner::LandingSign SwingPlanner::landing_sign(const Swing& s, actors::BodyPort& port,
                                                     SwingState& sw) const {
  LandingSign l;
  for (std::size_t k = 0; k < context_.plan.signs.size(); ++k) {
    if (context_.plan.signs[k].joint == s.joint && context_.plan.signs[k].start == *s.land &&
        context_.sign_at(k)) {
      l.delta = context_.displacement_of(*context_.sign_at(k), port);
      l.sign = k;
      l.path = paths_.step(k);
      // A step at high level comes down on the ball of the foot (support_levels.hpp).
      if (support_level(*context_.sign_at(k)) == messages::Level::high)
        sw.rise = context_.options.high_rise;
    }
  }
  return l;
}

void SwingPlanner::aim(const Foot& f, const Mat3& stance, const Vec3& cog, const Vec3& onset,
                       const LandingSign& l, actors::BodyPort& port, SwingState& sw) const {
  const PathStep* ps = l.path;
  const Vec3& delta = l.delta;
  // A cross step (side_steps.hpp); under a path the chord's side part is the path's bend.
  sw.cross = !ps && crosses(f, delta, stance);
  sw.p1 = onset + landing_offset(f, delta, stance, sw.cross);
  if (ps) {
    // §6.1 under a shape path: the foot lands at its offset from its step's midpoint (on the
    // path), turned to the step's facing, its part along the step laid along the path
    // (PathFollowing::landing). The stance turns during such a swing, which the dispatched
    // instruction (computed in the stance of now) cannot foresee: the progression processor
    // moves this swing itself.
    const Mat3 q = body::rotation_about(
        Vec3(0, 0, 1), ps->yaw + paths_.added_turn() - std::atan2(stance[0].y, stance[0].x));
    const Vec3 offset = flat(port.position(JointName::center_hip)) - cog;
    sw.p1 = paths_.landing(*ps, q * (offset + landing_offset(f, delta, stance) - 0.5 * delta));
    sw.f1 = q * sw.f1;
    sw.dispatched = false;
  }
  sw.p1.z = f.spot.z;
}

void SwingPlanner::shape(const Swing& s, const Foot& f, const Mat3& stance, const LandingSign& l,
                         const Vec3& hip_end, actors::BodyPort& port, SwingState& sw) const {
  const PathStep* ps = l.path;
  const Vec3& delta = l.delta;
  // Under a risen path a landing that the leg cannot reach flat from where the hip will be
  // comes down where the step length says, on the ball of the foot (chosen, as a landing at
  // high level: docs/progression.md, "Paths that rise"); it lowers its heel over its sign.
  // Not a side step: for those the hips sink so that the legs reach across (side_steps.hpp).
  if (ps && !sw.cross && !steps_aside(delta, stance)) {
    Foot landing = f;
    landing.spot = sw.p1;
    landing.frame = sw.f1;
    sw.rise = std::max(sw.rise, reaching_rise(landing, hip_end));
  }
  // A side step is moved here too: the hips sink for the legs to reach across (side_steps.hpp),
  // which the dispatched instruction, computed for the hip's height without, cannot foresee.
  sw.side = steps_aside(delta, stance);
  if (sw.side) sw.dispatched = false;
  // So is a swing while a side or diagonal step is active: the hips sink under it too.
  const std::optional<Active>& active = support_.active();
  if (active && context_.sign_at(active->sign) &&
      steps_aside(context_.displacement_of(*context_.sign_at(active->sign), port), stance))
    sw.dispatched = false;
  sw.forward = flat(stance[0]);
  if (glm::length(sw.forward) > 1e-12) sw.forward = glm::normalize(sw.forward);
  if (sw.cross) {
    keep_clear(s.joint, delta, sw);
    // Chosen: a crossing foot comes down on the ball of the foot (half the high level's
    // rise) and lowers its heel over its sign (support_levels.hpp): landing flat from the
    // hip's distance, the nearly straight crossing knee met the supporting one.
    sw.rise = std::max(sw.rise, 0.5 * context_.options.high_rise);
  }
  // The step after a cross (uncrossing, side_steps.hpp): a foot lifting at the other foot's
  // side goes round it, across first; moved here, with the hips sinking as for a cross.
  sw.uncross = !sw.cross && !ps && stance_.on_other_side(s.joint, stance);
  if (sw.uncross) sw.dispatched = false;
  // Labanotation practice (Hutchinson; the paper is silent): a step backward lands on the ball
  // of the foot and the weight then lowers onto the whole foot (a straight step here: side,
  // cross and uncrossing steps have their own landings). Chosen: at least half the high
  // level's rise, more where the leg reaching back from where the hip will be needs it
  // (reaching_rise); the heel lowers over its sign (support_levels.hpp), and the landing is
  // placed as the foot will stand (Steps), so that its toe sphere does not move after it.
  if (!ps && !sw.cross && !sw.uncross && !sw.side && glm::dot(delta, stance[0]) < -1e-9) {
    Foot landing = f;
    landing.spot = sw.p1;
    landing.frame = sw.f1;
    sw.rise =
        std::max({sw.rise, 0.5 * context_.options.high_rise, reaching_rise(landing, hip_end)});
  }
  // A landing on the ball of the foot (high level) is moved here too: dispatched, the foot's
  // landing orientation hits the ankle's stop function at the second landing of
  // high_walk.score (the end-of-foot processor reports the limit, 4.7 cm not done), the
  // knee that the ankle's MOVE keeps leaving the shank steeper than place_leg's does.
  if (sw.rise > 0) sw.dispatched = false;
}

bool SwingPlanner::turned_during(const Swing& s) const {
  bool turned = false;
  // A swing during a whole-body turn that the step takes (turns.hpp): its landing turns with
  // the body while it is in the air, which a dispatched instruction cannot follow.
  if (turn_taken_by_step(context_.plan, context_.whole_body, s.lift, s.swing_end)) turned = true;
  // So is a swing in which a revolution turns the foot (Steps::swing_turn_at): the ankle
  // processor would turn the leg about the hip and miss the landing.
  for (const auto& st : context_.swing_turns) {
    if (st.joint == s.joint && st.start < s.swing_end && s.lift < st.end) turned = true;
  }
  // And one during a pivot of the supporting foot (turns.hpp): its landing turns with the body.
  for (const auto& pv : context_.pivots) {
    if (pv.joint != s.joint && pv.start < s.swing_end && s.lift < pv.start + pv.sign->duration)
      turned = true;
  }
  return turned;
}

void SwingPlanner::within_reach(const Foot& f, const Vec3& hip_end, SwingState& sw) const {
  // Where the ankle lands: on the flat spot, or raised on the ball of the foot.
  Foot landing = f;
  landing.spot = sw.p1;
  landing.frame = sw.f1;
  const Vec3 target = sw.rise > 0 ? raised_ankle(landing, sw.rise) : sw.p1;
  // Within the leg's reach from where the hip will be (chosen: a step lands shorter rather
  // than off the floor).
  const double limit = context_.options.rear_reach * context_.figure.reach;
  const Vec3 d = target - hip_end;
  if (glm::length(d) > limit && std::abs(d.z) < limit) {
    const Vec3 h = flat(d);
    const double keep = std::sqrt(limit * limit - d.z * d.z) / glm::length(h);
    sw.p1 += flat(hip_end + Vec3(h.x * keep, h.y * keep, d.z) - target);
  }
}

void SwingPlanner::free_swing(const Swing& s, const Foot& f, const Mat3& stance,
                              SwingState& sw) const {
  const Foot* other = nullptr;
  for (const auto& [a, g] : stance_.feet()) {
    if (a != s.joint && g.planted) other = &g;
  }
  const Vec3 base = other ? other->spot - other->lateral * flat(stance[1]) : sw.p0;
  sw.p1 = base + f.lateral * flat(stance[1]);
  // After a cross step the freed foot is on the far side of the other: it lifts where it is
  // (chosen: going round to its own side would pass through the other leg).
  if (other && glm::dot(f.spot - other->spot, flat(stance[1])) * f.lateral < 0)
    sw.p1 = f.spot + Vec3(0, 0, context_.options.clearance * context_.figure.leg_length);
  sw.p1.z = f.spot.z + context_.options.clearance * context_.figure.leg_length;
}

double SwingPlanner::reaching_rise(const Foot& f, const Vec3& hip) const {
  // The least lift of the heel about the toe sphere (raised_ankle) that brings the ankle within
  // the leg's reach of `hip` (a little inside it: the hip's place is predicted), by bisection;
  // none when it is within reach flat; at most kMostRise (chosen, as a rear foot's toe-off).
  constexpr double kMostRise = 1.0;
  const double limit = (context_.options.rear_reach - 1e-3) * context_.figure.reach;
  auto reaches = [&](double phi) { return glm::length(raised_ankle(f, phi) - hip) <= limit; };
  if (reaches(0.0)) return 0.0;
  if (!reaches(kMostRise)) return kMostRise;
  double lo = 0, hi = kMostRise;
  for (int k = 0; k < 30; ++k) {
    const double mid = (lo + hi) / 2;
    (reaches(mid) ? hi : lo) = mid;
  }
  return hi;
}

void SwingPlanner::keep_clear(JointName joint, const Vec3& delta, SwingState& sw) const {
  // A cross step's foot passes the supporting one in front (behind): chosen, it lands at least
  // a foot's length (ankle to toe sphere, plus that sphere's diameter) ahead of (behind) the
  // other ankle, so that neither the feet nor the legs meet.
  for (const auto& [a, g] : stance_.feet()) {
    if (a == joint || !g.planted) continue;
    const double sense = glm::dot(delta, sw.forward) > 0 ? 1.0 : -1.0;
    const double clear = glm::length(g.toe) + 2 * context_.figure.toe_radius;
    const double ahead = sense * glm::dot(sw.p1 - g.spot, sw.forward);
    if (ahead < clear) sw.p1 += sense * (clear - ahead) * sw.forward;
  }
}

}  // namespace labansim::progression
