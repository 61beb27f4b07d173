#include "actors/contact_achievement.hpp"

#include "actors/contact_facing.hpp"
#include "actors/contact_facing_point.hpp"
#include "body/surface_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace labansim::actors {

using body::Vec3;
using messages::Rational;

Difference difference_of(const Vec3& mine, const Vec3& other) {
  const Vec3 d = other - mine;
  return {d, glm::length(d)};
}

double distance_influence(double initial_distance, double current_distance, double lower_limit,
                          double minimum) {
  // §5.2.2 step 2.
  const double starting = std::abs(initial_distance - lower_limit);
  const double current = std::abs(current_distance - lower_limit);
  if (starting <= 1e-12) return 1.0;  // our choice: already in relation when first encountered
  return std::max(1.0 - std::min(current / starting, 1.0), minimum);
}

double time_influence(const Rational& duration_remaining, const Rational& duration_interval) {
  // §5.2.2 step 3.
  if (duration_interval <= Rational(0)) return 1.0;
  const double t = 1.0 - boost::rational_cast<double>(duration_remaining / duration_interval);
  return std::clamp(t, 0.0, 1.0);
}

double combined_influence(double distance_influence, double time_influence) {
  // §5.2.2 step 4: "associating half of the resulting weight with each contact".
  return distance_influence * time_influence * 0.5;
}

Vec3 contact_displacement(const Vec3& difference, double current_distance, double lower_limit,
                          double influence) {
  // §5.2.2 step 5.
  if (current_distance <= 1e-15) return Vec3(0.0);
  return difference * ((current_distance - lower_limit) / current_distance) * influence;
}

Vec3 contact_point(BodyPort& port, const messages::VirtualContact& contact) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&contact.source);
  if (b == nullptr) return contact.point;
  const auto ends = body::anatomical_ends(b->which);
  return port.position(ends.proximal) + port.cross(b->which) * contact.point;
}

bool free_on_sphere(const messages::VirtualContact& contact) {
  const auto* b = std::get_if<messages::VirtualContact::BodySource>(&contact.source);
  return b != nullptr && b->using_sphere &&
         contact.location == messages::VirtualContact::Location::sliding && !contact.direction;
}

bool slides_on_segment(const messages::VirtualContact& contact) {
  return std::holds_alternative<messages::VirtualContact::BodySource>(contact.source) &&
         contact.location == messages::VirtualContact::Location::sliding && contact.direction;
}

void move_contact_point(BodyPort& port, body::JointName joint, const ContactChain& chain,
                        const messages::VirtualContact& contact, const Vec3& target,
                        StepReport& report) {
  // §5.2.2: "as if the joint itself were situated at the virtual contact point": from the
  // near fixed end; what that MOVE leaves, from the whole augmented scope (contact_chain).
  int moves = 6;
  double last = std::numeric_limits<double>::infinity();
  for (int k = 0; k < moves; ++k) {
    const Vec3 residual = target - contact_point(port, contact);
    const double r = glm::length(residual);
    if (r < 1e-11 || r > last * 0.999) break;
    last = r;
    const Vec3 goal = port.position(joint) + residual;
    body::PrimitiveResult result = port.move(joint, goal, chain.near);
    const bool out_of_reach =
        std::any_of(result.limits.begin(), result.limits.end(),
                    [](const body::LimitHit& h) { return h.kind == body::LimitKind::reach; });
    if (out_of_reach && !result.refused && chain.whole != chain.near) {
      // Out of the near chain's reach: the whole chain goes on from where it left the joint.
      // With the torso leaning the segment turns more with each MOVE, so the point approaches
      // more slowly: more MOVEs (our choice).
      result = port.move(joint, goal, chain.whole);
      moves = kLongChainMoves;
    }
    report.add(result);
  }
}

