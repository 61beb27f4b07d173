#include "progression/hip_twist.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "actors/execution.hpp"
#include "progression/horizontal.hpp"
#include "progression/turns.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);
const Vec3 kUp(0, 0, 1);
// Chosen: when the legs cannot take a cycle's twist, the largest part they take is found by
// halving, this many times (a part of 2^-10 of the cycle's twist is left undone at worst).
constexpr int kHalvings = 10;

double pelvis_yaw(actors::BodyPort& port) {
  const Mat3 p = port.cross(body::SegmentName::pelvis);
  return std::atan2(p[0].y, p[0].x);
}

}  // namespace

HipTwists::HipTwists(const ProgressionContext& context, const Stance& stance, const Steps& steps,
                     const SupportLevels& levels)
    : context_(context), stance_(stance), steps_(steps), levels_(levels) {}

std::vector<const Foot*> HipTwists::supporting() const {
  std::vector<const Foot*> out;
  for (const auto& [ankle, f] : stance_.feet()) {
    if (f.planted && !steps_.swinging().count(ankle)) out.push_back(&f);
  }
  return out;
}

std::optional<std::pair<double, std::optional<body::LimitHit>>> HipTwists::twist_by(
    double a, const Vec3& centre, actors::BodyPort& port) {
  const std::vector<const Foot*> supports = supporting();
  const JointName root = port.rooting().root();
  // The hip line (and the body above and below it) turns rigidly about the vertical through
  // `centre`: ROTATE of the root keeping the stance, then the MOVE that puts `centre` back.
  auto turn = [&](double x) {
    const Vec3 r0 = port.position(root);
    port.rotate(root, kUp, x, JointName::center_of_gravity);
    const Vec3 p(centre.x, centre.y, r0.z);
    const Vec3 shift = (p - r0) - body::rotation_about(kUp, x) * (p - r0);
    if (glm::length(shift) > 1e-12) {
      port.move(JointName::center_of_gravity, port.position(JointName::center_of_gravity) + shift,
                JointName::center_of_gravity);
    }
  };
  auto sink = [&](double dz) {
    if (std::abs(dz) < 1e-12) return;
    const Vec3 cog = port.position(JointName::center_of_gravity);
    port.move(JointName::center_of_gravity, cog + Vec3(0, 0, dz), JointName::center_of_gravity);
  };
  auto spot_of = [&](const Foot& f) { return f.rise > 0 ? raised_ankle(f, f.rise) : f.spot; };
  auto frame_of = [&](const Foot& f) { return f.rise > 0 ? raised_frame(f, f.rise) : f.frame; };
  auto place = [&] {
    double residual = 0;
    for (const Foot* f : supports)
      residual += leg_residual(port, f->leg, spot_of(*f), frame_of(*f));
    return residual;
  };
  turn(a);
  // The hips come off their place over the feet: the body sinks as far as the legs need to
  // reach them at the support level's reach (chosen, as for a whole-body turn).
  double drop = 0;
  const double r = levels_.support_radius();
  for (const Foot* f : supports) {
    const Vec3 dv = port.position(f->leg.hip) - spot_of(*f);
    const double h2 = glm::dot(flat(dv), flat(dv));
    if (glm::length(dv) > r && h2 < r * r) drop = std::max(drop, dv.z - std::sqrt(r * r - h2));
  }
  sink(-drop);
  // §4.2.1 "the positions of the knees are computed based on the hip and ankle locations": each
  // supporting leg is placed from its hip to its planted ankle (the two-segment MOVE), the knee
  // over the toes, the foot turned back to its frame on the floor (place_leg).
  const double residual = place();
  if (residual < 1e-6 * static_cast<double>(std::max<std::size_t>(1, supports.size())))
    return std::nullopt;
  const std::optional<body::LimitHit> hit = limit_met(supports, port);
  // Undone: the body turned back and raised, the legs placed again.
  sink(drop);
  turn(-a);
  place();
  return std::pair{residual, hit};
}

