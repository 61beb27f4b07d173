#include "progression/turns.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"
#include "progression/horizontal.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);

// The angle about +Z (counterclockwise positive) of a revolution quantity.
double signed_amount(const messages::RevolutionQuantity& q) {
  const double sense = q.sign == messages::RevolutionSense::clockwise ? -1 : 1;
  return sense * to_double(q.magnitude) * 2 * body::kPi;
}

}  // namespace

double turn_angle_of(const messages::Instruction& i, actors::BodyPort& port,
                     messages::CoordinateConvention convention) {
  const Mat3 stance = port.cross(body::SegmentName::whole_body);
  if (const auto* rev = std::get_if<messages::RevolutionSign>(&i)) {
    double angle = signed_amount(rev->amount);
    if (rev->amount.origin == messages::RevolutionOrigin::absolute) {
      // From the room's front: the turn that takes the stance there.
      const double yaw = std::atan2(stance[0].y, stance[0].x);
      angle = std::remainder(angle - yaw, 2 * body::kPi);
    }
    return angle;
  }
  const auto* facing = std::get_if<messages::FacingSign>(&i);
  if (!facing) return 0;
  // §6.1 "A facing sign for the whole body causes a whole body rotation": the turn about the
  // vertical that brings the area's outward direction (§2.2.1 surface, as the joint processors
  // read it) over the direction, read in the stance (chosen; a placement modifier is not read).
  const actors::SurfacePoint sp = actors::surface_point(port, facing->area);
  const auto r =
      actors::resolve_direction(facing->direction, convention, glm::transpose(stance) * sp.normal);
  if (!r.unit) return 0;
  const Vec3 from = flat(sp.normal), to = flat(stance * *r.unit);
  if (glm::length(from) < 1e-9 || glm::length(to) < 1e-9) return 0;  // vertical: no turn
  return std::atan2(glm::cross(from, to).z, glm::dot(from, to));
}

Turns::Turns(const ProgressionContext& context, Stance& stance, Steps& steps,
             SwingDispatch& dispatch, SupportSign& support, PathFollowing& paths, Jumps& jumps,
             const PassOn& pass_on)
    : context_(context),
      stance_(stance),
      steps_(steps),
      dispatch_(dispatch),
      support_(support),
      paths_(paths),
      jumps_(jumps),
      pass_on_(pass_on) {}

void Turns::turn(const Rational& t, const Rational& interval, actors::BodyPort& port) {
  for (std::size_t i = 0; i < context_.whole_body.size(); ++i) {
    const messages::Instruction& in = *context_.whole_body[i].first;
    const bool turns = std::holds_alternative<messages::RevolutionSign>(in) ||
                       std::holds_alternative<messages::FacingSign>(in);
    const Rational start = context_.whole_body[i].second;
    const Rational d = messages::duration_of(in);
    if (!turns || t < start || t >= start + d || d <= kZero) continue;
    if (turning_ != i) {
      turning_ = i;
      turn_angle_ = turn_angle_of(in, port, context_.options.convention);  // fixed at its start
    }
    // A turn during a jump's flight is done in the air: the whole body turns about the
    // vertical through its centre of gravity while no foot is on the floor, by the sign's
    // amount times the cycle's time in the air over the sign's (chosen; docs/progression.md,
    // "Turns in the air").
    const Rational flying = flying_during(context_.plan, start, start + d, start, start + d);
    if (flying > kZero) {
      const Rational now = flying_during(context_.plan, t, t + interval, start, start + d);
      if (now > kZero) jumps_.turn_in_air(turn_angle_ * to_double(now / flying), port);
      return;
    }
    // §6.1 "These foot movements will appear as swivels (with friction) unless a simultaneous
    // step is called for": a turn that overlaps a step is taken by the step, while a foot is in
    // the air, about the supporting foot (chosen; docs/progression.md, "Turns during a step").
    const Rational stepping = stepping_during(context_.plan, start, start + d, start, start + d);
    if (stepping > kZero) {
      const Rational now = stepping_during(context_.plan, t, t + interval, start, start + d);
      if (now > kZero) {
        const double part = turn_angle_ * to_double(now / stepping);
        // Under a shape path the turn adds to the path's facing (turn_on_path; chosen).
        if (support_.active() && paths_.step(support_.active()->sign)) {
          turn_on_path(part);
        } else {
          turn_on_support(t, part, port);
        }
      }
      return;
    }
    swivel(t, turn_angle_ * to_double(interval / d), port);
    return;
  }
}