namespace {

// The places as one cycle's steps use them.
struct CyclePlaces {
  /// The delegate's place, its point where this cycle holds it (a place free on its sphere, or
  /// sliding, takes the point nearest the other place).
  messages::VirtualContact own;
  /// own's room point.
  Vec3 mine{0.0};
  /// The other place, as the monitor answers for `mine`.
  messages::ContactPoint other;
  /// §5.2 a sliding active body place after the contact time (slides_on_segment).
  bool slide = false;
};

// §5.2 a sliding active body place: the point of its segment's surface nearest the other
// place, from the sign's point, and the other place's point nearest it.
void slide_again(BodyPort& port, const messages::AttachContact& a, CyclePlaces& p) {
  const auto& src = std::get<messages::VirtualContact::BodySource>(a.contact.source);
  const Vec3 o = port.position(body::anatomical_ends(src.which).proximal);
  const body::Mat3 x = port.cross(src.which);
  p.mine = body::slide_on_spheres(port.segment(src.which).surface, o, x,
                                  contact_point(port, a.contact), [&](const Vec3& q) {
                                    return port.contact_point({a.block, a.place, q}).point;
                                  });
  p.own.point = glm::transpose(x) * (p.mine - o);
  p.other = port.contact_point({a.block, a.place, p.mine});
}

// The places as this cycle uses them: a place free on its sphere (§5.2) takes the sphere's
// point nearest the other place, held on the segment for this cycle's moves; a sliding active
// body place after the contact time, the point of its segment's surface nearest the other
// place (docs/contacts.md, "Sliding active places").
CyclePlaces places_of(BodyPort& port, const messages::AttachContact& a, const ContactCycle& c) {
  CyclePlaces p;
  p.own = a.contact;
  p.mine = contact_point(port, p.own);
  const bool free = free_on_sphere(p.own);
  const auto* src = std::get_if<messages::VirtualContact::BodySource>(&a.contact.source);
  const Vec3 origin = src ? port.position(body::anatomical_ends(src->which).proximal) : Vec3(0.0);
  const body::Mat3 cross = src ? port.cross(src->which) : body::Mat3(1.0);
  const body::Sphere* sphere = nullptr;
  if (free && *src->using_sphere < port.segment(src->which).surface.size())
    sphere = &port.segment(src->which).surface[*src->using_sphere];
  const Vec3 from = sphere ? origin + cross * sphere->origin : p.mine;
  p.slide = src != nullptr && slides_on_segment(p.own) && c.end > a.at;
  if (p.slide) {
    slide_again(port, a, p);
  } else {
    p.other = port.contact_point({a.block, a.place, from});
  }
  if (sphere) {
    p.mine = body::sphere_point_toward(*sphere, origin, cross, p.other.point);
    p.own.point = glm::transpose(cross) * (p.mine - origin);
  }
  return p;
}

// §5.2.2 steps 2-4 for the distance `distance` and the distance aimed at `aim`, with the
// rules of the last cycle, of §5.2.3 maintenance and of a further turn.
double influence_of(const messages::AttachContact& a, const ContactCycle& c, bool other_last,
                    double distance, double aim) {
  double influence = 0;
  if (c.end <= a.at) {
    if (c.generated_remaining && *c.generated_remaining > Rational(0)) {
      // §5.2.1: the generated instruction moves the point to the other's lower-limit point.
      influence = std::min(1.0, boost::rational_cast<double>(c.interval / *c.generated_remaining));
      if (!other_last) influence *= 0.5;
    } else {
      const double di = distance_influence(a.initial_distance, distance, aim);
      const double ti = time_influence(a.at - c.end, a.duration_interval);
      influence = combined_influence(di, ti);  // steps 2-4
    }
    // §5.2.2: in the last cycle the processor moving last has influence 1; the first, 1/2
    // (our choice: "each delegate joint processor is responsible for achieving half").
    if (c.end == a.at) influence = other_last ? 1.0 : 0.5;
  } else {
    influence = other_last ? 1.0 : 0.5;  // §5.2.3 maintenance
  }
  // A further round: the whole relation, half of it each when the other moves in the same
  // round (two figures' places, docs/contacts.md "Two figures").
  if (c.turn) influence = other_last ? 1.0 : 0.5;
  return influence;
}

}  // namespace

