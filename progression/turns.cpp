// §6.1 changes of the whole body's orientation: a revolution or a facing sign of the whole body
// (a turn about the vertical through the centre of gravity, the feet swivelling on their contact
// centres), and a revolution of a support joint (a pivot about that foot's contact centre).
#include <cmath>

#include "actors/body_geometry.hpp"
#include "actors/direction_vector.hpp"
#include "progression/progression_processor.hpp"

namespace labansim::progression {

using body::JointName;
using messages::Rational;
using messages::to_double;

namespace {

const Rational kZero(0);

Vec3 flat(const Vec3& v) { return {v.x, v.y, 0.0}; }

// The angle about +Z (counterclockwise positive) of a revolution quantity.
double signed_amount(const messages::RevolutionQuantity& q) {
  const double sense = q.sign == messages::RevolutionSense::clockwise ? -1 : 1;
  return sense * to_double(q.magnitude) * 2 * body::kPi;
}

}  // namespace

double ProgressionProcessor::turn_angle_of(const messages::Instruction& i,
                                           actors::BodyPort& port) const {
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
  const auto r = actors::resolve_direction(facing->direction, options_.convention,
                                           glm::transpose(stance) * sp.normal);
  if (!r.unit) return 0;
  const Vec3 from = flat(sp.normal), to = flat(stance * *r.unit);
  if (glm::length(from) < 1e-9 || glm::length(to) < 1e-9) return 0;  // vertical: no turn
  return std::atan2(glm::cross(from, to).z, glm::dot(from, to));
}

void ProgressionProcessor::turn(const Rational& t, const Rational& interval,
                                actors::BodyPort& port) {
  for (std::size_t i = 0; i < whole_body_.size(); ++i) {
    const messages::Instruction& in = *whole_body_[i].first;
    const bool turns = std::holds_alternative<messages::RevolutionSign>(in) ||
                       std::holds_alternative<messages::FacingSign>(in);
    const Rational start = whole_body_[i].second;
    const Rational d = messages::duration_of(in);
    if (!turns || t < start || t >= start + d || d <= kZero) continue;
    if (turning_ != i) {
      turning_ = i;
      turn_angle_ = turn_angle_of(in, port);  // the whole turn, fixed when the sign begins
    }
    const double delta = turn_angle_ * to_double(interval / d);
    // §6.1: the feet swivel (with friction) about their contact centres unless they step.
    std::map<JointName, Vec3> centres;
    for (auto& [a, f] : feet_) {
      if (f.planted) centres[a] = contact_centre(port, f.leg.foot);
    }
    port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
    const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
    for (auto& [a, cc] : centres) {
      // A foot given the revolution too (§6.1: the revolution signs introduced to the support
      // joints) is turned by its own processor (swing_dispatch.cpp): it keeps its spot here.
      if (turned_by_processor(a, t)) continue;
      Foot& f = feet_[a];
      f.spot = cc + q * (f.spot - cc);
      f.frame = body::orthonormalized(q * f.frame);
    }
    // The swivelled feet stand a little apart from under the hips: the body sinks (the knees
    // bend) as far as the legs need to reach them flat (chosen).
    double drop = 0;
    const double r = options_.support_reach * reach_;
    for (auto& [a, cc] : centres) {
      const Foot& f = feet_[a];
      const Vec3 dv = port.position(f.leg.hip) - f.spot;
      const double h2 = glm::dot(flat(dv), flat(dv));
      if (glm::length(dv) > r && h2 < r * r) drop = std::max(drop, dv.z - std::sqrt(r * r - h2));
    }
    if (drop > 0) {
      const Vec3 cog = port.position(JointName::center_of_gravity);
      port.move(JointName::center_of_gravity, cog - Vec3(0, 0, drop), JointName::center_of_gravity);
    }
    place_feet(t, port);
    return;
  }
}

void ProgressionProcessor::pivot(const Rational& t, const Rational& interval,
                                 actors::BodyPort& port) {
  for (std::size_t i = 0; i < pivots_.size(); ++i) {
    const Pivot& pv = pivots_[i];
    const Rational d = pv.sign->duration;
    const auto foot = feet_.find(pv.joint);
    if (t < pv.start || t >= pv.start + d || d <= kZero || foot == feet_.end()) continue;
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
    const Mat3 q = body::rotation_about(Vec3(0, 0, 1), delta);
    const Vec3 cog = port.position(JointName::center_of_gravity);
    port.rotate(JointName::center_of_gravity, Vec3(0, 0, 1), delta, JointName::center_of_gravity);
    const Vec3 p = Vec3(pivot_centre_.x, pivot_centre_.y, cog.z);
    const Vec3 shift = (p - cog) - q * (p - cog);
    port.move(JointName::center_of_gravity, port.position(JointName::center_of_gravity) + shift,
              JointName::center_of_gravity);
    for (auto& [a, f] : feet_) {
      f.spot = p + q * (f.spot - p);
      f.frame = body::orthonormalized(q * f.frame);
    }
    return;
  }
}

}  // namespace labansim::progression