void Turns::swivel(const Rational& t, double delta, actors::BodyPort& port) {
  // §6.1: the feet swivel (with friction) about their contact centres unless they step.
  std::map<JointName, Vec3> centres;
  for (auto& [a, f] : stance_.feet()) {
    if (f.planted) centres[a] = contact_centre(port, f.leg.foot);
  }
  port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
  for (auto& [a, cc] : centres) {
    // A foot given the revolution too (§6.1: the revolution signs introduced to the support
    // joints) is turned by its own processor (pass_on.hpp): it keeps its spot here.
    if (pass_on_.turns_foot(a, t)) continue;
    Foot& f = stance_.feet()[a];
    f.spot = cc + q * (f.spot - cc);
    f.frame = body::orthonormalized(q * f.frame);
  }
  // The swivelled feet stand a little apart from under the hips: the body sinks (the knees
  // bend) as far as the legs need to reach them flat (chosen).
  double drop = 0;
  const double r = context_.options.support_reach * context_.figure.reach;
  for (auto& [a, cc] : centres) {
    const Foot& f = stance_.feet()[a];
    const Vec3 dv = port.position(f.leg.hip) - f.spot;
    const double h2 = glm::dot(flat(dv), flat(dv));
    if (glm::length(dv) > r && h2 < r * r) drop = std::max(drop, dv.z - std::sqrt(r * r - h2));
  }
  if (drop > 0) {
    const Vec3 cog = port.position(JointName::center_of_gravity);
    port.move(JointName::center_of_gravity, cog - Vec3(0, 0, drop), JointName::center_of_gravity);
  }
  steps_.place_feet(t, port);
}

void Turns::turn_on_support(const Rational& t, double delta, actors::BodyPort& port) {
  // The supporting foot: the planted one (one foot is in the air).
  Foot* support = nullptr;
  for (auto& [a, f] : stance_.feet()) {
    if (f.planted && !steps_.swinging().count(a)) support = &f;
  }
  if (!support) return;
  // The body turns rigidly about the vertical through the supporting foot's contact centre (a
  // ROTATE about the centre of gravity, then the MOVE that puts that centre back), the foot
  // pivoting on it; the centre of gravity's path of the active sign, and the landings of the
  // swings that the processor moves, turn with the body.
  const Vec3 cc = flat(contact_centre(port, support->leg.foot));
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
  const Vec3 cog = port.position(JointName::center_of_gravity);
  port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
  const Vec3 p(cc.x, cc.y, cog.z);
  port.move(JointName::center_of_gravity,
            port.position(JointName::center_of_gravity) + (p - cog) - q * (p - cog),
            JointName::center_of_gravity);
  auto round = [&](const Vec3& v) { return cc + q * (v - cc); };
  support->spot = round(support->spot);
  support->frame = body::orthonormalized(q * support->frame);
  turn_landings(cc, q);
  support_.turn_path(cc, q);
  steps_.place_feet(t, port);
}

void Turns::turn_landings(const Vec3& centre, const Mat3& q) {
  // The landings of the swings the processor moves (begun, and planned not yet begun).
  steps_.turn_landings(centre, q);
  dispatch_.turn_landings(centre, q);
}

void Turns::turn_on_path(double delta) {
  // Chosen (the paper is silent; docs/progression.md, "Turns during a step"): a turn taken by a
  // step under a shape path adds to the path's facing. The centre of gravity keeps to the path
  // (the steps' c0 and c1 stay); PathFollowing::follow turns the body to the path's facing plus
  // the turns so taken; the supporting foot pivots once the body has moved (pivot_under_path),
  // and the landings of the swings the processor moves turn about the centre of gravity's place
  // at their landing.
  if (!support_.active()) return;
  paths_.add_turn(delta);
  path_pivot_ += delta;
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
  turn_landings(flat(support_.active()->c1), q);
}

