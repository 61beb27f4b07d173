#include "actors/contact_facing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "actors/contact_facing_search.hpp"
#include "actors/interpret.hpp"

namespace labansim::actors {

using body::JointName;
using body::Vec3;
using messages::Rational;

std::optional<Vec3> contact_direction(BodyPort& port, const messages::VirtualContact& c) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&c.source);
  if (b == nullptr || !c.direction || glm::length(*c.direction) < 1e-12) return std::nullopt;
  return glm::normalize(port.cross(b->which) * *c.direction);
}

Vec3 facing_goal(const Vec3& mine, const Vec3& other, bool other_last) {
  if (other_last) return -other;
  const Vec3 half = mine - other;
  // Our choice: each of two active delegates turns half the difference (docs/contacts.md).
  return glm::length(half) < 1e-12 ? mine : glm::normalize(half);
}

double facing_fraction(const Rational& cycle_end, const Rational& interval, const Rational& at) {
  const Rational start = cycle_end - interval;
  if (!(start < at) || !(cycle_end < at)) return 1.0;
  return std::clamp(boost::rational_cast<double>(interval / (at - start)), 0.0, 1.0);
}

double face_contact(BodyPort& port, const messages::VirtualContact& contact, JointName fixed_end,
                    const Vec3& goal, double fraction, bool transmit, bool search,
                    StepReport& report) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&contact.source);
  const auto area = contact_direction(port, contact);
  if (b == nullptr || !area) return 0.0;
  const body::Segment& seg = port.segment(b->which);
  const JointName moved = seg.distal;
  const JointName pivot = seg.proximal;
  const Vec3 along = port.position(moved) - port.position(pivot);
  if (glm::length(along) < 1e-9) return body::angle_between(*area, goal);
  const Vec3 z = glm::normalize(along);
  const std::size_t limits_before = report.limits.size();
  // §4.1.3 facing as a twist: the part of the turn about the segment's own axis.
  const Vec3 ap = *area - glm::dot(*area, z) * z;
  const Vec3 gp = goal - glm::dot(goal, z) * z;
  // The twist's fixed end: the joint above the segment's proximal one (what the segment's
  // twist limit does not admit twists the segment above: a forearm's pronation), when the
  // direction instruction's fixed end reaches it; else the segment's proximal joint.
  const auto& rooting = port.rooting();
  const JointName twist_from = rooting.is_proximal_to(fixed_end, pivot) ? fixed_end : pivot;
  if (glm::length(ap) > 1e-6 && glm::length(gp) > 1e-6) {
    const double phi = std::atan2(glm::dot(glm::cross(ap, gp), z), glm::dot(ap, gp));
    // body::twist turns right-handed about the direction from its fixed end to the joint.
    const Vec3 reach = port.position(moved) - port.position(twist_from);
    const double sense = glm::dot(reach, z) < 0 ? -1.0 : 1.0;
    if (std::abs(phi) > 1e-9) report.add(port.twist(moved, sense * fraction * phi, twist_from));
  }
  // §4.1.3 facing as a rotation: the rest, about the axis turning the area toward the goal.
  const Vec3 a2 = *contact_direction(port, contact);
  const Vec3 x = port.cross(b->which) * Vec3(1, 0, 0);
  if (const auto axis = facing_axis(a2, goal, z, x)) {
    const double angle = body::angle_between(a2, goal);
    // First from the segment's own joint (not swinging the joint the direction placed); what
    // its limits leave is passed on through the hinges above (§4.2.1 universal joints), or,
    // with `search`, found within the chain below.
    if (angle > 1e-9) {
      const body::PrimitiveResult r = port.rotate(moved, *axis, fraction * angle, pivot);
      if (transmit && !search && !r.completed && !r.refused && r.residual > 1e-6) {
        const double sign = fraction * angle < 0 ? -1.0 : 1.0;
        rotate_transmitted(port, moved, *axis, sign * r.residual, pivot, report);
      } else {
        report.add(r);
      }
    }
  }
  const double left = body::angle_between(*contact_direction(port, contact), goal);
  // A limit met on the way (the twist's or the rotation's): the turn that the limits admit
  // nearest the goal instead, from here (docs/contacts.md, "Facing beyond the limits"); a
  // facing no limit stops is the twist and the rotation alone.
  if (!search || report.limits.size() == limits_before || left < 1e-9) return left;
  const auto turn = nearest_admissible_facing(port, b->which, *contact.direction, twist_from, goal);
  if (!turn || !(turn->left < left - 1e-9)) return left;
  apply_facing_turn(port, b->which, *turn, fraction, report);
  return body::angle_between(*contact_direction(port, contact), goal);
}

}  // namespace labansim::actors