messages::ContactProgress contact_step(BodyPort& port, body::JointName joint,
                                       body::JointName fixed_end, const ContactChain& chain,
                                       const messages::AttachContact& a, const ContactCycle& c,
                                       StepReport& report, bool apply) {
  messages::ContactProgress out;
  out.block = a.block;
  out.place = a.place;
  CyclePlaces p = places_of(port, a, c);
  // §5.2.1 the facing that aligns the contact directions, before step 1 ("The facing
  // instructions will insure that the actual contact directions line up"). A sliding place's
  // facing keeps turning the sign's own direction, so the segment keeps its orientation.
  const messages::VirtualContact& turned = p.slide ? a.contact : p.own;
  const auto my_direction = contact_direction(port, turned);
  std::optional<Vec3> goal;
  const double facing = c.turn ? 1.0 : facing_fraction(c.end, c.interval, a.at);
  // With the whole facing due: what it leaves and the last limit its primitives meet, for the
  // monitor's report (§5.2.1: a facing the limits cut short is said; docs/contacts.md).
  // A relate block's facing looks for the orientation the limits admit nearest its goal when a
  // limit stops it (nothing moves the point after it); the other kinds' facing alternates with
  // the MOVEs of the point, and passes on what the limits leave (docs/contacts.md, "Facing
  // beyond the limits").
  const bool search = a.addressing;
  auto face = [&](double fraction, bool transmit) {
    const std::size_t before = report.limits.size();
    const double left =
        face_contact(port, turned, fixed_end, *goal, fraction, transmit, search, report);
    if (fraction < 1.0) return left;
    out.facing_left = left;
    if (report.limits.size() > before) out.facing_limit = report.limits.back();
    return left;
  };
  if (apply && p.other.direction && my_direction) {
    goal = p.other.addressing ? -*p.other.direction
                              : facing_goal(*my_direction, *p.other.direction, p.other.last);
    face(facing, false);
    if (p.slide) {
      slide_again(port, a, p);  // the segment turned: its nearest point again
    } else {
      p.mine = contact_point(port, p.own);
    }
  }
  const Difference d = difference_of(p.mine, p.other.point);  // step 1
  // The distance aimed at: the lower limit (§5.2.2 step 5), or for a relate block, which
  // holds anywhere within its limits, the nearest distance within them (our choice).
  const double aim =
      a.addressing ? std::clamp(d.distance, a.lower_limit, a.upper_limit) : a.lower_limit;
  out.difference_vector = d.vector;
  out.current_distance = d.distance;
  const double influence = influence_of(a, c, p.other.last, d.distance, aim);
  out.influence = influence;
  out.displacement = contact_displacement(d.vector, d.distance, aim, influence);  // 5
  const Vec3 target = p.mine + out.displacement;
  if (apply && glm::length(out.displacement) > 0)
    move_contact_point(port, joint, chain, p.own, target, report);
  // Moving the point turns the segment with the arm: with the whole facing due, face and move
  // again until both hold (at most kFacingRounds times; docs/contacts.md).
  // A relate block within its limits has no displacement: its point is not held (relate keeps
  // its distance), so the facing alone turns the segment (moving the point back turned it away).
  const bool hold = !(search && glm::length(out.displacement) == 0.0);
  for (int k = 0; goal && facing >= 1.0 && k < kFacingRounds; ++k) {
    const double left = face(1.0, true);
    if (hold) move_contact_point(port, joint, chain, p.own, target, report);
    const double off = hold ? glm::length(contact_point(port, p.own) - target) : 0.0;
    if (left < kFacingTolerance * 0.1 && off < 1e-5) break;
  }
  // A touch or support a limit still cuts short: the facing and the point at once (not for a
  // place that slides after the contact, this one or the other: its point is found on the
  // surface again each cycle).
  if (apply && goal && facing >= 1.0 && hold && !a.addressing && !slides_on_segment(a.contact) &&
      !a.other_slides && p.other.last &&
      body::angle_between(*contact_direction(port, p.own), *goal) > kFacingTolerance)
    face_with_point(port, joint, fixed_end, chain, p.own, *goal, target, report, out);
  // A sliding point moved with the whole influence: the segment's surface nearest the other
  // place is found again and moved onto it while they are apart (the segment turned with the
  // moves, so another part of it may now be nearest, or inside; docs/contacts.md).
  for (int k = 0; apply && p.slide && influence >= 1.0 && k < kSlideMoves; ++k) {
    slide_again(port, a, p);
    if (glm::length(p.other.point - p.mine) < 1e-7) break;
    move_contact_point(port, joint, chain, p.own, p.other.point, report);
  }
  return out;
}

}  // namespace labansim::actors