void Turns::pivot_under_path(const Rational& t, actors::BodyPort& port) {
  // The supporting foot turns by the cycle's part of the turn about the vertical through the
  // centre of its spheres on the floor as it stands once the body has moved this cycle (the
  // sole's centre when flat, the ball when a rear foot has rolled onto its toes: chosen, so that
  // its contact turns on the spot), and its leg is placed again.
  if (path_pivot_ == 0) return;
  const double delta = path_pivot_;
  path_pivot_ = 0;
  Foot* support = nullptr;
  for (auto& [a, f] : stance_.feet()) {
    if (f.planted && !steps_.swinging().count(a)) support = &f;
  }
  if (!support) return;
  const auto& surface = port.segment(support->leg.foot).surface;
  double lowest = 1e300;
  std::vector<std::pair<Vec3, double>> bottoms;
  for (const auto& sp : surface) {
    const Vec3 c = port.point_on(support->leg.foot, sp.origin);
    bottoms.push_back({flat(c), c.z - sp.radius});
    lowest = std::min(lowest, c.z - sp.radius);
  }
  Vec3 cc(0.0);
  int n = 0;
  for (const auto& [c, z] : bottoms) {
    if (z - lowest > 1e-3) continue;
    cc += c;
    ++n;
  }
  if (n == 0) return;
  cc /= static_cast<double>(n);
  const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
  auto round = [&](const Vec3& v) { return cc + q * (v - cc); };
  support->spot = round(support->spot);
  support->frame = body::orthonormalized(q * support->frame);
  support_.turn_pivot(cc, q);
  steps_.place_feet(t, port);
}

void Turns::pivot(const Rational& t, const Rational& interval, actors::BodyPort& port) {
  for (std::size_t i = 0; i < context_.pivots.size(); ++i) {
    const Pivot& pv = context_.pivots[i];
    const Rational d = pv.sign->duration;
    const auto foot = stance_.feet().find(pv.joint);
    if (t < pv.start || t >= pv.start + d || d <= kZero || foot == stance_.feet().end()) continue;
    if (!foot->second.planted) continue;  // §6.1: only a supporting joint pivots the body
    if (pivoting_ != i) {
      pivoting_ = i;
      // Chosen: the pivot is the contact centre of the foot when the revolution begins, and
      // the turn is about the vertical whatever the sign's axis (a foot on the floor can turn
      // only so); origin stance is read as current, absolute from the room's front.
      pivot_centre_ = flat(contact_centre(port, foot->second.leg.foot));
      turn_angle_ = signed_amount(pv.sign->amount);
      if (pv.sign->amount.origin == messages::RevolutionOrigin::absolute) {
        const Mat3 stance = port.cross(body::SegmentName::whole_body);
        turn_angle_ =
            std::remainder(turn_angle_ - std::atan2(stance[0].y, stance[0].x), 2 * body::kPi);
      }
    }
    // §6.1 "Revolutions of the support joints ... may induce a change in the orientation of
    // the whole body depending on the current positions of those joints on the floor": the
    // whole body turns rigidly about the vertical through the pivot (a ROTATE about the centre
    // of gravity, then the MOVE that puts the pivot back); another foot on the floor is carried
    // round with it, sliding (chosen).
    const double delta = turn_angle_ * to_double(interval / d);
    // While the other foot is in a step's swing, the pivot is the step's: the body turns about
    // the supporting foot as a turn the step takes does, the path and the landing turning with
    // it (turn_on_support; chosen).
    if (!steps_.swinging().empty()) {
      turn_on_support(t, delta, port);
      return;
    }
    const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
    const Vec3 cog = port.position(JointName::center_of_gravity);
    port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
    const Vec3 p = Vec3(pivot_centre_.x, pivot_centre_.y, cog.z);
    const Vec3 shift = (p - cog) - q * (p - cog);
    port.move(JointName::center_of_gravity, port.position(JointName::center_of_gravity) + shift,
              JointName::center_of_gravity);
    for (auto& [a, f] : stance_.feet()) {
      f.spot = p + q * (f.spot - p);
      f.frame = body::orthonormalized(q * f.frame);
    }
    return;
  }
}

}  // namespace labansim::progression