std::optional<body::LimitHit> HipTwists::limit_met(const std::vector<const Foot*>& supports,
                                                   actors::BodyPort& port) {
  std::optional<body::LimitHit> hit;
  for (const Foot* f : supports) {
    if (hit) break;
    const auto m =
        port.move(f->leg.ankle, f->rise > 0 ? raised_ankle(*f, f->rise) : f->spot, f->leg.hip);
    if (!m.limits.empty()) {
      hit = m.limits.front();
      break;
    }
    Vec3 axis;
    const Mat3 now = port.cross(f->leg.foot);
    const double angle = body::axis_angle(
        (f->rise > 0 ? raised_frame(*f, f->rise) : f->frame) * glm::transpose(now), axis);
    if (angle > 1e-9) {
      const auto t = port.rotate(f->leg.toe, axis, angle, f->leg.ankle);
      if (!t.limits.empty()) hit = t.limits.front();
    }
  }
  return hit;
}

double HipTwists::amount_of(const HipTwist& h, actors::BodyPort& port) const {
  if (const auto* rev = std::get_if<messages::RevolutionSign>(h.sign)) {
    // Chosen: about the vertical whatever the sign's axis (the hips turn over the feet);
    // `stance` is read as `current`, `absolute` from the room's front (the pelvis's yaw).
    const auto& q = rev->amount;
    const double sense = q.sign == messages::RevolutionSense::clockwise ? -1 : 1;
    double amount = sense * to_double(q.magnitude) * 2 * body::kPi;
    if (q.origin == messages::RevolutionOrigin::absolute)
      amount = std::remainder(amount - pelvis_yaw(port), 2 * body::kPi);
    return amount;
  }
  // A facing sign of the center hip (chosen, as the whole body's facing sign is read,
  // turns.hpp): the twist about the vertical that brings the area's outward direction over the
  // sign's direction, read in the stance.
  return turn_angle_of(*h.sign, port, context_.options.convention);
}

void HipTwists::twist(const Rational& t, const Rational& interval, actors::BodyPort& port,
                      std::vector<messages::InstructionEvent>& events) {
  for (std::size_t i = 0; i < context_.hip_twists.size(); ++i) {
    const HipTwist& h = context_.hip_twists[i];
    const Rational d = messages::duration_of(*h.sign);
    if (t < h.start || t >= h.start + d || d <= kZero) continue;
    if (twisting_ != i) {
      twisting_ = i;
      done_ = 0;
      reported_ = false;
      amount_ = amount_of(h, port);
    }
    // §4.2.1 the revolution's path: the twist evenly over the sign (NPRI, chosen); what a limit
    // left undone is tried again at the next cycle.
    const double want = amount_ * to_double((t + interval - h.start) / d) - done_;
    // About the vertical through the centre hip when two feet support; through the supporting
    // ankle when one does ("the normal twist calculations can be performed on the supporting
    // foot"); a body in the air twists about its centre hip.
    const std::vector<const Foot*> supports = supporting();
    const Vec3 centre = supports.size() == 1
                            ? (supports[0]->rise > 0 ? raised_ankle(*supports[0], supports[0]->rise)
                                                     : supports[0]->spot)
                            : port.position(JointName::center_hip);
    auto failed = twist_by(want, centre, port);
    if (!failed) {
      done_ += want;
      return;
    }
    // The largest part of the cycle's twist the legs take: halves, quarters, ... added on.
    double part = 0, step = 0.5;
    for (int k = 0; k < kHalvings; ++k, step /= 2) {
      if (!twist_by(want * step, centre, port)) part += step;
    }
    done_ += want * part;
    if (!reported_) {
      reported_ = true;
      const std::optional<body::LimitHit>& hit = failed->second;
      const std::string what = hit ? actors::describe(*hit) : "the legs' reach";
      events.push_back(
          {messages::InstructionEvent::Kind::limit, 0, JointName::center_hip,
           (std::holds_alternative<messages::FacingSign>(*h.sign) ? "facing " : "revolution ") +
               messages::to_string(d),
           "the twist of the hips between the supports: " + what, hit, std::abs(amount_ - done_)});
    }
    return;
  }
}

}  // namespace labansim::progression
